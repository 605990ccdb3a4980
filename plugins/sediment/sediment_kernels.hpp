#pragma once
// The sediment's kernels, once for every backend (sediment.kernels.inl), and the model they
// share with the host (sediment.cpp): a grain of diameter d and density rho_s in fluid of
// density rho_f and dynamic viscosity mu,
//   dv/dt = f(Re_p) (u_f - v) / tau_p + (1 - rho_f / rho_s) g,   tau_p = rho_s d^2 / (18 mu),
// f = 1 (Stokes) or 1 + 0.15 Re_p^0.687 (Schiller & Naumann 1933), Re_p = rho_f |u_f - v| d / mu.
#include <cmath>
#include <cstdint>

#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/phase.hpp"
#include "solvo/sph/kernels.hpp"

namespace solvo::sediment {

enum class DragLaw : int { stokes, schiller_naumann };

/// What each scene solid's grains are, by the `origin` column's value - 1.
struct Grain {
  Real tau;        ///< tau_p = rho_s d^2 / (18 mu), s
  Real buoyancy;   ///< 1 - rho_f / rho_s: the share of g that a grain in fluid feels
  Real diameter;   ///< d, m (Re_p)
  Real contact;    ///< r_c = contact_distance x the solid's spacing (V / N)^(1/3), m
  Real psi;        ///< rho0 V / N: the Akinci volume Psi a deposited particle starts with
  Real fluid_gap;  ///< no fluid particle nearer than this to a grain that deposits, m
  Real spot;       ///< no other grain of a smaller id nearer than this to one that deposits, m
};

/// The model's constants of the run.
struct Model {
  Real h;             ///< the fluid's support radius (poly6 kernel of the interpolation)
  Real rest_density;  ///< rho0: the volume of a fluid particle not summed yet, and rho_f
  Real viscosity;     ///< mu, Pa s (Re_p)
  DragLaw law;
  Vec3 gravity;         ///< g, m/s^2
  Vec3 up;              ///< -g / |g| (0 0 1 where g = 0: then no support is asked)
  Real fluid_shepard;   ///< below this S_f the grain is out of the water: free fall, no drag
  Real deposit_speed;   ///< |v| below this may deposit
  Real deposit_delay;   ///< suspended at least this long, s
  Vec3 lo, hi;          ///< the container the grains stay in
  bool open_top;        ///< the container has no lid (y)
  int periodic;         ///< axes that repeat (bit a for axis a): no faces there, the grid wraps
  const Grain* grains;  ///< by origin - 1
  int grain_count;
  const std::int32_t* accepts;  ///< by body id: 1 where a grain may deposit (fixed solids)
  int body_count;
};

/// The columns the sediment reads and writes.
struct Views {
  Vec3* x;
  Vec3* v;
  std::int32_t* phase;
  std::int32_t* body;
  const std::int32_t* origin;
  Real* mass;               ///< fluid: m; solid: Psi; sediment: m_s (kept from the phase change)
  const Real* density;      ///< the fluid's rho_j (the interpolation's volumes m_j / rho_j)
  std::int32_t* deposited;  ///< 1: solid that settled as sediment
  Real* suspended_for;      ///< time since the particle became sediment, s
  std::int32_t* target;     ///< scratch: the body a grain deposits on this step, -1: none
  Vec3* push;               ///< scratch: the displacement that takes a grain out of a solid
  const std::int32_t* id;
  Index n;
};

/// Up to four detaching phase changes' changed_at and energy columns (sph::Detachments).
struct Detached {
  Real* changed_at[4];
  Real* energy[4];  ///< null where a phase change names none
  int count;
};

/// The drag correction f(Re_p) of the law.
SOLVO_HD inline Real drag_factor(DragLaw law, Real reynolds) {
  if (law == DragLaw::stokes || !(reynolds > Real(0))) return Real(1);
  return Real(1) + Real(0.15) * std::pow(reynolds, Real(0.687));
}

/// One step of dv/dt = (u - v) / tau' + b g with u, tau' = tau / f and b g constant over dt,
/// integrated exactly: v(dt) = w + (v - w) exp(-dt / tau'), w = u + tau' b g (the velocity the
/// grain relaxes to; its terminal velocity in still fluid). Stable for any dt / tau'.
SOLVO_HD inline Vec3 relax(Vec3 v, Vec3 u, Real tau, Vec3 bg, Real dt) {
  const Vec3 w = u + tau * bg;
  return w + std::exp(-dt / tau) * (v - w);
}

}  // namespace solvo::sediment

/// Fluid particles that a phase change detached (a time >= 0 in a changed_at column) become
/// sediment: phase sediment, deposited 0, suspended_for 0 (mass, body -1 and velocity as the
/// phase change left them).
SOLVO_DECLARE_KERNEL(void, sediment_convert, (Backend & b, sediment::Views v, sediment::Detached d))
/// Every grain's velocity over dt (sediment_kernels.hpp), with the fluid's velocity u_f at it
/// from the fluid neighbours in `grid`, Shepard-normalised: u_f = sum_j V_j v_j W_j / S_f,
/// S_f = sum_j V_j W_j, V_j = m_j / rho_j (poly6, h); and its contact: the solid and wall
/// particles within r_c hold it (the component of v towards them, along the mean direction
/// n from them to the grain, is removed) and push it out to r_c from the nearest of them
/// (push = (r_c - r_min) n, applied with the step's move). A grain in contact, supported from
/// below (n . up > 0), slower than deposit_speed, suspended at least deposit_delay, with no
/// fluid particle within fluid_gap and no grain of a smaller id within spot (two grains never
/// deposit on one place) gets target = the body of its nearest solid particle where that body
/// accepts deposits.
SOLVO_DECLARE_KERNEL(void, sediment_velocity,
                     (Backend & b, GridView grid, sediment::Views v, sediment::Model m, Real dt))
/// x += dt v + push for every grain, kept inside the container (the component of v through a face
/// set to 0, as akinci2012's contain does for fluid); those with a target are deposited:
/// phase solid, body target, velocity 0, mass Psi of its solid, deposited 1, the phase
/// changes' energies 0; each sets *solids_changed = 1 (sph::SolidsChanged) when given.
SOLVO_DECLARE_KERNEL(void, sediment_advance,
                     (Backend & b, sediment::Views v, sediment::Model m, sediment::Detached d,
                      Real dt, Index* solids_changed))
