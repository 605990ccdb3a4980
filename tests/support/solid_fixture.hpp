#pragma once
// A scene's `solids:` entry for tests: a shape sampled on a grid, as a scene block with
// `sampler: grid` would give (no sampling cache).
#include <string>
#include <utility>

#include "plugin_fixture.hpp"
#include "solvo/geometry/shape_catalog.hpp"
#include "solvo/solids/solids.hpp"
#include "solvo/sph/phase_change.hpp"
#include "solvo/sph/rigid_contracts.hpp"

namespace solvo::test {

/// A cube of edge `edge` (m) centred at `centre`.
inline geometry::ShapePtr cube_at(Vec3 centre, double edge) {
  return geometry::make_transformed(
      geometry::make_box({edge, edge, edge}),
      {{centre.x, centre.y, centre.z}, geometry::Mat3d::identity(), 1});
}

/// A fixed solid `name` of `shape`, sampled on a grid at `spacing` (m), density 1000 kg/m^3.
inline solids::SolidSpec grid_solid(const std::string& name, geometry::ShapePtr shape,
                                    double spacing) {
  solids::SolidSpec spec;
  spec.name = name;
  spec.location = "test";
  spec.shape = std::move(shape);
  spec.sampler_name = "grid";
  auto plugin = create_plugin(PluginKind::sampler, "grid", {});
  spec.sampler.reset(dynamic_cast<geometry::Sampler*>(plugin.release()));
  spec.spacing = spacing;
  spec.cache = false;
  return spec;
}

}  // namespace solvo::test
