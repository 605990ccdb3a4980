#pragma once
// Entry points of akinci2013.kernels.inl: Akinci, Akinci & Teschner 2013, "Versatile surface
// tension and adhesion for SPH fluids".
#include <cstdint>

#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/neighbour_list.hpp"
#include "solvo/sph/settings.hpp"

namespace solvo::akinci2013 {
struct Views {
  const Vec3* x;
  Vec3* a;
  const std::int32_t* phase;
  const Real* mass;  ///< fluid: mass; boundary: Psi
  const Real* density;
  Vec3* normal;  ///< surface normal n_i = h sum_j m_j / rho_j grad W_ij (eq. 5)
  Index n;
};
struct Coefficients {
  Real h, rest_density;
  Real gamma;  ///< surface tension coefficient
  Real beta;   ///< adhesion coefficient
  sph::Kernel kernel;
};
}  // namespace solvo::akinci2013

/// Surface normals of fluid particles (eq. 5).
SOLVO_DECLARE_KERNEL(void, akinci2013_normals,
                     (Backend & b, GridView grid, akinci2013::Views v, akinci2013::Coefficients c))
/// Adds cohesion (eq. 1), curvature (eq. 4), symmetrised by K_ij (eq. 6), and adhesion to
/// boundary particles (eq. 7) to the fluid particles' accelerations; from the fluid's
/// neighbour list of this step where list.count is set, else from the grid.
SOLVO_DECLARE_KERNEL(void, akinci2013_forces,
                     (Backend & b, GridView grid, NeighbourListView list, akinci2013::Views v,
                      akinci2013::Coefficients c))
