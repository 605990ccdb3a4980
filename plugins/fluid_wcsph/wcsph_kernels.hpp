#pragma once
// Entry points of wcsph.kernels.inl: the weakly compressible SPH solver's passes.
#include <cstdint>

#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/neighbour_list.hpp"
#include "solvo/sph/excitation.hpp"
#include "solvo/sph/settings.hpp"
#include "solvo/sph/viscosity.hpp"

namespace solvo::wcsph {

/// What the fluid passes read of the particle set (views of its columns).
struct FluidViews {
  Vec3* x;
  Vec3* v;
  Vec3* a;
  const std::int32_t* phase;
  const Real* mass;  ///< fluid: particle mass; boundary: Akinci 2012 Psi_b = rho0 V_b
  Real* density;
  Real* pressure;
  const Real* boundary_viscosity;  ///< Akinci 2012 friction coefficient of boundary particles
  Vec3* surface_normal;  ///< Akinci 2013 eq. 5, summed by the force pass; null: not wanted
  /// Akinci 2013 surface tension and adhesion added by the force pass, with the normals of
  /// the previous step (sph::SurfaceTensionRequest); null: not wanted (needs surface_normal).
  const Vec3* previous_normal;
  /// Recorded by the density pass for fluid particles, read by the force pass; count null:
  /// no list, both scan the grid.
  NeighbourListView neighbours;
  /// Eq. 2's sums of the dissolution plugin (sph::ExcitationRequest): the force pass adds
  /// each fluid neighbour's term to a solid particle's entry; null: not wanted.
  Real* excitation_sums;
  const std::int32_t* body;  ///< rigid body of each particle (with excitation_sums)
  /// Viscosity `morris`: each boundary particle's fluid velocity extrapolated to it (Adami et
  /// al. 2012), from wcsph_wall_velocity; null: not wanted.
  Vec3* wall_velocity;
  Index n;
};

using KernelKind = sph::Kernel;
using ViscosityKind = sph::Viscosity;

struct FluidParameters {
  Real h;             ///< support radius
  Real rest_density;  ///< rho0
  Real stiffness;     ///< Tait B = rho0 c^2 / gamma
  Real gamma;         ///< Tait exponent
  Real sound_speed;   ///< c
  Real alpha;         ///< artificial viscosity (Monaghan 1992)
  Real nu;            ///< kinematic viscosity, laminar model (m^2/s)
  Vec3 gravity;
  KernelKind kernel;
  ViscosityKind viscosity;
  sph::WallPressureModel wall_pressure;     ///< p_b of boundary neighbours
  Real surface_tension = 0;                 ///< Akinci 2013 gamma, with FluidViews::previous_normal
  Real adhesion = 0;                        ///< Akinci 2013 beta, with FluidViews::previous_normal
  sph::ExcitationConstants excitation;      ///< Eq. 2-3's, with FluidViews::excitation_sums
  sph::BodySpin spin{nullptr, nullptr, 0};  ///< v_w of Eq. 2 per body
};

struct StepCheck {
  Real v2, a2;          ///< largest squared speed and acceleration of fluid particles
  Index first_invalid;  ///< first fluid particle with a non-finite or out-of-domain state, or n
};

}  // namespace solvo::wcsph

/// Density by summation over all neighbours (Müller 2003 eq. 3 with Akinci 2012 eq. 6 for
/// boundary neighbours), then pressure from the Tait equation (Becker & Teschner 2007 eq. 7).
/// With a neighbour list (f.neighbours) it records the list when `record`, else reads it.
SOLVO_DECLARE_KERNEL(void, wcsph_density,
                     (Backend & b, GridView grid, wcsph::FluidViews f, wcsph::FluidParameters p,
                      bool record))
/// Accelerations: gravity, symmetric pressure forces (Müller 2003 eq. 10, in the
/// symmetric form of Monaghan 1992), viscosity, and Akinci 2012 boundary pressure (eq. 10)
/// and friction (eq. 11); with f.surface_normal, Akinci 2013's surface normals (eq. 5) too;
/// with f.previous_normal, Akinci 2013's surface tension and adhesion (eq. 1-8) as well; with
/// f.excitation_sums, Eq. 2's terms of the solid neighbours (Jiang et al. 2018).
SOLVO_DECLARE_KERNEL(void, wcsph_forces,
                     (Backend & b, GridView grid, wcsph::FluidViews f, wcsph::FluidParameters p))
/// Adami, Hu & Adams 2012 eq. 22: at each boundary particle the Shepard-interpolated velocity
/// of the fluid around it, sum_f v_f W_bf / sum_f W_bf (0 where no fluid is near), for the
/// no-slip viscous term (the force pass uses 2 v_b - that, the wall's velocity mirrored).
SOLVO_DECLARE_KERNEL(void, wcsph_wall_velocity,
                     (Backend & b, GridView grid, wcsph::FluidViews f, wcsph::FluidParameters p))
/// Symplectic Euler: v += a dt, x += v dt, fluid particles only.
SOLVO_DECLARE_KERNEL(void, wcsph_integrate, (Backend & b, wcsph::FluidViews f, Real dt))
/// One pass for the time step and the divergence guard: the largest squared speed and
/// acceleration over fluid particles, and the first one whose position or velocity is not
/// finite or whose position lies outside [lo, hi] (n when there is none).
SOLVO_DECLARE_KERNEL(wcsph::StepCheck, wcsph_check,
                     (Backend & b, wcsph::FluidViews f, Vec3 lo, Vec3 hi))
/// The same, queued into `out` (backend memory) without waiting.
SOLVO_DECLARE_KERNEL(void, wcsph_check_to,
                     (Backend & b, wcsph::FluidViews f, Vec3 lo, Vec3 hi, wcsph::StepCheck* out))
