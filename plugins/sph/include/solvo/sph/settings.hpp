#pragma once
// What the fluid solver publishes (Simulation::share) for the plugins whose sums must use
// the same kernel and support: boundaries, dissolution, surface tension.
#include <cmath>

#include "solvo/vec3.hpp"

namespace solvo::sph {

enum class Kernel : int { muller, cubic_spline };

struct Settings {
  Real support_radius;  ///< h
  Real rest_density;    ///< rho0
  Real sound_speed;     ///< c
  Kernel kernel;
  bool mirror_pressure = false;  ///< walls push with p_b = p_i (the reaction too)
};

}  // namespace solvo::sph

namespace solvo::sph {

/// The density of fluid at rest under gravity, from the Tait law (Becker & Teschner 2007
/// eq. 7): rho(depth) = rho0 (1 + rho0 |g| depth / B)^(1/gamma), depth measured down from
/// the initial free surface. The fluid publishes it so that walls start consistent with it.
struct HydrostaticState {
  Vec3 up;         ///< unit vector against gravity
  double surface;  ///< height (along up) of the initial free surface
  double rest_density, gravity, stiffness, gamma;

  double density(Vec3 x) const {
    const double depth = surface - double(dot(x, up));
    if (depth <= 0) return rest_density;
    return rest_density * std::pow(1.0 + rest_density * gravity * depth / stiffness, 1.0 / gamma);
  }
};

}  // namespace solvo::sph
