// The drag plugin against the analytic decay v(t) = v0 exp(-t / tau), on the backend the
// test runs on (solvo's harness: solvo_add_backend_test registers it once per backend, and
// test::backend() is that backend).
#include <catch2/catch.hpp>
#include <cmath>

#include "backend_fixture.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"

TEST_CASE("drag decays velocities exponentially and exports speed") {
  solvo::load_plugin_library(DRAG_LIBRARY);
  const auto& info = solvo::Registry::instance().get(solvo::PluginKind::phenomenon, "drag");
  solvo::Diagnostics errors;
  const auto params = solvo::Parameters::bind(
      "drag", info.schema, solvo::MapSource({{"relaxation_time", "0.5"}}), errors);
  REQUIRE(errors.empty());

  solvo::TimeSettings t;
  t.end_time = 1.0;
  t.dt_max = 1e-2;
  solvo::Simulation sim(solvo::test::backend(), t);
  sim.add_plugin("drag", info.create(params));
  sim.particles().append(2);
  sim.particles().upload("velocity", std::vector<solvo::Vec3>{{1, 0, 0}, {0, -2, 0}});
  sim.run();

  const auto v = sim.particles().download<solvo::Vec3>("velocity");
  const auto speed = sim.particles().download<solvo::Real>("speed");
  const double decay = std::exp(-1.0 / 0.5);
  // Exact integration (the factor exp(-dt / tau) is the host's): only rounding, about one
  // ulp per step over 100 steps, and CUDA's fast square root in the speed, a few ulp.
  REQUIRE(v[0].x == Approx(decay).epsilon(1e-5));
  REQUIRE(v[1].y == Approx(-2 * decay).epsilon(1e-5));
  REQUIRE(speed[1] == Approx(2 * decay).epsilon(1e-5));
  REQUIRE(sim.particles().info("speed").exported);
}

TEST_CASE("a negative relaxation time is rejected by the declaration") {
  solvo::load_plugin_library(DRAG_LIBRARY);
  const auto& info = solvo::Registry::instance().get(solvo::PluginKind::phenomenon, "drag");
  solvo::Diagnostics errors;
  solvo::Parameters::bind("drag", info.schema, solvo::MapSource({{"relaxation_time", "-1"}}),
                          errors);
  REQUIRE_THAT(errors.str(), Catch::Contains("out of range (0, inf)"));
}
