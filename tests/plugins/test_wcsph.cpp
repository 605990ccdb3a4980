// wcsph + akinci2012 on every backend: rest density at start, agreement with the one-thread
// reference on a short dam break, the divergence guard, and load-time errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "akinci2013_views.hpp"
#include "backend_fixture.hpp"
#include "by_id.hpp"
#include "plugin_fixture.hpp"
#include "solvo/builtin_plugins.hpp"
#include "solvo/phase.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/kernels.hpp"
#include "solvo/sph/settings.hpp"
#include "wcsph_views.hpp"

using namespace solvo;

namespace {

using Keys = std::map<std::string, std::string>;

/// A small dam break: 8 x 16 x 4 fluid particles at 1 cm in a 0.3 x 0.2 x 0.04 m tank; with
/// `surface_tension`, akinci2013 too (which reads the fluid's neighbour list).
std::unique_ptr<Simulation> dam_break(Backend& b, double end, Keys fluid = {},
                                      bool surface_tension = false) {
  TimeSettings t;
  t.end_time = end;
  t.dt_max = 1e-3;
  auto sim = std::make_unique<Simulation>(b, t);
  fluid.insert(
      {{"spacing", "0.01"}, {"block_min", "[0, 0, 0]"}, {"block_max", "[0.08, 0.16, 0.04]"}});
  sim->add_plugin("wcsph", test::create_plugin(PluginKind::fluid, "wcsph", fluid));
  sim->add_plugin("akinci2012",
                  test::create_plugin(PluginKind::boundary, "akinci2012",
                                      {{"box_min", "[0, 0, 0]"}, {"box_max", "[0.3, 0.2, 0.04]"}}));
  if (surface_tension)
    sim->add_plugin("akinci2013", test::create_plugin(PluginKind::phenomenon, "akinci2013", {}));
  sim->initialise();
  return sim;
}

/// The dam break with surface tension, run for 0.05 s.
std::unique_ptr<Simulation> tension_dam_break(Keys fluid) {
  auto sim = dam_break(test::backend(), 0.05, std::move(fluid), true);
  sim->run();
  return sim;
}

using test::by_id;

}  // namespace

TEST_CASE("the initial block is at rest density inside", "[wcsph]") {
  auto sim = dam_break(test::backend(), 1e-4);
  sim->advance();  // one density pass
  const auto x = sim->particles().download<Vec3>("position");
  const auto rho = sim->particles().download<Real>("density");
  const auto phase = sim->particles().download<std::int32_t>("phase");
  int checked = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    // at least h = 2 cm from the free surfaces (top, right); walls are below and behind
    if (phase[i] != phase::fluid || x[i].y > 0.14f || x[i].x > 0.06f) continue;
    ++checked;
    INFO("particle at " << x[i].x << ", " << x[i].y << ", " << x[i].z);
    // The mass is calibrated on the lattice sum and walls have the lattice volume, so fluid
    // on the lattice is at rest density up to float rounding, next to walls too.
    REQUIRE(double(rho[i]) == Approx(1000.0).epsilon(1e-4));
  }
  REQUIRE(checked > 0);
}

TEST_CASE("a hydrostatic start follows the Tait law with depth", "[wcsph]") {
  auto sim = dam_break(test::backend(), 1e-4, {{"hydrostatic_start", "true"}});
  sim->advance();
  const auto x = sim->particles().download<Vec3>("position");
  const auto rho = sim->particles().download<Real>("density");
  const auto phase = sim->particles().download<std::int32_t>("phase");
  // c = 10 sqrt(2 g H), B = rho0 c^2 / 7, rho = rho0 (1 + rho0 g depth / B)^(1/7)
  const double H = 0.16, c = 10 * std::sqrt(2 * 9.81 * H), B = 1000 * c * c / 7;
  int checked = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (phase[i] != phase::fluid || x[i].y > 0.14f || x[i].x > 0.06f) continue;
    ++checked;
    const double expected = 1000 * std::pow(1 + 1000 * 9.81 * (H - x[i].y) / B, 1.0 / 7);
    // masses vary linearly with depth, so the summation is exact to second order in the
    // spacing; 2e-5 is about ten float ulps of 1000
    REQUIRE(double(rho[i]) == Approx(expected).epsilon(2e-5));
  }
  REQUIRE(checked > 0);
}

TEST_CASE("a short dam break agrees with the one-thread reference", "[wcsph]") {
  auto sim = dam_break(test::backend(), 0.05);
  sim->run();
  const auto x = by_id<Vec3>(sim->particles(), "position");
  const auto phase = by_id<std::int32_t>(sim->particles(), "phase");
  // On every backend, the physics: the water moved (the front advanced from 8 cm) and stayed
  // in the 0.3 x 0.2 x 0.04 m tank (the walls' particles sit within a spacing outside it).
  double front = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (phase[i] != phase::fluid) continue;
    front = std::max(front, double(x[i].x));
    REQUIRE(x[i].x > -0.01f);
    REQUIRE(x[i].x < 0.31f);
    REQUIRE(x[i].y > -0.01f);
    REQUIRE(x[i].z > -0.01f);
    REQUIRE(x[i].z < 0.05f);
  }
  REQUIRE(front > 0.09);
  if (test::backend_is_reference()) {
    WARN("the backend is the one-thread reference: no cross-backend comparison");
    return;
  }
  auto ref = dam_break(test::reference(), 0.05);
  ref->run();
  REQUIRE(sim->step() == ref->step());
  const auto xr = by_id<Vec3>(ref->particles(), "position");
  double worst = 0;
  for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, double(norm(x[i] - xr[i])));
  INFO("largest position difference " << worst << " m after " << sim->step() << " steps");
  if (test::backend().kind() == BackendKind::openmp) {
    // The grid order and every sum are the same for any thread count: bit for bit.
    REQUIRE(worst == 0);
  } else {
    // CUDA orders particles within a cell by atomics, so sums round differently and SPH
    // amplifies that; 1 % of the spacing is far below any physical difference.
    REQUIRE(worst < 1e-4);
  }
}

TEST_CASE("the divergence guard names the step, particle and field", "[wcsph]") {
  auto sim = dam_break(test::backend(), 0.01);
  ParticleSet& ps = sim->particles();
  auto v = ps.download<Vec3>("velocity");
  const auto phase = ps.download<std::int32_t>("phase");
  const auto id = ps.download<std::int32_t>("id");
  std::size_t k = 0;
  while (phase[k] != phase::fluid) ++k;
  v[k].y = std::numeric_limits<Real>::quiet_NaN();
  ps.upload("velocity", v);
  bool diverged = false;
  try {
    sim->advance();
  } catch (const DivergenceError& e) {
    diverged = true;
    REQUIRE_THAT(e.what(), Catch::Contains("step 0") &&
                               Catch::Contains("(id " + std::to_string(id[k]) + ")") &&
                               Catch::Contains("non-finite"));
  }
  REQUIRE(diverged);
}

TEST_CASE("a fluid block outside its container is an error", "[wcsph]") {
  TimeSettings t;
  t.end_time = 0.1;
  Simulation sim(test::backend(), t);
  sim.add_plugin("wcsph", test::create_plugin(PluginKind::fluid, "wcsph",
                                              {{"spacing", "0.01"},
                                               {"block_min", "[0, 0, 0]"},
                                               {"block_max", "[0.5, 0.1, 0.1]"}}));
  sim.add_plugin("akinci2012",
                 test::create_plugin(PluginKind::boundary, "akinci2012",
                                     {{"box_min", "[0, 0, 0]"}, {"box_max", "[0.3, 0.3, 0.3]"}}));
  REQUIRE_THROWS_WITH(sim.initialise(), Catch::Contains("lies outside the container"));
  REQUIRE_THROWS_WITH(test::create_plugin(PluginKind::fluid, "wcsph",
                                          {{"spacing", "0.01"},
                                           {"rest_density", "-1"},
                                           {"block_min", "[0, 0, 0]"},
                                           {"block_max", "[1, 1, 1]"}}),
                      Catch::Contains("'rest_density' is out of range"));
  REQUIRE_THROWS_WITH(test::create_plugin(PluginKind::fluid, "wcsph",
                                          {{"spacing", "0.01"},
                                           {"cfl", "1.5"},
                                           {"block_min", "[0, 0, 0]"},
                                           {"block_max", "[1, 1, 1]"}}),
                      Catch::Contains("'cfl' is out of range"));
}

namespace {
/// max / rms distance from the centroid of the fluid: 1.567 for the 10^3 lattice cube of
/// this test, 1.29 for a uniform ball (sqrt(5/3)).
double roundness(const ParticleSet& ps) {
  const auto x = ps.download<Vec3>("position");
  const auto phase = ps.download<std::int32_t>("phase");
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
}

double cube_in_zero_gravity(double gamma, bool in_fluid_pass = true) {
  TimeSettings t;
  t.end_time = 0.1;
  t.dt_max = 1e-3;
  Simulation sim(test::backend(), t);
  sim.add_plugin("wcsph", test::create_plugin(PluginKind::fluid, "wcsph",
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
  sim.add_plugin("akinci2013",
                 test::create_plugin(PluginKind::phenomenon, "akinci2013",
                                     {{"surface_tension", std::to_string(gamma)},
                                      {"in_fluid_pass", in_fluid_pass ? "true" : "false"}}));
  sim.run();
  return roundness(sim.particles());
}
}  // namespace

TEST_CASE("surface tension pulls a cube of fluid towards a ball", "[akinci2013]") {
  const double cube = 1.567, ball = 1.291;
  // In the fluid's force pass (previous step's normals) and in akinci2013's own (this step's).
  const double with = cube_in_zero_gravity(1.0), own = cube_in_zero_gravity(1.0, false);
  const double without = cube_in_zero_gravity(0.0);
  INFO("max/rms radius after 0.1 s: " << with << " with surface tension (" << own
                                      << " in its own pass), " << without << " without");
  // Without surface tension nothing acts on the cube: it keeps its shape within 1 %.
  REQUIRE(without == Approx(cube).epsilon(0.01));
  // With it, at least three quarters of the way to a ball (measured: 1.23 either way).
  REQUIRE(with < cube - 0.75 * (cube - ball));
  REQUIRE(own < cube - 0.75 * (cube - ball));
  // The normals one step late change the shape by far less than the way to the ball.
  REQUIRE(std::fabs(with - own) < 0.05 * (cube - ball));
}

namespace {
/// The dam break with akinci2013 (keys `tension`) and an extra Vec3 column, 30 steps in: the
/// lattice broken up, a free surface with normals of order one.
std::unique_ptr<Simulation> dam_break_with_surface_tension(const Keys& tension,
                                                           const std::string& column) {
  auto sim = std::make_unique<Simulation>(test::backend(), TimeSettings{});
  sim->add_plugin("wcsph", test::create_plugin(PluginKind::fluid, "wcsph",
                                               {{"spacing", "0.01"},
                                                {"block_min", "[0, 0, 0]"},
                                                {"block_max", "[0.08, 0.16, 0.04]"}}));
  sim->add_plugin("akinci2012",
                  test::create_plugin(PluginKind::boundary, "akinci2012",
                                      {{"box_min", "[0, 0, 0]"}, {"box_max", "[0.3, 0.2, 0.04]"}}));
  sim->add_plugin("akinci2013", test::create_plugin(PluginKind::phenomenon, "akinci2013", tension));
  sim->particles().add_field<Vec3>(column, "1", false);
  sim->initialise();
  for (int k = 0; k < 30; ++k) sim->advance();
  return sim;
}
}  // namespace

TEST_CASE("Akinci 2013 surface normals (eq. 5) from the fluid's force pass and akinci2013's own",
          "[akinci2013]") {
  // A dam break with surface tension, 30 steps in (the lattice broken up): at the next
  // forces stage, the normals wcsph summed in its force pass, and those of akinci2013's own
  // pass (for fluids that do not sum them), against h sum_j m_j / rho_j grad W_ij over the
  // fluid neighbours, summed directly in double precision.
  auto sim = dam_break_with_surface_tension({}, "own_pass_normal");
  const Real h = sim->shared<sph::Settings>()->support_radius;
  std::vector<Vec3> x, fused, own;
  std::vector<Real> m, rho;
  std::vector<std::int32_t> phase;
  sim->schedule(Stage::forces, "probe", [&](Simulation& s) {
    ParticleSet& ps = s.particles();
    const akinci2013::Views v = akinci2013::views_of(ps, "own_pass_normal");
    SOLVO_RUN_KERNEL(s.backend(), akinci2013_normals, s.grid().view(), v,
                     akinci2013::Coefficients{h, 1000, 1, 0, sph::Kernel::muller});
    x = ps.download<Vec3>("position");
    fused = ps.download<Vec3>("surface_normal");
    own = ps.download<Vec3>("own_pass_normal");
    m = ps.download<Real>("mass");
    rho = ps.download<Real>("density");
    phase = ps.download<std::int32_t>("phase");
  });
  sim->advance();
  const sph::SpikyGradient grad(h);
  double largest = 0, fused_error = 0, own_error = 0;
  int fluid = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (phase[i] != phase::fluid) continue;
    ++fluid;
    double n[3] = {0, 0, 0};
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (j == i || phase[j] != phase::fluid) continue;
      const Vec3 xij = x[i] - x[j];
      const Real r = std::sqrt(dot(xij, xij));
      if (!(r < h)) continue;
      const Vec3 g = grad.grad(xij, r);
      for (int k = 0; k < 3; ++k) n[k] += double(m[j]) / double(rho[j]) * double(at(g, k));
    }
    double e_fused = 0, e_own = 0, len = 0;
    for (int k = 0; k < 3; ++k) {
      n[k] *= double(h);
      len += n[k] * n[k];
      e_fused = std::max(e_fused, std::fabs(double(at(fused[i], k)) - n[k]));
      e_own = std::max(e_own, std::fabs(double(at(own[i], k)) - n[k]));
    }
    largest = std::max(largest, std::sqrt(len));
    fused_error = std::max(fused_error, e_fused);
    own_error = std::max(own_error, e_own);
  }
  INFO(fluid << " fluid particles; largest |n| " << largest << "; largest error: force pass "
             << fused_error << ", akinci2013's pass " << own_error);
  REQUIRE(fluid == 8 * 16 * 4);
  REQUIRE(largest > 0.3);  // the free surface is there: normals of order one
  // Single precision over some 30 neighbours: 1e-5 of normals of order one.
  CHECK(fused_error < 1e-5);
  CHECK(own_error < 1e-5);
}

TEST_CASE("surface tension in the fluid's force pass adds what akinci2013's own pass adds",
          "[akinci2013]") {
  // The dam break with surface tension and adhesion, 30 steps in. At the next forces stage,
  // on the same state and with the same normals: wcsph's force pass followed by akinci2013's
  // own pass, against wcsph's force pass that adds surface tension itself (given this step's
  // normals as its "previous" ones). Only where the sums happen differs.
  auto sim = dam_break_with_surface_tension({{"surface_tension", "2"}, {"adhesion", "1"}},
                                            "test_previous");
  const Real h = sim->shared<sph::Settings>()->support_radius;
  wcsph::FluidParameters p{};
  p.h = h;
  p.rest_density = 1000;
  p.stiffness = 1000 * 100 / 7.0f;
  p.gamma = 7;
  p.sound_speed = 10;
  p.alpha = 0.02f;
  p.gravity = Vec3{0, -9.81f, 0};
  p.kernel = sph::Kernel::muller;
  p.viscosity = wcsph::ViscosityKind::artificial;
  std::vector<Vec3> fluid_only, separate, fused;
  std::vector<std::int32_t> phase;
  sim->schedule(Stage::forces, "probe", [&](Simulation& s) {
    ParticleSet& ps = s.particles();
    wcsph::FluidViews f = wcsph::views_of(ps);
    f.surface_normal = ps.field<Vec3>("surface_normal").data;
    SOLVO_RUN_KERNEL(s.backend(), wcsph_forces, s.grid().view(), f, p);
    fluid_only = ps.download<Vec3>("acceleration");
    SOLVO_RUN_KERNEL(s.backend(), akinci2013_forces, s.grid().view(), NeighbourListView{},
                     akinci2013::views_of(ps),
                     akinci2013::Coefficients{h, 1000, 2, 1, sph::Kernel::muller});
    separate = ps.download<Vec3>("acceleration");
    ps.upload("test_previous", ps.download<Vec3>("surface_normal"));
    f.previous_normal = ps.field<Vec3>("test_previous").data;
    p.surface_tension = 2;
    p.adhesion = 1;
    SOLVO_RUN_KERNEL(s.backend(), wcsph_forces, s.grid().view(), f, p);
    fused = ps.download<Vec3>("acceleration");
    phase = ps.download<std::int32_t>("phase");
  });
  sim->advance();
  double largest = 0, tension = 0, error = 0;
  for (std::size_t i = 0; i < phase.size(); ++i) {
    if (phase[i] != phase::fluid) continue;
    largest = std::max(largest, double(norm(separate[i])));
    tension = std::max(tension, double(norm(separate[i] - fluid_only[i])));
    error = std::max(error, double(norm(fused[i] - separate[i])));
  }
  INFO("largest |a| " << largest << " m/s^2, largest surface tension and adhesion " << tension
                      << ", largest difference " << error);
  REQUIRE(tension > 1.0);  // surface tension and adhesion act, at a tenth of g or more
  // Single precision, the same terms summed in another order: 1e-5 of the largest |a|.
  REQUIRE(error < 1e-5 * largest);
}

TEST_CASE("the per-step neighbour list gives the grid's sums", "[wcsph][akinci2013]") {
  // The dam break with surface tension, its fluid passes reading the neighbours the density
  // pass recorded (capacity 96, the default), scanning the grid (0), and both (20: the
  // particles with more neighbours, most of them, scan the grid again).
  const auto run = [](const std::string& capacity) {
    const auto sim = tension_dam_break({{"neighbour_list", capacity}});
    return by_id<Vec3>(sim->particles(), "position");
  };
  const auto grid = run("0");
  for (const char* capacity : {"96", "20"}) {
    const auto listed = run(capacity);
    REQUIRE(listed.size() == grid.size());
    double worst = 0;
    for (std::size_t i = 0; i < grid.size(); ++i)
      worst = std::max(worst, double(norm(listed[i] - grid[i])));
    INFO("capacity " << capacity << ": largest position difference " << worst << " m");
    if (test::backend().kind() == BackendKind::openmp)
      REQUIRE(worst == 0);  // the same neighbours in the same order: bit for bit
    else
      REQUIRE(worst < 1e-4);  // cells ordered by atomics, as in the reference test above
  }
}

TEST_CASE("a neighbour skin reuses the grid and the list with the same pairs",
          "[wcsph][akinci2013]") {
  // The dam break with surface tension (which reads the fluid's list) with the grid rebuilt
  // every step and with a skin of 0.2 h: the same pairs within h every step, met in another
  // order (cells of 1.2 h / 2), so the runs agree to rounding, as two cell orders do on CUDA.
  const auto run = [](const std::string& skin, std::int64_t* builds, std::int64_t* steps) {
    const auto sim = tension_dam_break({{"neighbour_skin", skin}});
    *builds = sim->grid_builds();
    *steps = sim->step();
    return by_id<Vec3>(sim->particles(), "position");
  };
  std::int64_t builds = 0, steps = 0, reused_builds = 0, reused_steps = 0;
  const auto every = run("0", &builds, &steps);
  const auto reused = run("0.2", &reused_builds, &reused_steps);
  INFO("skin 0.2 h: " << reused_builds << " builds in " << reused_steps << " steps");
  REQUIRE(builds == steps + 1);  // the initial build and one a step
  REQUIRE(reused_steps == steps);
  REQUIRE(reused_builds > 1);
  REQUIRE(reused_builds < steps / 3);
  REQUIRE(reused.size() == every.size());
  double worst = 0;
  for (std::size_t i = 0; i < every.size(); ++i)
    worst = std::max(worst, double(norm(reused[i] - every[i])));
  INFO("largest position difference " << worst << " m after " << steps << " steps");
  REQUIRE(worst < 1e-4);
}

TEST_CASE("the walls' reaction is opposite to their force on the fluid", "[wcsph]") {
  // Sum over fluid of m a = M g + (force of the walls on the fluid): the fluid-fluid terms
  // cancel in pairs. The walls' boundary_force column must sum to minus that force, with
  // Akinci's single pressure term and with the mirrored and hydrostatic wall pressures.
  for (const Keys& keys : {Keys{}, Keys{{"kernel", "cubic_spline"}},
                           Keys{{"kernel", "cubic_spline"}, {"wall_pressure", "mirrored"}},
                           Keys{{"wall_pressure", "hydrostatic"}},
                           Keys{{"kernel", "cubic_spline"}, {"wall_pressure", "hydrostatic"}}}) {
    auto sim = dam_break(test::backend(), 0.05, keys);
    sim->run();
    const ParticleSet& ps = sim->particles();
    const auto phase = ps.download<std::int32_t>("phase");
    const auto m = ps.download<Real>("mass");
    const auto a = ps.download<Vec3>("acceleration");
    const auto f = ps.download<Vec3>("boundary_force");
    double ma[3] = {0, 0, 0}, reaction[3] = {0, 0, 0}, weight = 0;
    for (std::size_t i = 0; i < phase.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        if (phase[i] == phase::fluid) ma[k] += double(m[i]) * double(at(a[i], k));
        if (phase[i] == phase::boundary) reaction[k] += double(at(f[i], k));
      }
      if (phase[i] == phase::fluid) weight += 9.81 * double(m[i]);
    }
    std::string setting;
    for (const auto& [key, value] : keys) setting += key + " " + value + "; ";
    INFO("settings: " << setting);
    INFO("sum m a = " << ma[0] << ", " << ma[1] << "; reaction " << reaction[0] << ", "
                      << reaction[1] << "; weight " << weight);
    CHECK(std::fabs(reaction[1] - weight) > 0.05 * weight);  // the walls do work here ...
    // ... and the wall force on the fluid, sum m a - M g, is minus the reaction. The
    // reaction is taken after the last move (positions advanced by v dt): 1 % of M g.
    CHECK(std::fabs(ma[0] + reaction[0]) < 0.01 * weight);
    CHECK(std::fabs(ma[1] + weight + reaction[1]) < 0.01 * weight);
  }
}
