#pragma once
// Volume mass, paper Eq. 4: for a solid of volume V and density rho sampled with N
// particles of mass m_s = rho V / N,
//   rho_s = sum_b m_s W(x_s - x_b, h)   (poly6, Mueller 2003),   v_s = V / N,
//   m_vs  = v_s rho_s,
// and particles near the surface (whose kernel support leaves the solid, so rho_s is
// short of neighbours) take the volume mass of their nearest interior particle. Fixed once
// the solid is sampled; it is what makes the excitation energy (Eq. 2) independent of the
// sampling resolution.
#include <vector>

#include "solvo/geometry/sdf_grid.hpp"
#include "solvo/vec3.hpp"

namespace solvo::geometry {

struct VolumeMass {
  std::vector<Real> volume_mass;  ///< m_vs per particle (kg)
  std::vector<char> surface;      ///< 1 where the value came from the nearest interior particle
  double particle_mass = 0;       ///< m_s (kg)
  std::size_t interior = 0;       ///< particles with their whole support inside
};

/// `support`: the SPH support radius h. Without any interior particle (a solid thinner
/// than 2h) every particle gets m_s.
VolumeMass compute_volume_mass(const std::vector<Vec3>& x, const SdfGrid& sdf, double volume,
                               double density, double support);

}  // namespace solvo::geometry
