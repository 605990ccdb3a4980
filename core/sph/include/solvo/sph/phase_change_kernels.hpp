#pragma once
// The shared phase change (solid -> fluid), written once for every phenomenon that detaches
// solid particles: dissolution (Eq. 2-3 energy), erosion (per-layer E0), melting (Eq. 6).
// A phenomenon fills `energy` and `threshold`; these kernels apply the criterion, the
// exposure rule and the change of phase with the density ratio (paper section 6.2).
#include <cstdint>

#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"

namespace solvo::sph {

/// The columns the phase change reads and writes.
struct PhaseChangeViews {
  const Vec3* x;
  std::int32_t* phase;
  std::int32_t* body;
  Real* mass;              ///< solid: Akinci Psi (the fluid's view of it); fluid: particle mass
  const Real* solid_mass;  ///< m_s = rho_s V / N, the mass a detached particle carries
  const Real* energy;      ///< E_s, gathered by the phenomenon
  const Real* threshold;   ///< E0 per particle
  Real* changed_at;        ///< time of the phase change, -1 before
  Real* solid_fraction;    ///< phi_s: how much of its kernel solids and walls fill
  const Real* exposure_support;  ///< h_e of the exposure rule's kernel (solid support only)
  Real* exposure_volume;         ///< V_e = 1 / sum over solids of W(x_s - x_k, h_e) (solid support)
  Index n;
};

/// The criterion: E_s > E0, and, with the exposure rule, phi_s <= exposure (the particle is
/// at the surface: detached inside a solid, a fluid particle would be crushed by the boundary
/// pressure and shot out).
struct PhaseChangeRule {
  Real h;             ///< support of phi_s's poly6 kernel (the fluid's)
  Real rest_density;  ///< rho0: a wall's volume is Psi_b / rho0 (Akinci 2012)
  Real exposure;      ///< the largest phi_s at which a particle may detach
  /// phi_s over a kernel of the solid's own scale (exposure_support, volumes V_e) instead of
  /// the fluid's h with the Akinci volumes Psi_b / rho0.
  bool solid_support = false;
};

/// What a detachment tells the boundary (sph::SolidsChanged): with `marks`, it marks the
/// particles within sqrt(radius2) of the detached one (marks[k] = 1) and sets *flag to
/// `marked` unless it is set; without, *flag = `all`. Nothing when flag is null. The flag's
/// values, for the kernels that set and read it:
struct ChangedSolids {
  static constexpr Index all = 1;     ///< every solid's Psi is due
  static constexpr Index marked = 2;  ///< only the marked solids' Psi is due
  Index* flag = nullptr;
  Index* marks = nullptr;
  Real radius2 = 0;
};

}  // namespace solvo::sph

/// With PhaseChangeRule::solid_support, the exposure volumes V_e = 1 / sum_k W(x_s - x_k, h_e)
/// of every solid particle over the solid particles k within its h_e (itself included), where
/// *stale is non-zero (nullptr: always); then clears *stale on the device. Nothing otherwise.
SOLVO_DECLARE_KERNEL(void, phase_change_exposure_volumes,
                     (Backend & b, GridView grid, sph::PhaseChangeViews v, sph::PhaseChangeRule r,
                      Index* stale))
/// The solid fraction phi_s of the solid particles past E0 (the rule needs it only there), or
/// of all with `all` (for an exported column): the sum over solids and walls of
/// (Psi_b / rho0) W(x_s - x_b, h), or with solid_support of V_b W(x_s - x_b, h_e) with V_b the
/// exposure volume of a solid particle and Psi_b / rho0 of a wall.
SOLVO_DECLARE_KERNEL(void, phase_change_exposure,
                     (Backend & b, GridView grid, sph::PhaseChangeViews v, sph::PhaseChangeRule r,
                      bool all))
/// Exposed solid particles past E0 become fluid: phase fluid, body -1, mass m_s (mass is
/// conserved, so the density ratio rho_s / rho0 sets the volume change), changed_at = time;
/// each tells the boundary (sph::SolidsChanged, through `changed`) and sets
/// *exposure_stale = 1 when given.
SOLVO_DECLARE_KERNEL(void, phase_change_detach,
                     (Backend & b, GridView grid, sph::PhaseChangeViews v, sph::PhaseChangeRule r,
                      double time, sph::ChangedSolids changed, Index* exposure_stale))
