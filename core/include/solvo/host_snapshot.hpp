#pragma once
// Every exported column of a particle set copied to the host, for writers.
#include <cstdint>
#include <string>
#include <vector>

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

/// A writer's `fields` key: column names separated by commas or spaces ("position, phase");
/// empty: every exported column.
std::vector<std::string> field_list(const std::string& text);

}  // namespace solvo
