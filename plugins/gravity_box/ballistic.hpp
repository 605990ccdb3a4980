#pragma once
// Exact ballistic motion in an axis-aligned box under constant gravity. Each axis moves
// independently: x(t) = x0 + v0 t + g t^2 / 2 until it meets a wall, where the normal
// velocity is reversed and scaled by the restitution e. The wall contact time is the
// first root of that quadratic, so a step of any size lands where the analytic
// trajectory does (up to rounding); one bounce per axis and step is resolved, and a
// particle that would bounce again within the same step rests on the wall.
#include "solvo/config.hpp"

namespace solvo::gravity_box {

struct AxisState {
  double x, v;
};

/// The earliest t in [0, dt] with x0 + v t + a t^2 / 2 = wall, or a negative value.
SOLVO_HD SOLVO_INLINE double first_contact(double x0, double v, double a, double wall, double dt) {
  const double c = x0 - wall;  // quadratic (a/2) t^2 + v t + c = 0
  const double qa = 0.5 * a;
  double roots[2];
  int count = 0;
  if (qa == 0.0) {
    if (v != 0.0) roots[count++] = -c / v;
  } else {
    const double disc = v * v - 4.0 * qa * c;
    if (disc >= 0.0) {
      // Numerically stable pair of roots (no cancellation).
      const double q = -0.5 * (v + (v >= 0.0 ? sqrt(disc) : -sqrt(disc)));
      if (q != 0.0) roots[count++] = c / q;
      roots[count++] = q / qa;
    }
  }
  double best = -1.0;
  for (int k = 0; k < count; ++k)
    if (roots[k] >= 0.0 && roots[k] <= dt && (best < 0.0 || roots[k] < best)) best = roots[k];
  return best;
}

SOLVO_HD SOLVO_INLINE AxisState advance_axis(AxisState s, double a, double lo, double hi,
                                             double restitution, double dt) {
  const double x1 = s.x + s.v * dt + 0.5 * a * dt * dt;
  if (x1 >= lo && x1 <= hi) return {x1, s.v + a * dt};
  const double wall = x1 < lo ? lo : hi;
  double t = first_contact(s.x, s.v, a, wall, dt);
  if (t < 0.0) t = 0.0;  // started on or (by rounding) just past the wall
  const double v_hit = -restitution * (s.v + a * t);
  const double rest = dt - t;
  AxisState out{wall + v_hit * rest + 0.5 * a * rest * rest, v_hit + a * rest};
  if (out.x < lo || out.x > hi) {  // a second contact within the step: come to rest
    out.x = out.x < lo ? lo : hi;
    out.v = 0.0;
  }
  return out;
}

}  // namespace solvo::gravity_box
