#include "solvo/sph/fluid_material.hpp"

#include <algorithm>
#include <cmath>

#include "solvo/error.hpp"
#include "solvo/particle_set.hpp"
#include "solvo/sph/lattice.hpp"

namespace solvo::sph {

FluidMaterial read_fluid_material(const Parameters& p, const std::string& plugin) {
  FluidMaterial m{};
  m.spacing = p.real("spacing");
  m.block_min = p.vec3("block_min");
  m.block_max = p.vec3("block_max");
  for (int a = 0; a < 3; ++a)
    if (!(at(m.block_min, a) < at(m.block_max, a)))
      throw Error(plugin + ": block_min must lie below block_max on every axis (" +
                  p.location("block_min") + ")");
  m.h = m.spacing * p.real("support_factor");
  m.rest_density = Real(p.real("rest_density"));
  m.alpha = Real(p.real("alpha"));
  m.nu = Real(p.real("viscosity"));
  m.gravity = p.vec3("gravity");
  m.kernel = p.string("kernel") == "muller" ? Kernel::muller : Kernel::cubic_spline;
  const std::string viscosity = p.string("viscosity_model");
  m.viscosity = viscosity == "laminar"  ? Viscosity::laminar
                : viscosity == "morris" ? Viscosity::morris
                                        : Viscosity::artificial;
  m.sound_speed = p.real("speed_of_sound");
  if (m.sound_speed == 0) {
    const double g = norm(m.gravity);
    if (g == 0)
      throw Error(plugin + ": without gravity, give speed_of_sound explicitly (" +
                  p.location("speed_of_sound") + ")");
    const double height = double(m.block_max.y) - double(m.block_min.y);
    m.sound_speed = 10.0 * std::sqrt(2.0 * g * height);
  }
  m.mass = double(m.rest_density) / lattice_sum(m.kernel, m.spacing, m.h);
  const double count = block_lattice_count(m.block_min, m.block_max, m.spacing);
  if (count > double(max_particles))
    throw Error(plugin + ": the fluid block holds " + std::to_string(count) +
                " particles at this spacing (" + p.location("spacing") + ")");
  return m;
}

}  // namespace solvo::sph
