#pragma once
// Entry points of dfsph.kernels.inl: the divergence-free SPH solver's passes (Bender &
// Koschier 2015, 2017).
#include <cstdint>

#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/neighbour_list.hpp"
#include "solvo/sph/settings.hpp"
#include "solvo/sph/viscosity.hpp"

namespace solvo::dfsph {

/// What the passes read and write of the particle set (views of its columns).
struct FluidViews {
  Vec3* x;
  Vec3* v;
  Vec3* a;  ///< non-pressure acceleration of this step (gravity, viscosity, other plugins')
  const std::int32_t* phase;
  const Real* mass;  ///< fluid: particle mass; boundary: Akinci 2012 Psi_b = rho0 V_b
  Real* density;
  Real* pressure;  ///< the pressure equivalent rho_i^2 (kappa_i / dt^2 + kappa_v_i / dt)
  const Real* boundary_viscosity;
  Real* alpha;      ///< Bender's factor alpha_i / rho_i: 1 / (|sum m grad W|^2 + sum |m grad W|^2)
  Real* error;      ///< this iteration's density error: rho*_i - rho0 or D rho_i / Dt (>= 0)
  Real* stiffness;  ///< this iteration's k_i = kappa_i / rho_i, in this step's units
  /// The step's stiffness k_i summed over the iterations, times dt^2 (density) and dt
  /// (divergence): free of the step size, so that the next step's warm start, with its own
  /// dt, applies the same position (density) and velocity (divergence) correction.
  Real* kappa;
  Real* kappa_v;
  std::int32_t* count;  ///< neighbours (fluid and boundary, itself included)
  Vec3* wall_velocity;  ///< viscosity morris: Adami 2012 extrapolated velocity; null otherwise
  NeighbourListView neighbours;  ///< recorded by the density pass; count null: none
  Index n;
};

using KernelKind = sph::Kernel;
using ViscosityKind = sph::Viscosity;
/// Which solve a pass serves: the constant-density one (errors rho*_i - rho0) or the
/// divergence-free one (errors D rho_i / Dt).
enum class Solve : int { density, divergence };

struct FluidParameters {
  Real h;             ///< support radius
  Real rest_density;  ///< rho0
  Real sound_speed;   ///< reference speed of the artificial viscosity and wall friction
  Real alpha;         ///< artificial viscosity (Monaghan 1992)
  Real nu;            ///< kinematic viscosity of the laminar and morris models (m^2/s)
  Vec3 gravity;
  KernelKind kernel;
  ViscosityKind viscosity;
  /// The divergence solve skips particles with fewer neighbours (Bender & Koschier 2017,
  /// SPlisHSPlasH: 20 in 3-D): at a free surface D rho / Dt is not a compression.
  int min_neighbours;
};

struct StepCheck {
  Real v2, a2;          ///< largest squared speed and non-pressure acceleration of fluid
  Index first_invalid;  ///< first fluid particle with a non-finite or out-of-domain state, or n
};

}  // namespace solvo::dfsph

/// Density by summation (Akinci 2012 eq. 6 with boundary neighbours' Psi_b) and Bender's
/// factor alpha_i / rho_i (Bender & Koschier 2017 eq. 11), recording the neighbour list.
SOLVO_DECLARE_KERNEL(void, dfsph_density,
                     (Backend & b, GridView grid, dfsph::FluidViews f, dfsph::FluidParameters p,
                      bool record))
/// Non-pressure accelerations: gravity, viscosity, wall friction (written, not added: the
/// first writer of `acceleration` in the forces stage).
SOLVO_DECLARE_KERNEL(void, dfsph_forces,
                     (Backend & b, GridView grid, dfsph::FluidViews f, dfsph::FluidParameters p))
/// Adami, Hu & Adams 2012 eq. 22 at boundary particles (viscosity morris).
SOLVO_DECLARE_KERNEL(void, dfsph_wall_velocity,
                     (Backend & b, GridView grid, dfsph::FluidViews f, dfsph::FluidParameters p))
/// The errors of one solve with the current velocities and this iteration's stiffness
/// from them; returns the sum of the errors over fluid particles.
SOLVO_DECLARE_KERNEL(double, dfsph_predict,
                     (Backend & b, GridView grid, dfsph::FluidViews f, dfsph::FluidParameters p,
                      Real dt, dfsph::Solve solve))
/// The same pass without the sum: on a GPU nothing waits for it (an iteration whose error
/// decides nothing).
SOLVO_DECLARE_KERNEL(void, dfsph_predict_only,
                     (Backend & b, GridView grid, dfsph::FluidViews f, dfsph::FluidParameters p,
                      Real dt, dfsph::Solve solve))
/// Warm start: this iteration's stiffness is half the last step's sum where the error is
/// positive, and the sum restarts.
SOLVO_DECLARE_KERNEL(void, dfsph_warm_start,
                     (Backend & b, dfsph::FluidViews f, Real dt, dfsph::Solve solve))
/// v_i -= dt sum_j m_j (k_i + k_j) grad W_ij (boundary: Psi_b (k_i [+ k_i rho_i^2 / rho0^2])),
/// and the stiffness added to this step's sum.
SOLVO_DECLARE_KERNEL(void, dfsph_correct,
                     (Backend & b, GridView grid, dfsph::FluidViews f, dfsph::FluidParameters p,
                      Real dt, dfsph::Solve solve))
/// v += dt a (fluid).
SOLVO_DECLARE_KERNEL(void, dfsph_predict_velocity, (Backend & b, dfsph::FluidViews f, Real dt))
/// x += dt v and the pressure equivalent of this step's two solves (fluid).
SOLVO_DECLARE_KERNEL(void, dfsph_advect, (Backend & b, dfsph::FluidViews f, Real dt))
/// Number of fluid particles.
SOLVO_DECLARE_KERNEL(Index, dfsph_fluid_count, (Backend & b, dfsph::FluidViews f))
/// Largest speed and acceleration, first invalid particle (divergence guard).
SOLVO_DECLARE_KERNEL(dfsph::StepCheck, dfsph_check,
                     (Backend & b, dfsph::FluidViews f, Vec3 lo, Vec3 hi))
