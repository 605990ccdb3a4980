#pragma once
// Every exported column of a particle set copied to the host, for writers.
#include <cstdint>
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

HostSnapshot snapshot_exported(const ParticleSet& particles);

}  // namespace solvo
