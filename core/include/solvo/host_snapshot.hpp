#pragma once
// Every exported column of a particle set (or a writer's selection) copied to the host.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "solvo/parameters.hpp"
#include "solvo/particle_set.hpp"

namespace solvo {

struct HostColumn {
  FieldInfo info;
  std::vector<unsigned char> bytes;  ///< size() * element_size(info.type)

  template <class T>
  const T* as() const {
    return reinterpret_cast<const T*>(bytes.data());
  }
  /// Components per particle: 3 for vec3, 1 otherwise.
  int components() const { return info.type == FieldType::vec3 ? 3 : 1; }
};

struct HostSnapshot {
  Index size = 0;
  std::vector<HostColumn> columns;  ///< in the order the columns were added
  const HostColumn& column(const std::string& name) const;
};

/// The exported columns, or only those named in `only` (position always: writers place the
/// particles by it). A name in `only` that is not an exported column is an Error naming
/// `what` (the writer's key) and listing the columns there are.
HostSnapshot snapshot_exported(const ParticleSet& particles,
                               const std::vector<std::string>& only = {},
                               const std::string& what = "fields");

/// A group of particles that writers put in a block of its own (a .vtp series of its own in
/// VTK, a grid of its own in XDMF): the particles of one phase, with their own columns.
/// A plugin that owns such a group publishes the scene's blocks (Simulation::share, adding to
/// what is there); writers then leave those particles out of the main block.
struct OutputBlock {
  std::string name;                  ///< "bubbles": names files and groups
  std::int32_t phase;                ///< solvo/phase.hpp
  std::vector<std::string> columns;  ///< the block's columns, exported or not (position always)
};
struct OutputBlocks {
  std::vector<OutputBlock> blocks;
};

/// The particles of `keep` (phase[i] != 0) of a snapshot, all its columns.
HostSnapshot select_particles(const HostSnapshot& snapshot, const std::vector<char>& keep);

/// A writer's `fields` key, declared and read here for every writer: column names separated
/// by commas or spaces ("phase, velocity"); empty: every exported column.
class FieldSelection {
 public:
  static void declare(Schema& s);
  explicit FieldSelection(const Parameters& p);
  /// The selected columns (and position) on the host; an unknown name is an Error naming
  /// the key's location.
  HostSnapshot snapshot(const ParticleSet& particles) const {
    return snapshot_exported(particles, names_, what_);
  }
  /// The main block (the selection, without the particles of any block in `blocks`) first,
  /// then each block with its own columns; only the main one when `blocks` is null or empty.
  std::vector<std::pair<std::string, HostSnapshot>> snapshot_blocks(
      const ParticleSet& particles, const OutputBlocks* blocks) const;

 private:
  std::vector<std::string> names_;
  std::string what_;
};

}  // namespace solvo
