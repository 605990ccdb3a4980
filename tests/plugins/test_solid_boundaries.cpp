// Solids as Akinci boundaries while they dissolve: their Psi is recomputed only after
// particles dissolved (sph::SolidsChanged), and must stay exactly what the particles
// left give.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <string>

#include "backend_fixture.hpp"
#include "plugin_fixture.hpp"
#include "solid_fixture.hpp"
#include "solvo/phase.hpp"
#include "solvo/simulation.hpp"

using namespace solvo;

namespace {
/// A dam break against a fixed 3 cm cube sampled at 5 mm (grid), with extra akinci2012 keys,
/// dissolving with `specific_activation_energy` when given.
void cube_in_dam_break(Simulation& sim, std::map<std::string, std::string> boundary_keys,
                       const char* specific_activation_energy) {
  sim.add_plugin("wcsph", test::create_plugin(PluginKind::fluid, "wcsph",
                                              {{"spacing", "0.01"},
                                               {"block_min", "[0, 0, 0]"},
                                               {"block_max", "[0.08, 0.16, 0.04]"}}));
  boundary_keys["box_min"] = "[0, 0, 0]";
  boundary_keys["box_max"] = "[0.3, 0.2, 0.04]";
  sim.add_plugin("akinci2012",
                 test::create_plugin(PluginKind::boundary, "akinci2012", boundary_keys));
  sim.add_plugin("solids",
                 std::make_unique<solids::Solids>(std::vector<solids::SolidSpec>{
                     test::grid_solid("cube", test::cube_at({0.17, 0.025, 0.02}, 0.03), 0.005)}));
  if (specific_activation_energy)
    sim.add_plugin(
        "dissolution",
        test::create_plugin(PluginKind::phenomenon, "dissolution",
                            {{"specific_activation_energy", specific_activation_energy}}));
}
}  // namespace

TEST_CASE("a dissolving solid's Psi is that of the particles it has left", "[akinci2012]") {
  // Akinci Psi of solid particles is recomputed only in steps after particles dissolved
  // (sph::SolidsChanged): after a dam break has dissolved part of a cube, every solid
  // particle's Psi (its `mass`) must equal rho0 / sum_k W_poly6 over the solid particles
  // left within h, computed here by brute force.
  TimeSettings t;
  t.end_time = 0.2;
  t.dt_max = 1e-3;
  Backend& b = test::backend();
  Simulation sim(b, t);
  cube_in_dam_break(sim, {}, "5");
  // Psi is recomputed in the neighbours stage, so at the end it belongs to the solid set of
  // the last step's start: the phases after the step before (by id; the grid reorders).
  std::vector<std::int32_t> before_last, last;
  sim.run([&](const Simulation& s) {
    const auto ph = s.particles().download<std::int32_t>("phase");
    const auto id = s.particles().download<std::int32_t>("id");
    before_last = last;
    last.assign(ph.size(), -1);
    for (std::size_t i = 0; i < ph.size(); ++i) last[std::size_t(id[i])] = ph[i];
  });
  const ParticleSet& ps = sim.particles();
  const auto phase = ps.download<std::int32_t>("phase");
  const auto id = ps.download<std::int32_t>("id");
  const auto x = ps.download<Vec3>("position");
  const auto psi = ps.download<Real>("mass");
  std::vector<std::size_t> was_solid;  // at the last neighbours stage
  std::size_t solid_now = 0;
  for (std::size_t i = 0; i < phase.size(); ++i) {
    if (before_last[std::size_t(id[i])] == phase::solid) was_solid.push_back(i);
    solid_now += phase[i] == phase::solid;
  }
  const std::size_t start = 6 * 6 * 6;  // the grid sampler's 5 mm lattice in 3 cm
  INFO(solid_now << " of " << start << " solid particles left");
  REQUIRE(solid_now < start * 9 / 10);  // dissolution went on: Psi had to change
  REQUIRE(solid_now > start / 10);
  const double h = 0.02, pi = 3.14159265358979323846;
  double worst = 0;
  for (std::size_t i : was_solid) {
    if (phase[i] != phase::solid) continue;  // dissolved in the last step: a fluid mass now
    double sum = 0;
    for (std::size_t k : was_solid) {
      const double r2 = double(norm2(x[i] - x[k]));
      if (r2 < h * h) sum += 315 / (64 * pi * std::pow(h, 9)) * std::pow(h * h - r2, 3);
    }
    worst = std::max(worst, std::fabs(double(psi[i]) / (1000 / sum) - 1));
  }
  CHECK(worst < 1e-4);
}

TEST_CASE("solid_volume: particle gives every solid particle Psi = rho0 V / N", "[akinci2012]") {
  // Akinci's eq. 4 over the body's own particles makes the outer layer's volumes larger than
  // the interior's (their sums lack the outside); `solid_volume: particle` uses the solid's
  // V / N for all, as the volume mass does.
  TimeSettings t;
  t.end_time = 0.01;
  t.dt_max = 1e-3;
  for (const char* mode : {"sampled", "particle"}) {
    Simulation sim(test::backend(), t);
    cube_in_dam_break(sim, {{"solid_volume", mode}}, nullptr);
    sim.run();
    const auto* solids = sim.shared<geometry::SolidSet>();
    REQUIRE(solids);
    const auto& info = solids->solids.at(0);
    const double expected = 1000 * info.volume / double(info.count);
    const auto phase = sim.particles().download<std::int32_t>("phase");
    const auto psi = sim.particles().download<Real>("mass");
    double lo = 1e30, hi = 0;
    for (std::size_t i = 0; i < phase.size(); ++i)
      if (phase[i] == phase::solid) {
        lo = std::min(lo, double(psi[i]));
        hi = std::max(hi, double(psi[i]));
      }
    INFO(mode << ": Psi from " << lo << " to " << hi << " kg, rho0 V / N = " << expected);
    if (std::string(mode) == "particle") {
      REQUIRE(lo == Approx(expected).epsilon(1e-6));
      REQUIRE(hi == Approx(expected).epsilon(1e-6));
    } else {
      REQUIRE(hi > 1.5 * lo);  // eq. 4: corners and faces larger than the interior
    }
  }
}
