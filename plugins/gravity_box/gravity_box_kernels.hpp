#pragma once
#include "solvo/kernel.hpp"
#include "solvo/vec3.hpp"
#include "solvo/view.hpp"

namespace solvo::gravity_box {
struct BoxMotion {
  Vec3 gravity;
  Vec3 box_min, box_max;
  Real restitution;
};
}  // namespace solvo::gravity_box

/// Moves every particle one step of exact ballistic motion in the box.
SOLVO_DECLARE_KERNEL(void, gravity_box_step,
                     (Backend & b, View<Vec3> x, View<Vec3> v, gravity_box::BoxMotion motion,
                      double dt))
