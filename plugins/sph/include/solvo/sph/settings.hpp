#pragma once
// What the fluid solver publishes (Simulation::share) for the plugins whose sums must use
// the same kernel and support: boundaries, dissolution, surface tension.
#include "solvo/config.hpp"

namespace solvo::sph {

enum class Kernel : int { muller, cubic_spline };

struct Settings {
  Real support_radius;  ///< h
  Real rest_density;    ///< rho0
  Real sound_speed;     ///< c
  Kernel kernel;
};

}  // namespace solvo::sph
