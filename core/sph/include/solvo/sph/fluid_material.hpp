#pragma once
// What wcsph and dfsph read alike from their keys: the block of fluid and its spacing, the
// support radius, rest density, kernel, viscosity model and coefficients, gravity and the
// reference speed c; with the particle mass that puts the block's lattice at rest density.
#include <string>

#include "solvo/parameters.hpp"
#include "solvo/sph/settings.hpp"
#include "solvo/sph/viscosity.hpp"
#include "solvo/vec3.hpp"

namespace solvo::sph {

struct FluidMaterial {
  double spacing;             ///< d
  Vec3 block_min, block_max;  ///< the initial block of fluid
  double h;                   ///< support radius: support_factor d
  Real rest_density;          ///< rho0
  Real alpha;                 ///< artificial viscosity (Monaghan 1992)
  Real nu;                    ///< kinematic viscosity of the laminar and morris models
  Vec3 gravity;
  Kernel kernel;
  Viscosity viscosity;
  /// c: speed_of_sound, or where that is 0, 10 sqrt(2 |g| H) for the block's height H.
  double sound_speed;
  /// rho0 / sum_j W over a perfect lattice of spacing d: summation gives rho0 on it (not
  /// rho0 d^3, which is off by the kernel's lattice sum, several per cent for poly6 at h = 2d).
  double mass;
};

/// Reads the keys of fluid plugin `plugin` (spacing, support_factor, rest_density, kernel,
/// viscosity_model, alpha, viscosity, gravity, speed_of_sound, block_min, block_max). Errors
/// name the plugin and the key's place: a block that is empty along an axis, no gravity
/// without a speed_of_sound, a block of more particles than a set holds.
FluidMaterial read_fluid_material(const Parameters& p, const std::string& plugin);

/// Sets the fields a fluid solver's parameters share with the material (h, rest_density,
/// alpha, nu, gravity, kernel, viscosity, sound_speed).
template <class FluidParameters>
void set_fluid_parameters(const FluidMaterial& m, FluidParameters& p) {
  p.h = Real(m.h);
  p.rest_density = m.rest_density;
  p.alpha = m.alpha;
  p.nu = m.nu;
  p.gravity = m.gravity;
  p.kernel = m.kernel;
  p.viscosity = m.viscosity;
  p.sound_speed = Real(m.sound_speed);
}

}  // namespace solvo::sph
