#pragma once
// Viscous pair terms shared by the fluid solvers (wcsph, dfsph), written once for every
// backend. Each returns the acceleration that neighbour j adds to fluid particle i, with
// x_ij = x_i - x_j, grad = grad_i W(x_ij), r2 = |x_ij|^2, eps = 0.01 h^2.
#include "solvo/config.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/phase.hpp"
#include "solvo/vec3.hpp"

namespace solvo::sph {

/// The fluid solvers' viscosity models (key `viscosity_model`): Monaghan 1992's artificial
/// viscosity, Müller 2003's laminar term, Morris, Fox & Zhu 1997.
enum class Viscosity : int { artificial, laminar, morris };

/// Morris, Fox & Zhu 1997 eq. 8 with mu = rho nu, for a fluid neighbour j: the form of the
/// viscous term that converges for shear flows (channels, Poiseuille).
SOLVO_HD SOLVO_INLINE Vec3 morris_fluid(Real nu, Real mj, Real rhoi, Real rhoj, Vec3 xij, Vec3 grad,
                                        Real r2, Real eps, Vec3 vij) {
  return (nu * mj * (rhoi + rhoj) / (rhoi * rhoj) * dot(xij, grad) / (r2 + eps)) * vij;
}

/// Morris 1997 against a wall or solid particle b: no slip, b as a particle of volume
/// Psi_b / rho0 (mu_b = mu_i) moving with v_b_mirror = 2 v_b - v~_b, the wall's velocity
/// mirrored about the fluid velocity extrapolated to it (Adami, Hu & Adams 2012 eq. 23).
SOLVO_HD SOLVO_INLINE Vec3 morris_wall(Real nu, Real psi, Real rest_density, Vec3 xij, Vec3 grad,
                                       Real r2, Real eps, Vec3 vi, Vec3 vb_mirror) {
  return (Real(2) * nu * psi / rest_density * dot(xij, grad) / (r2 + eps)) * (vi - vb_mirror);
}

/// 2 v_b - v~_b, with v~_b from wall_fluid_velocity below (null: v_b itself).
SOLVO_HD SOLVO_INLINE Vec3 mirrored_wall_velocity(const Vec3* extrapolated, const Vec3* v,
                                                  Index b) {
  return extrapolated ? Real(2) * v[b] - extrapolated[b] : v[b];
}

/// Adami 2012 eq. 22: the Shepard-interpolated velocity of the fluid around boundary particle
/// b, sum_f v_f W_bf / sum_f W_bf, or v_b where no fluid is near.
template <class Kernel>
SOLVO_HD SOLVO_INLINE Vec3 wall_fluid_velocity(const GridView& grid, const Vec3* x, const Vec3* v,
                                               const std::int32_t* phase, Index b,
                                               const Kernel& W) {
  Vec3 sum{0, 0, 0};
  Real weight = 0;
  for_each_neighbour(grid, x, x[b], [&](Index j, Vec3, Real r2) {
    if (phase[j] != phase::fluid) return;
    const Real wj = W.W(r2);
    sum += wj * v[j];
    weight += wj;
  });
  return weight > Real(0) ? (Real(1) / weight) * sum : v[b];
}

}  // namespace solvo::sph
