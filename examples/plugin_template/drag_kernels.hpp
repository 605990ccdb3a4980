#pragma once
#include "solvo/kernel.hpp"
#include "solvo/vec3.hpp"
#include "solvo/view.hpp"

/// v *= exp(-dt / tau), speed = |v|.
SOLVO_DECLARE_KERNEL(void, drag_step,
                     (Backend & b, View<Vec3> velocity, View<Real> speed, Real factor))
