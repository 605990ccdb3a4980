#pragma once
// The columns the akinci2013 kernels read and write, taken from a particle set (host).
#include <string>

#include "akinci2013_kernels.hpp"
#include "solvo/particle_set.hpp"
#include "solvo/sph/columns.hpp"

namespace solvo::akinci2013 {

/// With the normals in column `normal` (the plugin's: surface_normal).
inline Views views_of(ParticleSet& ps, const std::string& normal = "surface_normal") {
  return {ps.field(columns::position).data,
          ps.field(sph::columns::acceleration).data,
          ps.field(columns::phase).data,
          ps.field(sph::columns::mass).data,
          ps.field(sph::columns::density).data,
          ps.field<Vec3>(normal).data,
          ps.size()};
}

}  // namespace solvo::akinci2013
