#pragma once
// Entry points of akinci.kernels.inl: Akinci et al. 2012, "Versatile rigid-fluid coupling
// for incompressible SPH".
#include <cstdint>

#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/sph/settings.hpp"

namespace solvo::akinci {
struct BoundaryViews {
  const Vec3* x;
  const std::int32_t* phase;
  const Real* mass;  ///< boundary: Psi_b (written here); fluid: particle mass
  Real* psi_out;     ///< the same column as mass, writable
  const Real* density;
  const Real* pressure;
  Vec3* force;  ///< boundary_force: reaction of the fluid's pressure on each boundary particle
  Index n;
};
using KernelKind = sph::Kernel;
}  // namespace solvo::akinci

/// Psi_b = rho0 V_b, V_b = 1 / sum_k W(x_b - x_k) over boundary neighbours k
/// (Akinci 2012, eq. 4 and 5), for every boundary particle.
SOLVO_DECLARE_KERNEL(void, akinci_psi,
                     (Backend & b, GridView grid, akinci::BoundaryViews v, Real rest_density,
                      Real h, akinci::KernelKind kernel))
/// The force each boundary particle receives from the fluid's pressure: the opposite of
/// eq. 10's contribution to each fluid neighbour, F_b = sum_f m_f Psi_b p_f / rho_f^2 grad W_fb.
SOLVO_DECLARE_KERNEL(void, akinci_reaction,
                     (Backend & b, GridView grid, akinci::BoundaryViews v, Real h,
                      akinci::KernelKind kernel))
