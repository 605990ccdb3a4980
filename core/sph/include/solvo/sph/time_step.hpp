#pragma once
// The time-step conditions the fluid solvers share (wcsph, dfsph); each adds its own Courant
// condition (wcsph: on the speed of sound, dfsph: on the fastest particle).
#include <algorithm>
#include <cmath>

namespace solvo::sph {

/// `dt` lowered to the force condition on the largest acceleration squared `a2`,
/// 0.25 sqrt(d / |a|) (Monaghan 1992; Becker & Teschner 2007 sec. 4), and, for a physical
/// viscosity `nu` > 0, to the viscous one, 0.125 d^2 / nu (Morris, Fox & Zhu 1997),
/// both on the particle spacing d.
inline double force_and_viscous_step(double dt, double d, double a2, double nu) {
  if (a2 > 0) dt = std::min(dt, 0.25 * std::sqrt(d / std::sqrt(a2)));
  if (nu > 0) dt = std::min(dt, 0.125 * d * d / nu);
  return dt;
}

}  // namespace solvo::sph
