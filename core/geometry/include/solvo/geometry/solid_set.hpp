#pragma once
// What the solids plugin publishes (Simulation::shared<SolidSet>()) for the plugins that
// move, bound and change the solids: each solid's shape, its particles at start and the
// material data that plugins declared for solids (Plugin::declare_solid).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "solvo/geometry/shape.hpp"
#include "solvo/parameters.hpp"

namespace solvo::geometry {

struct SolidInfo {
  std::string name;
  int body = 0;            ///< the `body` column value of its particles
  std::int64_t count = 0;  ///< particles at start
  double volume = 0;       ///< m^3
  double density = 0;      ///< kg/m^3
  double spacing = 0;      ///< (V / N)^(1/3)
  ShapePtr shape;
  std::string motion = "fixed";
  Vec3 velocity{0, 0, 0}, angular_velocity{0, 0, 0};
  /// The keys a plugin declared for solids (its declare_solid()), bound for this solid, by
  /// plugin name; a plugin that declares none, or is not in the scene, has no entry.
  std::map<std::string, Parameters> material;

  /// This solid's keys of plugin `plugin`, or nullptr.
  const Parameters* material_of(const std::string& plugin) const {
    auto it = material.find(plugin);
    return it == material.end() ? nullptr : &it->second;
  }
};

struct SolidSet {
  std::vector<SolidInfo> solids;
};

}  // namespace solvo::geometry
