// dfsph + akinci2012 on every backend: a hydrostatic tank's pressure, the density error of a
// dam break at every step, time steps against wcsph's, the walls' reaction against the
// fluid's weight, the divergence guard and load-time errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "backend_fixture.hpp"
#include "by_id.hpp"
#include "plugin_fixture.hpp"
#include "solvo/builtin_plugins.hpp"
#include "solvo/phase.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"

using namespace solvo;

namespace {

using Keys = std::map<std::string, std::string>;

/// A fluid block in a closed tank, fluid and walls from the plugins by name.
std::unique_ptr<Simulation> tank(Backend& b, const std::string& fluid_plugin, double end,
                                 double dt_max, Vec3 block_max, Vec3 box_max, Keys fluid = {},
                                 double output_interval = 0) {
  TimeSettings t;
  t.end_time = end;
  t.dt_max = dt_max;
  t.output_interval = output_interval;
  auto sim = std::make_unique<Simulation>(b, t);
  fluid.insert(
      {{"spacing", "0.01"},
       {"block_min", "[0, 0, 0]"},
       {"block_max", "[" + std::to_string(block_max.x) + ", " + std::to_string(block_max.y) + ", " +
                         std::to_string(block_max.z) + "]"}});
  sim->add_plugin(fluid_plugin, test::create_plugin(PluginKind::fluid, fluid_plugin, fluid));
  sim->add_plugin("akinci2012",
                  test::create_plugin(PluginKind::boundary, "akinci2012",
                                      {{"box_min", "[0, 0, 0]"},
                                       {"box_max", "[" + std::to_string(box_max.x) + ", " +
                                                       std::to_string(box_max.y) + ", " +
                                                       std::to_string(box_max.z) + "]"},
                                       {"open_top", "false"}}));
  sim->initialise();
  return sim;
}

/// The small dam break of test_wcsph: 8 x 16 x 4 fluid particles at 1 cm in a 0.3 x 0.2 x
/// 0.04 m tank.
std::unique_ptr<Simulation> dam_break(Backend& b, const std::string& plugin, double end,
                                      double dt_max, Keys fluid = {}) {
  return tank(b, plugin, end, dt_max, {0.08f, 0.16f, 0.04f}, {0.3f, 0.2f, 0.04f}, std::move(fluid));
}

/// Average density error (rho - rho0)^+ / rho0 over the fluid, from the density column (the
/// density pass of the last step: the state the step before it left).
double density_error(const Simulation& sim) {
  const auto rho = sim.particles().download<Real>("density");
  const auto phase = sim.particles().download<std::int32_t>("phase");
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < rho.size(); ++i) {
    if (phase[i] != phase::fluid) continue;
    sum += std::max(0.0, double(rho[i]) / 1000.0 - 1.0);
    ++n;
  }
  return sum / n;
}

}  // namespace

// [long]: 15 s here, 5 minutes under AddressSanitizer, which leaves it out (SOLVO_TEST_SPEC).
TEST_CASE("dfsph: a tank at rest holds p = rho0 g (H - y) in every layer", "[dfsph][long]") {
  // 10 x 20 x 10 = 2 000 fluid particles at d = 1 cm, H = 0.2 m, in a 0.1 x 0.3 x 0.1 m tank;
  // 2 s, the pressure equivalent averaged over every step of the last second (about three
  // periods of the tank's slosh, 0.36 s), per 2 cm layer (15 s on 2 CPU cores). Settled for
  // 0.6 s and averaged over 0.2 s the layers came within 0.76 to 2.1 % of rho0 g H, by the
  // rounding of the backend and of the warm start.
  const double H = 0.2, d = 0.01, h = 0.02, g = 9.81, rho0 = 1000, end = 2.0;
  // Tolerances of 1e-4: the default 1e-3 lets the column fall through 0.1 % of its height
  // before the solve holds it, and it rings; alpha 0.1 damps the settling.
  Keys keys{{"max_density_error", "1e-4"}, {"max_divergence_error", "1e-4"}, {"alpha", "0.1"}};
  auto sim =
      tank(test::backend(), "dfsph", end, 2e-3, {0.1f, 0.2f, 0.1f}, {0.1f, 0.3f, 0.1f}, keys, 0.01);
  const int layers = 10;
  std::vector<double> sum(layers, 0.0);
  std::vector<int> count(layers, 0);
  double reaction = 0, weight = 0;
  int reactions = 0;
  std::int64_t outputs = sim->outputs_written();
  while (sim->advance()) {
    if (sim->time() < end - 1.0) continue;
    const auto x = sim->particles().download<Vec3>("position");
    const auto p = sim->particles().download<Real>("pressure");
    const auto m = sim->particles().download<Real>("mass");
    const auto phase = sim->particles().download<std::int32_t>("phase");
    const bool output = sim->outputs_written() > outputs;
    outputs = sim->outputs_written();
    const auto force = sim->particles().download<Vec3>("boundary_force");
    double fy = 0;
    weight = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (phase[i] == phase::boundary) fy += double(force[i].y);
      if (phase[i] != phase::fluid) continue;
      weight += g * double(m[i]);
      // Within h of a wall Akinci's term (the wall pushes with p_i alone) needs about twice
      // the pressure to hold the fluid, and the layers above feel that: the interior
      // columns (at least h from the side walls), from the fourth layer (3 h above the
      // floor) up.
      if (x[i].x < h || x[i].x > 0.1 - h || x[i].z < h || x[i].z > 0.1 - h) continue;
      const int layer = std::min(layers - 1, std::max(0, int(x[i].y / 0.02f)));
      sum[std::size_t(layer)] += double(p[i]);
      ++count[std::size_t(layer)];
    }
    if (output) reaction += fy, ++reactions;
  }
  // The pressure of a summation density clamped at zero vanishes at the top layer's centres,
  // H - d / 2, not at the block's top face. The third layer (2 h to 3 h above the floor)
  // still answers to the floor's excess: -0.76 % of rho0 g H on OpenMP, -1.19 % and -1.20 %
  // on CUDA (an H100, an H200), and -2.04 % on OpenMP with tolerances of 1e-5, while the
  // layers above it stayed within 0.9 % in each (the top one; the others within 0.6 %;
  // 2026-12-24); it is reported, and the layers from 3 h up checked.
  double worst = 0;
  std::vector<double> measured(layers);
  for (int l = 2; l < layers; ++l) {
    const double y = 0.02 * l + 0.01;
    const double expected = rho0 * g * (H - d / 2 - y);
    measured[std::size_t(l)] = sum[std::size_t(l)] / count[std::size_t(l)];
    const double error = (measured[std::size_t(l)] - expected) / (rho0 * g * H);
    INFO("layer " << l << ": " << measured[std::size_t(l)] << " Pa, expected " << expected
                  << " Pa (" << 100 * error << " % of rho0 g H)");
    if (l == 2) continue;
    CHECK(std::abs(error) < 0.01);
    worst = std::max(worst, std::abs(error));
  }
  const double third = (measured[2] - rho0 * g * (H - d / 2 - 0.05)) / (rho0 * g * H);
  // The gradient from the fourth to the ninth layer: rho0 g within 3 % (the layers' 1 % of
  // rho0 g H at both ends would allow 4 % over those 0.10 m: 2 x 1 % x 0.2 / 0.10).
  const double slope = (measured[3] - measured[8]) / (0.02 * 5);
  INFO("pressure gradient " << slope << " Pa/m");
  CHECK(slope == Approx(rho0 * g).epsilon(0.03));
  // The walls carry the fluid's weight: their reaction (akinci2012, from `pressure`).
  REQUIRE(reactions > 0);
  // Sampled at the 40 outputs of the window (akinci2012 writes boundary_force there), from the
  // pressure equivalent of those steps: 1.011 (OpenMP) to 1.016 (CUDA) measured, 2 % allowed.
  const double ratio = -reaction / reactions / weight;
  INFO("walls' vertical reaction / weight " << ratio);
  CHECK(ratio == Approx(1).epsilon(0.02));
  // Nothing moves much: the column stands (no drop: rest density at every depth).
  const auto v = sim->particles().download<Vec3>("velocity");
  const auto phase = sim->particles().download<std::int32_t>("phase");
  double vmax = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (phase[i] == phase::fluid) vmax = std::max(vmax, double(norm(v[i])));
  INFO("largest speed " << vmax << " m/s");
  CHECK(vmax < 0.1);  // 5 % of sqrt(2 g H)
  WARN("hydrostatic tank: layers from 3 h up within "
       << 100 * worst << " % of rho0 g H (the third layer " << 100 * third << " %), gradient "
       << slope / (rho0 * g) << " rho0 g, reaction " << ratio << " of the weight, largest speed "
       << vmax << " m/s, " << sim->step() << " steps");
}

TEST_CASE("dfsph: a dam break keeps the density error within 0.1 % at every step", "[dfsph]") {
  auto sim = dam_break(test::backend(), "dfsph", 0.5, 5e-3);
  std::map<std::string, double> m;
  double worst_solver = 0, worst_actual = 0;
  while (sim->advance()) {
    m = sim->measures();
    worst_solver = std::max(worst_solver, m["dfsph.density_error"]);
    worst_actual = std::max(worst_actual, density_error(*sim));
    REQUIRE(m["dfsph.density_error"] <= 0.001);
  }
  const auto x = sim->particles().download<Vec3>("position");
  const auto phase = sim->particles().download<std::int32_t>("phase");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (phase[i] != phase::fluid) continue;
    INFO("particle " << i << " at " << x[i].x << ", " << x[i].y << ", " << x[i].z);
    REQUIRE((x[i].x >= 0 && x[i].x <= 0.3f && x[i].y >= 0 && x[i].y <= 0.2f && x[i].z >= 0 &&
             x[i].z <= 0.04f));
  }
  WARN("dam break: " << sim->step() << " steps to 0.5 s; density error, largest: predicted "
                     << 100 * worst_solver << " %, summed " << 100 * worst_actual
                     << " %; mean iterations " << m["dfsph.mean_density_iterations"]
                     << " (density), " << m["dfsph.mean_divergence_iterations"] << " (divergence)");
  // The density summed at the next step differs from the solve's linear prediction by the
  // motion's second order: measured 0.20 % at cfl 0.4, 0.13 % at 0.2, 0.103 % at 0.1
  // (docs/dfsph.md). A regression guard at 2.5 times the tolerance.
  CHECK(worst_actual <= 0.0025);
}

TEST_CASE("dfsph: time steps several times wcsph's at the same spacing", "[dfsph]") {
  const double end = 0.3;
  auto df = dam_break(test::backend(), "dfsph", end, 0.02);
  df->run();
  auto wc = dam_break(test::backend(), "wcsph", end, 0.02);
  wc->run();
  const double ratio = double(wc->step()) / double(df->step());
  WARN("dam break to " << end << " s: dfsph " << df->step() << " steps, wcsph " << wc->step()
                       << " steps: ratio " << ratio);
  REQUIRE(ratio > 3);
}

TEST_CASE("dfsph: dt_start ramps the step up by at most 5 % a step", "[dfsph]") {
  // From rest the CFL does not bind: without the ramp the first step is dt_max's. With
  // dt_start 0.1 ms the first is 0.1 ms and each next at most 5 % longer, until dt_max
  // (20 ms: 77 steps of growth) or the CFL binds; the run to 0.2 s takes more steps.
  const double end = 0.2, dt_max = 0.02, start = 1e-4;
  auto plain = dam_break(test::backend(), "dfsph", end, dt_max);
  plain->advance();
  CHECK(plain->dt() == Approx(dt_max));
  plain->run();
  auto ramped = dam_break(test::backend(), "dfsph", end, dt_max, {{"dt_start", "1e-4"}});
  std::vector<double> dts;
  ramped->run([&](const Simulation& s) { dts.push_back(s.dt()); });
  REQUIRE(dts.size() > 20);
  CHECK(dts[0] == Approx(start));
  double worst = 0;
  for (std::size_t i = 1; i + 1 < dts.size(); ++i)  // the last lands on the end time
    worst = std::max(worst, dts[i] / dts[i - 1]);
  INFO("largest growth " << worst << "; " << dts.size() << " steps ramped, " << plain->step()
                         << " without");
  CHECK(worst <= 1.05 * (1 + 1e-9));
  CHECK(worst > 1.04);  // it does grow, at the ramp's rate while nothing else binds
  CHECK(ramped->step() > plain->step());
}

TEST_CASE("dfsph: the divergence guard names the step, particle and field", "[dfsph]") {
  auto sim = dam_break(test::backend(), "dfsph", 0.01, 1e-3);
  ParticleSet& ps = sim->particles();
  auto v = ps.download<Vec3>("velocity");
  const auto phase = ps.download<std::int32_t>("phase");
  const auto id = ps.download<std::int32_t>("id");
  std::size_t k = 0;
  while (phase[k] != phase::fluid) ++k;
  v[k].y = std::numeric_limits<Real>::quiet_NaN();
  ps.upload("velocity", v);
  REQUIRE_THROWS_AS(sim->advance(), DivergenceError);
  try {
    sim->advance();
  } catch (const DivergenceError& e) {
    REQUIRE_THAT(e.what(), Catch::Contains("dfsph: step 0") &&
                               Catch::Contains("(id " + std::to_string(id[k]) + ")") &&
                               Catch::Contains("non-finite"));
  }
}

TEST_CASE("dfsph: a short dam break agrees with the one-thread reference", "[dfsph]") {
  auto sim = dam_break(test::backend(), "dfsph", 0.1, 5e-3);
  sim->run();
  const auto x = test::by_id<Vec3>(sim->particles(), "position");
  double front = 0;
  for (const Vec3& p : x) front = std::max(front, double(p.x));
  REQUIRE(front > 0.09);  // the water moved
  if (test::backend_is_reference()) {
    WARN("the backend is the one-thread reference: no cross-backend comparison");
    return;
  }
  auto ref = dam_break(test::reference(), "dfsph", 0.1, 5e-3);
  ref->run();
  REQUIRE(sim->step() == ref->step());
  const auto xr = test::by_id<Vec3>(ref->particles(), "position");
  double worst = 0, mean = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    worst = std::max(worst, double(norm(x[i] - xr[i])));
    mean += double(norm(x[i] - xr[i])) / double(x.size());
  }
  INFO("position difference: largest " << worst << " m, mean " << mean << " m after " << sim->step()
                                       << " steps");
  if (test::backend().kind() == BackendKind::openmp) {
    // The same sums in the same order for any thread count; the solves' error sums (double)
    // round differently per thread count, far from changing an iteration count here.
    REQUIRE(worst == 0);
  } else {
    // CUDA's cell order rounds sums differently (as test_wcsph), and a solve that stops at
    // its tolerance may then take one iteration more or less, which the splash amplifies:
    // the largest difference was 1.9e-4 and 5.3e-4 m on an H200 after 27 steps. The bulk
    // within 1 % of the spacing, the worst particle within a tenth of it.
    CHECK(mean < 1e-4);
    REQUIRE(worst < 1e-3);
  }
}

TEST_CASE("dfsph: a neighbour skin reuses the grid and the list with the same pairs", "[dfsph]") {
  // The short dam break with the grid rebuilt every step and with a skin of 0.5 h (dfsph's
  // steps move particles up to cfl d = 0.2 h): the same pairs within h every step in another
  // order, so the runs agree as two cell orders do on CUDA (the test above).
  auto every = dam_break(test::backend(), "dfsph", 0.1, 5e-3);
  every->run();
  auto reused = dam_break(test::backend(), "dfsph", 0.1, 5e-3, {{"neighbour_skin", "0.5"}});
  reused->run();
  INFO("skin 0.5 h: " << reused->grid_builds() << " builds in " << reused->step() << " steps");
  REQUIRE(every->grid_builds() == every->step() + 1);
  REQUIRE(reused->step() == every->step());
  REQUIRE(reused->grid_builds() < every->step());
  const auto x = test::by_id<Vec3>(every->particles(), "position");
  const auto xr = test::by_id<Vec3>(reused->particles(), "position");
  double worst = 0, mean = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    worst = std::max(worst, double(norm(x[i] - xr[i])));
    mean += double(norm(x[i] - xr[i])) / double(x.size());
  }
  INFO("position difference: largest " << worst << " m, mean " << mean << " m");
  CHECK(mean < 1e-4);
  REQUIRE(worst < 1e-3);
}

TEST_CASE("dfsph: akinci2013 surface tension pulls a cube towards a ball", "[dfsph]") {
  // test_wcsph's cube in zero gravity: max / rms radius 1.567 for the lattice cube, 1.291
  // for a ball; akinci2013 adds its forces in a pass of its own after dfsph's.
  const auto roundness = [](double gamma) {
    TimeSettings t;
    t.end_time = 0.1;
    t.dt_max = 1e-3;
    Simulation sim(test::backend(), t);
    sim.add_plugin("dfsph", test::create_plugin(PluginKind::fluid, "dfsph",
                                                {{"spacing", "0.01"},
                                                 {"gravity", "[0, 0, 0]"},
                                                 {"speed_of_sound", "10"},
                                                 {"alpha", "0.1"},
                                                 {"block_min", "[0.1, 0.1, 0.1]"},
                                                 {"block_max", "[0.2, 0.2, 0.2]"}}));
    sim.add_plugin("akinci2012", test::create_plugin(PluginKind::boundary, "akinci2012",
                                                     {{"box_min", "[0, 0, 0]"},
                                                      {"box_max", "[0.3, 0.3, 0.3]"},
                                                      {"open_top", "false"}}));
    sim.add_plugin("akinci2013", test::create_plugin(PluginKind::phenomenon, "akinci2013",
                                                     {{"surface_tension", std::to_string(gamma)}}));
    sim.run();
    const auto x = sim.particles().download<Vec3>("position");
    const auto phase = sim.particles().download<std::int32_t>("phase");
    Vec3 c{0, 0, 0};
    int n = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (phase[i] == phase::fluid) c += x[i], ++n;
    c = (Real(1) / Real(n)) * c;
    double max = 0, sum = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (phase[i] != phase::fluid) continue;
      const double r2 = norm2(x[i] - c);
      max = std::max(max, r2);
      sum += r2;
    }
    return std::sqrt(max / (sum / n));
  };
  const double without = roundness(0), with = roundness(1.0);
  WARN("cube in zero gravity after 0.1 s: max / rms radius " << without << " without, " << with
                                                             << " with surface tension");
  CHECK(without == Approx(1.567).epsilon(0.01));
  CHECK(with < 1.567 - 0.75 * (1.567 - 1.291));
}

namespace {
/// std::cerr into a string while it lives.
struct CaptureErrors {
  std::ostringstream text;
  std::streambuf* old = std::cerr.rdbuf(text.rdbuf());
  ~CaptureErrors() { std::cerr.rdbuf(old); }
};

int occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("dfsph: a solve that does not converge warns once with the step and the error",
          "[dfsph]") {
  CaptureErrors errors;
  auto sim = dam_break(test::backend(), "dfsph", 0.1, 5e-3,
                       {{"max_iterations", "1"}, {"min_iterations", "0"}});
  sim->run();
  const std::string text = errors.text.str();
  INFO(text);
  REQUIRE(occurrences(text, "the constant-density solve did not converge in 1 iterations") == 1);
  REQUIRE_THAT(text, Catch::Contains("warning: dfsph: step ") &&
                         Catch::Contains("average density error") &&
                         Catch::Contains("> max_density_error 0.001"));
}

TEST_CASE("dfsph: an error that keeps growing stops the run with the divergence guard", "[dfsph]") {
  // A runaway, made by hand: after step k every fluid particle's mass grows by 0.5 % + 0.1 k %,
  // so its density does, by more each step, and one iteration per step cannot undo it. The
  // column first sloshes (the error rises, then falls as it spreads), then the error grows by
  // 10 to 25 % a step, far more than any backend's rounding, and the guard stops the run
  // after 10 such steps (step 27 on OpenMP). The step stays at dt_max, 1 ms, where CFL does
  // not bind. (A growth of 1 % a step at 5 ms levelled off where one iteration undid as much
  // as it added: on an H200 its error wavered until the time step collapsed at step 120.
  // Squeezing the column saturated likewise.)
  CaptureErrors errors;
  auto sim = dam_break(test::backend(), "dfsph", 1.0, 1e-3,
                       {{"max_iterations", "1"}, {"min_iterations", "0"}});
  std::string message;
  try {
    while (sim->advance()) {
      ParticleSet& ps = sim->particles();
      auto m = ps.download<Real>("mass");
      const auto phase = ps.download<std::int32_t>("phase");
      for (std::size_t i = 0; i < m.size(); ++i)
        if (phase[i] == phase::fluid) m[i] *= Real(1.005 + 0.001 * double(sim->step()));
      ps.upload("mass", m);
    }
  } catch (const DivergenceError& e) {
    message = e.what();
  }
  INFO("after " << sim->step() << " steps: " << message);
  REQUIRE_THAT(message, Catch::Contains("dfsph: step ") &&
                            Catch::Contains("error grew over 10 unconverged steps"));
}

TEST_CASE("dfsph: bad input is a load-time error naming the key", "[dfsph]") {
  const auto make = [](Keys extra) {
    extra.insert({{"spacing", "0.01"}, {"block_min", "[0, 0, 0]"}, {"block_max", "[1, 1, 1]"}});
    return test::create_plugin(PluginKind::fluid, "dfsph", extra);
  };
  REQUIRE_THROWS_WITH(make({{"max_density_error", "0"}}),
                      Catch::Contains("'max_density_error' is out of range"));
  REQUIRE_THROWS_WITH(make({{"max_density_error", "-0.01"}}),
                      Catch::Contains("'max_density_error' is out of range"));
  REQUIRE_THROWS_WITH(make({{"max_divergence_error", "0"}}),
                      Catch::Contains("'max_divergence_error' is out of range"));
  REQUIRE_THROWS_WITH(make({{"max_iterations", "0"}}),
                      Catch::Contains("'max_iterations' is out of range"));
  REQUIRE_THROWS_WITH(make({{"max_divergence_iterations", "0"}}),
                      Catch::Contains("'max_divergence_iterations' is out of range"));
  REQUIRE_THROWS_WITH(make({{"min_iterations", "5"}, {"max_iterations", "3"}}),
                      Catch::Contains("min_iterations"));
  REQUIRE_NOTHROW(make({}));
}
