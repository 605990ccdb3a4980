#pragma once
// Entry points of dissolution.kernels.inl (paper, section 3: Eq. 2 and 3).
#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/sph/excitation.hpp"

namespace solvo::dissolution {

struct Views {
  const Vec3* x;
  const Vec3* v;
  std::int32_t* phase;
  std::int32_t* body;
  Real* mass;               ///< fluid: particle mass; solid: Akinci Psi (the fluid's view of it)
  const Real* density;      ///< fluid density rho_f
  const Real* volume_mass;  ///< m_vs (Eq. 4)
  const Real* solid_mass;   ///< m_s = rho_s V / N, the mass a dissolved particle carries
  const Real* activation;   ///< E0 per particle
  Real* excitation;         ///< E_s
  Real* dissolved_at;       ///< time of the phase change, -1 before
  Real* solid_fraction;     ///< phi_s: how much of its kernel solids and walls fill
  const Real* exposure_support;  ///< h_e of the exposure rule's kernel (solid support only)
  Real* exposure_volume;         ///< V_e = 1 / sum over solids of W(x_s - x_k, h_e) (solid support)
  Index n;
};

struct Settings {
  Real h;  ///< support of the poly6 kernel (the fluid's)
  sph::ExcitationConstants excitation;
  Real rest_density;
  Real exposure;  ///< a particle may detach only where phi_s <= exposure (at the surface)
  /// phi_s over a kernel of the solid's own scale (exposure_support, volumes V_e) instead
  /// of the fluid's h with the Akinci volumes Psi_b / rho0.
  bool solid_support = false;
};

/// Per-body rigid motion for v_w = omega x r (Eq. 2).
using BodyMotion = sph::BodySpin;

}  // namespace solvo::dissolution

/// fluid_cells[c] = 1 where cell c of the grid holds a fluid particle, else 0 (one entry per
/// cell, nx ny nz).
SOLVO_DECLARE_KERNEL(void, dissolution_fluid_cells,
                     (Backend & b, GridView grid, dissolution::Views v, std::uint8_t* fluid_cells))
/// Eq. 2: E_s += 1/2 m_vs sum_f (m_f / rho_f) (|v_l| + |v_w| + eps)^2 W_poly6(x_s - x_f, h)
/// for every solid particle, scanning only the cells that hold fluid (nothing comes back to
/// the host: the phase change, sph::PhaseChange, runs every step and finds the particles past
/// E0 itself).
SOLVO_DECLARE_KERNEL(void, dissolution_excite,
                     (Backend & b, GridView grid, const std::uint8_t* fluid_cells,
                      dissolution::Views v, dissolution::Settings s,
                      dissolution::BodyMotion motion))
/// With the fluid's force pass summing Eq. 2 (sph::ExcitationRequest): E_s += 1/2 m_vs
/// sums[s] for every solid particle, and sums[s] = 0 for the next step.
SOLVO_DECLARE_KERNEL(void, dissolution_fold_sums, (Backend & b, dissolution::Views v, Real* sums))
