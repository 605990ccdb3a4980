// gravity_box against the analytic ballistic trajectory, on every backend.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "backend_fixture.hpp"
#include "plugin_fixture.hpp"
#include "solvo/builtin_plugins.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"

using namespace solvo;

namespace {

std::unique_ptr<Simulation> make(std::map<std::string, std::string> params, double end_time,
                                 double dt) {
  TimeSettings t;
  t.end_time = end_time;
  t.dt_max = dt;
  auto sim = std::make_unique<Simulation>(test::backend(), t);
  sim->add_plugin("gravity_box",
                  test::create_plugin(PluginKind::phenomenon, "gravity_box", params));
  sim->initialise();
  return sim;
}

// Exact up to rounding: each step rounds position and velocity once, so the error grows at
// most linearly with the step count, by about one unit in the last place per step.
// An integrator that is only first-order accurate misses by g t dt / 2 (1.5e-3 m here).
double rounding_bound(std::int64_t steps, double magnitude) {
  return 4.0 * double(steps) * std::numeric_limits<Real>::epsilon() * (1.0 + magnitude);
}

}  // namespace

TEST_CASE("free fall follows x0 + v0 t + g t^2 / 2", "[gravity_box]") {
  auto sim = make({{"block_min", "[0.2, 0.8, 0.3]"},
                   {"block_max", "[0.3, 0.9, 0.4]"},
                   {"spacing", "0.05"},
                   {"initial_velocity", "[0.5, 0, 0.2]"}},
                  0.3, 1e-3);
  const auto x0 = sim->particles().download<Vec3>("position");
  const auto id0 = sim->particles().download<std::int32_t>("id");
  REQUIRE(x0.size() == 27);
  sim->run();
  const double t = sim->time();
  REQUIRE(t == Approx(0.3).margin(1e-12));
  const auto x = sim->particles().download<Vec3>("position");
  const auto v = sim->particles().download<Vec3>("velocity");
  const double tol = rounding_bound(sim->step(), 1.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    REQUIRE(std::abs(x[i].x - (x0[i].x + 0.5 * t)) < tol);
    REQUIRE(std::abs(x[i].y - (x0[i].y - 0.5 * 9.81 * t * t)) < tol);
    REQUIRE(std::abs(x[i].z - (x0[i].z + 0.2 * t)) < tol);
    REQUIRE(std::abs(v[i].y - (-9.81 * t)) < rounding_bound(sim->step(), 9.81 * t));
  }
}

TEST_CASE("bounces follow the analytic trajectory for restitution 1 and 0.5", "[gravity_box]") {
  for (double e : {1.0, 0.5}) {
    const double h = 0.5, g = 9.81;
    const double T = std::sqrt(2 * h / g);     // first contact
    const double up = e * g * T;               // rebound speed
    const double end = T + 2 * up / g - 1e-3;  // just before the second contact
    auto sim = make({{"block_min", "[0.5, 0.5, 0.5]"},
                     {"block_max", "[0.5, 0.5, 0.5]"},
                     {"spacing", "0.1"},
                     {"restitution", std::to_string(e)}},
                    end, 1e-3);
    REQUIRE(sim->particles().size() == 1);
    double worst = 0, apex = 0;
    while (sim->advance()) {
      const double t = sim->time();
      const double y = sim->particles().download<Vec3>("position")[0].y;
      const double expected =
          t < T ? h - 0.5 * g * t * t : up * (t - T) - 0.5 * g * (t - T) * (t - T);
      worst = std::max(worst, std::abs(y - expected));
      if (t > T) apex = std::max(apex, y);
    }
    INFO("restitution " << e << ", worst deviation " << worst);
    REQUIRE(worst < rounding_bound(sim->step(), 1.0));
    // The apex after the bounce is e^2 h (sampled at steps: within g dt^2 / 8).
    REQUIRE(apex == Approx(e * e * h).margin(g * 1e-6 / 8 + rounding_bound(sim->step(), 1.0)));
  }
}

TEST_CASE("with restitution 0 particles come to rest on the floor", "[gravity_box]") {
  auto sim = make({{"block_min", "[0.4, 0.2, 0.4]"},
                   {"block_max", "[0.6, 0.4, 0.6]"},
                   {"spacing", "0.1"},
                   {"restitution", "0"}},
                  0.5, 2e-3);
  sim->run();
  for (const Vec3& x : sim->particles().download<Vec3>("position")) REQUIRE(x.y == 0);
  for (const Vec3& v : sim->particles().download<Vec3>("velocity")) REQUIRE(v.y == 0);
}

TEST_CASE("bad gravity_box parameters are load-time errors", "[gravity_box]") {
  REQUIRE_THROWS_WITH(
      make({{"block_min", "[0.5, 0.5, 0.5]"}, {"block_max", "[1.5, 0.6, 0.6]"}, {"spacing", "0.1"}},
           1, 1e-3),
      Catch::Contains("must lie inside the box"));
  REQUIRE_THROWS_WITH(
      make({{"block_min", "[0, 0, 0]"}, {"block_max", "[1, 1, 1]"}, {"spacing", "1e-5"}}, 1, 1e-3),
      Catch::Contains("particles at this spacing"));
  REQUIRE_THROWS_WITH(
      make({{"block_min", "[0, 0, 0]"}, {"block_max", "[1, 1, 1]"}, {"spacing", "-1"}}, 1, 1e-3),
      Catch::Contains("'spacing'") && Catch::Contains("out of range"));
}
