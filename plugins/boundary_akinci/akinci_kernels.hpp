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
  const std::int32_t* body;  ///< walls -1, solids their body id
  const Real* mass;          ///< boundary: Psi_b (written here); fluid: particle mass
  Real* psi_out;             ///< the same column as mass, writable
  const Real* density;
  const Real* pressure;
  Vec3* force;  ///< boundary_force: reaction of the fluid's pressure on each boundary particle
  Index n;
};
using KernelKind = sph::Kernel;
}  // namespace solvo::akinci

/// Psi_b = rho0 V_b, V_b = 1 / sum_k W(x_b - x_k) over neighbours k of the same phase and
/// body (Akinci 2012, eq. 4 and 5), for every particle of phase `target` (walls or solids).
/// With `changed` (device memory, sph::SolidsChanged), only when *changed is non-zero, which
/// it then clears; where it is SolidsChanged::marked, only for the particles of `marks` set
/// (which it clears).
SOLVO_DECLARE_KERNEL(void, akinci_psi,
                     (Backend & b, GridView grid, akinci::BoundaryViews v, Real rest_density,
                      Real h, akinci::KernelKind kernel, std::int32_t target, Index* changed,
                      Index* marks))
/// The force each boundary particle receives from the fluid's pressure: the opposite of
/// eq. 10's contribution to each fluid neighbour, F_b = sum_f m_f Psi_b (p_f / rho_f^2 +
/// p_b / rho0^2) grad W_fb, p_b from the fluid's wall pressure model (sph::WallPressureModel).
/// For wall and solid particles, or solid particles only (`solids_only`).
SOLVO_DECLARE_KERNEL(void, akinci_reaction,
                     (Backend & b, GridView grid, akinci::BoundaryViews v, Real h,
                      akinci::KernelKind kernel, sph::WallPressureModel wall, bool solids_only))

/// Keeps fluid particles inside [lo, hi] (the top face too unless open_top): a particle past a
/// face is put back on it and its outward velocity removed (Müller et al. 2003, sec. 5.1).
SOLVO_DECLARE_KERNEL(void, akinci_contain,
                     (Backend & b, View<Vec3> x, View<Vec3> v, View<const std::int32_t> phase,
                      Vec3 lo, Vec3 hi, bool open_top, int periodic))
