// sediment against analytic results and its contracts, on every backend: grains settle at the
// terminal velocity of the drag law (in a still lattice, u_f = 0 exactly, and in a wcsph tank
// at rest, u_f from the SPH sums); the mass balance solid + suspended + deposited = initial
// holds exactly at every step of an erosion scene; the fluid's density sum ignores grains;
// a slow grain resting on a solid deposits and a fast one does not; bad input is an error
// naming the key.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "backend_fixture.hpp"
#include "by_id.hpp"
#include "plugin_fixture.hpp"
#include "scene.hpp"
#include "solvo/buffer.hpp"
#include "solvo/builtin_plugins.hpp"
#include "solvo/geometry/solid_set.hpp"
#include "solvo/phase.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"
#include "solvo/sph/phase_change.hpp"
#include "solvo/sph/settings.hpp"

using namespace solvo;

namespace {

constexpr double dx = 0.01;     // lattice spacing
constexpr double h = 2.0 * dx;  // support radius
constexpr double rho0 = 1000;
constexpr double rho_s = 2650;
constexpr double g = 9.81;
constexpr double mu = 1e-3;

/// n^3 particles at rest, (i + 1/2) dx, z up: the lowest `bed_layers` layers are the solid
/// "bed" (body 0, origin 1, m_s = rho_s dx^3, Psi = rho0 dx^3), the rest fluid that never
/// moves (no fluid solver: u_f = 0 exactly). Published as the fluid, solids, a phase change
/// (test_changed_at, test_energy) and the boundary (SolidsChanged) would.
class Tank final : public Plugin {
 public:
  Tank(int n, int bed_layers, bool detachments = true)
      : n_(n), bed_(bed_layers), detachments_(detachments) {}
  void setup(Simulation& sim) override {
    ParticleSet& ps = sim.particles();
    ps.add_field(sph::columns::mass, "kg");
    ps.add_field(sph::columns::density, "kg/m^3");
    ps.add_field(sph::columns::solid_mass, "kg");
    ps.add_field(sph::columns::origin, "1");
    std::vector<Vec3> x;
    std::vector<std::int32_t> phase, body, origin;
    for (int k = 0; k < n_; ++k)
      for (int j = 0; j < n_; ++j)
        for (int i = 0; i < n_; ++i) {
          x.push_back(Vec3{Real((i + 0.5) * dx), Real((j + 0.5) * dx), Real((k + 0.5) * dx)});
          const bool solid = k < bed_;
          phase.push_back(solid ? phase::solid : phase::fluid);
          body.push_back(solid ? 0 : -1);
          origin.push_back(solid ? 1 : 0);
        }
    const Index first = ps.append(std::int64_t(x.size()));
    ps.upload(columns::position, x, first);
    ps.upload(columns::phase, phase, first);
    ps.upload(columns::body, body, first);
    ps.upload(sph::columns::origin, origin, first);
    ps.upload(sph::columns::mass, std::vector<Real>(x.size(), Real(rho0 * dx * dx * dx)), first);
    ps.upload(sph::columns::density, std::vector<Real>(x.size(), Real(rho0)), first);
    std::vector<Real> ms(x.size(), 0);
    for (std::size_t i = 0; i < x.size(); ++i)
      if (phase[i] == phase::solid) ms[i] = Real(rho_s * dx * dx * dx);
    ps.upload(sph::columns::solid_mass, ms, first);
    const double top = n_ * dx;
    sim.set_domain({0, 0, 0}, {Real(top), Real(top), Real(top)}, "tank");
    sim.request_neighbours(Real(h));
    sph::WallPressureModel walls;
    walls.gravity = Vec3{0, 0, Real(-g)};
    sim.share(sph::Settings{Real(h), Real(rho0), 20, sph::Kernel::muller, walls});
    geometry::SolidInfo bed;
    bed.name = "bed";
    bed.body = 0;
    bed.count = std::max<std::int64_t>(1, std::int64_t(n_) * n_ * bed_);
    bed.volume = double(bed.count) * dx * dx * dx;
    bed.density = rho_s;
    bed.spacing = dx;
    sim.share(geometry::SolidSet{{bed}});
    flag_.upload(sim.backend(), std::vector<Index>{0});
    sim.share(sph::SolidsChanged{flag_.data(), "", 0});
    if (detachments_) {
      ps.add_field<Real>("test_changed_at", "s");
      ps.add_field<Real>("test_energy", "J");
      ps.upload("test_changed_at", std::vector<Real>(ps.size(), Real(-1)));
      sim.share(sph::Detachments{{"test_changed_at"}, {"test_energy"}});
    }
  }
  Index solids_changed() const { return flag_.at(0); }
  void clear_solids_changed(Backend& b) { flag_.upload(b, std::vector<Index>{0}); }

 private:
  int n_, bed_;
  bool detachments_;
  Buffer<Index> flag_;
};

struct Setup {
  std::unique_ptr<Simulation> sim;
  Tank* tank;
};

Setup make(Backend& b, std::map<std::string, std::string> keys, int n, int bed_layers, double dt,
           bool detachments = true) {
  TimeSettings t;
  t.end_time = 1e9;
  t.dt_max = dt;
  auto sim = std::make_unique<Simulation>(b, t);
  auto tank = std::make_unique<Tank>(n, bed_layers, detachments);
  Tank* raw = tank.get();
  sim->add_plugin("tank", std::move(tank));
  keys.emplace("log", "");
  sim->add_plugin("sediment", test::create_plugin(PluginKind::phenomenon, "sediment", keys));
  sim->initialise();
  return {std::move(sim), raw};
}

/// Appends grains of the bed's solid at x with velocity v (as a phase change and the
/// sediment's conversion leave them: phase sediment, m = m_s).
void seed(Simulation& sim, const std::vector<Vec3>& x, Vec3 v, Real suspended_for = 1) {
  ParticleSet& ps = sim.particles();
  const Index first = ps.append(std::int64_t(x.size()));
  const std::size_t n = x.size();
  const Real ms = Real(rho_s * dx * dx * dx);
  ps.upload(columns::position, x, first);
  ps.upload(columns::velocity, std::vector<Vec3>(n, v), first);
  ps.upload(columns::phase, std::vector<std::int32_t>(n, phase::sediment), first);
  ps.upload(columns::body, std::vector<std::int32_t>(n, -1), first);
  ps.upload(sph::columns::origin, std::vector<std::int32_t>(n, 1), first);
  ps.upload(sph::columns::mass, std::vector<Real>(n, ms), first);
  ps.upload(sph::columns::solid_mass, std::vector<Real>(n, ms), first);
  ps.upload("suspended_for", std::vector<Real>(n, suspended_for), first);
  if (ps.has_field("test_changed_at")) {
    ps.upload("test_changed_at", std::vector<Real>(n, Real(0)), first);
    ps.upload("test_energy", std::vector<Real>(n, Real(5)), first);
  }
}

/// Points on a jittered grid in the box [lo, hi] (deterministic).
std::vector<Vec3> cloud(int count, Vec3 lo, Vec3 hi) {
  std::vector<Vec3> x;
  std::uint32_t s = 2024;
  const auto next = [&] {
    s = s * 1664525u + 1013904223u;
    return double(s >> 8) / double(1 << 24);
  };
  for (int i = 0; i < count; ++i)
    x.push_back(Vec3{Real(lo.x + (hi.x - lo.x) * next()), Real(lo.y + (hi.y - lo.y) * next()),
                     Real(lo.z + (hi.z - lo.z) * next())});
  return x;
}

/// Stokes: v_t = (rho_s - rho_f) g d^2 / (18 mu).
double stokes_terminal(double d) {
  return (rho_s - rho0) * g * d * d / (18 * mu);
}
/// Schiller-Naumann: v_t = stokes / (1 + 0.15 Re^0.687), Re = rho_f v_t d / mu, by bisection
/// on the residual, which is monotone in v_t.
double schiller_naumann_terminal(double d) {
  const double vs = stokes_terminal(d);
  double lo = 0, hi = vs;
  for (int k = 0; k < 200; ++k) {
    const double v = 0.5 * (lo + hi);
    const double re = rho0 * v * d / mu;
    (v * (1 + 0.15 * std::pow(re, 0.687)) > vs ? hi : lo) = v;
  }
  return 0.5 * (lo + hi);
}

struct Grain {
  Vec3 x, v;
  std::int32_t phase, body, deposited;
};
std::map<std::int32_t, Grain> grains_of(const Simulation& sim, std::int32_t first_id) {
  const ParticleSet& ps = sim.particles();
  const auto id = ps.download(columns::id);
  const auto x = ps.download(columns::position);
  const auto v = ps.download(columns::velocity);
  const auto phase = ps.download(columns::phase);
  const auto body = ps.download(columns::body);
  const auto dep = ps.download<std::int32_t>("deposited");
  std::map<std::int32_t, Grain> out;
  for (std::size_t i = 0; i < id.size(); ++i)
    if (id[i] >= first_id) out[id[i]] = {x[i], v[i], phase[i], body[i], dep[i]};
  return out;
}

std::string scene_dir() {
  const char* dir = std::getenv("SOLVO_TEST_SCENES_DIR");
  return dir ? dir : SOLVO_TEST_SCENES;
}

std::unique_ptr<Simulation> load(Backend& b, const std::string& file,
                                 const std::vector<std::string>& overrides = {}) {
  register_builtin_plugins();
  app::Scene scene = app::load_scene(scene_dir() + "/" + file, overrides);
  auto sim = std::make_unique<Simulation>(b, scene.time);
  for (auto& p : scene.plugins) sim->add_plugin(p.name, std::move(p.plugin));
  sim->initialise();
  return sim;
}

}  // namespace

TEST_CASE("grains in still fluid settle at the terminal velocity of the drag law", "[sediment]") {
  // u_f = 0 exactly; 30 steps of 1 ms are 20 tau_p (tau_p = rho_s d^2 / (18 mu) = 1.5 ms at
  // d = 0.1 mm), so the grains have reached v_t to exp(-20) of the start.
  const double d = 1e-4;
  for (const std::string law : {"stokes", "schiller_naumann"}) {
    auto s = make(test::backend(), {{"drag_law", law}, {"grain_diameter", "1e-4"}}, 12, 0, 1e-3);
    const std::int32_t first = s.sim->particles().next_id();
    seed(*s.sim, cloud(40, {0.03f, 0.03f, 0.05f}, {0.09f, 0.09f, 0.09f}), Vec3{0, 0, 0});
    for (int k = 0; k < 30; ++k) s.sim->advance();
    const double expected = law == "stokes" ? stokes_terminal(d) : schiller_naumann_terminal(d);
    const auto grains = grains_of(*s.sim, first);
    REQUIRE(grains.size() == 40);
    for (const auto& [id, grain] : grains) {
      INFO(law << ": grain " << id << " v = " << grain.v.z << " m/s, v_t = " << -expected);
      REQUIRE(grain.phase == phase::sediment);
      REQUIRE(double(grain.v.z) == Approx(-expected).epsilon(0.05));
      // Float rounding only: the exact step leaves 1e-6 of v_t.
      REQUIRE(double(grain.v.z) == Approx(-expected).epsilon(1e-4));
      REQUIRE(std::abs(double(grain.v.x)) < 1e-9);
    }
  }
}

TEST_CASE("grains settle at the Stokes velocity in a wcsph tank at rest", "[sediment]") {
  // Water at rest in a closed tank (hydrostatic start, damped); u_f is the SPH interpolation of
  // the fluid's residual motion, a few mm/s. d = 0.3 mm: v_t = 81 mm/s (Stokes' law as given,
  // whatever Re_p), tau_p = 13 ms. The mean velocity of 30 grains, every step from t = 0.05 s
  // (4 tau_p) to 0.2 s; they fall about 12 mm of the 40 mm below them.
  // The second run takes the diameter from the solid's own grain_diameter (declare_solid).
  const double d = 3e-4, vt = stokes_terminal(d);
  for (const bool own : {false, true}) {
    auto sim = load(test::backend(), "sediment_settling.yaml",
                    own ? std::vector<std::string>{"phenomena.1.drag_law=stokes",
                                                   "phenomena.1.grain_diameter=1e-4",
                                                   "solids.0.grain_diameter=3e-4"}
                        : std::vector<std::string>{"phenomena.1.drag_law=stokes",
                                                   "phenomena.1.grain_diameter=3e-4"});
    const std::int32_t first = sim->particles().next_id();
    ParticleSet& ps = sim->particles();
    const auto x = cloud(30, {0.02f, 0.05f, 0.02f}, {0.06f, 0.08f, 0.06f});
    const Index at = ps.append(std::int64_t(x.size()));
    const std::size_t n = x.size();
    const Real ms = Real(rho_s * 1e-6);
    ps.upload(columns::position, x, at);
    ps.upload(columns::phase, std::vector<std::int32_t>(n, phase::sediment), at);
    ps.upload(columns::body, std::vector<std::int32_t>(n, -1), at);
    ps.upload(sph::columns::origin, std::vector<std::int32_t>(n, 1), at);
    ps.upload(sph::columns::mass, std::vector<Real>(n, ms), at);
    ps.upload(sph::columns::solid_mass, std::vector<Real>(n, ms), at);
    ps.upload("dissolved_at", std::vector<Real>(n, Real(-1)), at);
    while (sim->time() < 0.05) sim->advance();
    double sum = 0, fluid_sum = 0;
    int samples = 0, fluid_samples = 0;
    while (sim->time() < 0.2) {
      sim->advance();
      for (const auto& [id, grain] : grains_of(*sim, first)) {
        REQUIRE(grain.phase == phase::sediment);
        sum += double(grain.v.y);
        ++samples;
      }
      const auto v = sim->particles().download(columns::velocity);
      const auto phase = sim->particles().download(columns::phase);
      for (std::size_t i = 0; i < v.size(); ++i)
        if (phase[i] == phase::fluid) {
          fluid_sum += double(norm(v[i]));
          ++fluid_samples;
        }
    }
    const double mean = sum / samples;
    INFO((own ? "the solid's d: " : "the plugin's d: ")
         << "mean settling velocity " << mean << " m/s, Stokes " << -vt << " m/s; the fluid's mean "
         << "speed " << fluid_sum / fluid_samples << " m/s");
    REQUIRE(mean == Approx(-vt).epsilon(0.05));
  }
}

TEST_CASE("the mass balance holds exactly at every step of an erosion scene", "[sediment]") {
  // Dissolution detaches the top of a bed under a breaking water column; the grains are carried
  // and some settle back. solid + suspended + deposited = initial, in double, at every step,
  // with the sediment listed after dissolution (grains in the same step) and before it (grains
  // at the start of the next step, before the fluid's density pass).
  const std::string dissolution =
      "{plugin: dissolution, specific_activation_energy: 0.5, exposure: 1.0, log: \"\"}";
  const std::string sediment =
      "{plugin: sediment, grain_diameter: 2.0e-4, deposit_speed: 0.05, deposit_delay: 0.02, "
      "log: \"\"}";
  for (const bool after : {true, false}) {
    auto sim =
        load(test::backend(), "sediment_erosion.yaml",
             {"writers=[]",
              "phenomena=[" +
                  (after ? dissolution + ", " + sediment : sediment + ", " + dissolution) + "]"});
    std::int64_t max_suspended = 0, max_deposited = 0, steps = 0;
    double initial = 0;
    for (;;) {
      const Real before = Real(sim->time());
      if (!sim->advance()) break;
      ++steps;
      const auto m = sim->measures();
      const double solid = m.at("sediment.solid_mass"), suspended = m.at("sediment.suspended_mass"),
                   deposited = m.at("sediment.deposited_mass");
      initial = m.at("sediment.initial_mass");
      INFO((after ? "after" : "before")
           << " dissolution, step " << steps << ": " << solid << " + " << suspended << " + "
           << deposited << " kg against " << initial << " kg");
      REQUIRE(solid + suspended + deposited == initial);
      REQUIRE(m.at("sediment.balance_error") == 0);
      max_suspended = std::max(max_suspended, std::int64_t(m.at("sediment.suspended")));
      max_deposited = std::max(max_deposited, std::int64_t(m.at("sediment.deposited")));
      // Every detached particle is a grain, but for those detached in this very step when the
      // sediment's work ran first: they become grains at the next step's start.
      const ParticleSet& ps = sim->particles();
      const auto phase = ps.download(columns::phase);
      const auto at = ps.download<Real>("dissolved_at");
      for (std::size_t i = 0; i < phase.size(); ++i)
        if (at[i] >= 0 && phase[i] == phase::fluid) {
          REQUIRE(!after);
          REQUIRE(at[i] == before);
        }
    }
    INFO(steps << " steps; up to " << max_suspended << " grains suspended, " << max_deposited
               << " deposited");
    REQUIRE(initial == Approx(2650 * 0.2 * 0.03 * 0.04).epsilon(1e-6));  // rho_s V
    REQUIRE(max_suspended > 20);
    REQUIRE(max_deposited > 0);
  }
}

TEST_CASE("the fluid's density and forces ignore sediment", "[sediment]") {
  // The same tank one step on, with 30 heavy particles inside the water: as grains (phase
  // sediment) the fluid's densities, positions and velocities are the same bits as without
  // them; as fluid they would change (the check can fail).
  const auto run = [](int extra_phase) {
    auto sim = load(test::backend(), "dam_break.yaml");
    std::int32_t n0 = std::int32_t(sim->particles().size());
    if (extra_phase >= 0) {
      ParticleSet& ps = sim->particles();
      const auto x = cloud(30, {0.01f, 0.02f, 0.01f}, {0.07f, 0.14f, 0.03f});
      const Index at = ps.append(std::int64_t(x.size()));
      ps.upload(columns::position, x, at);
      ps.upload(columns::phase, std::vector<std::int32_t>(x.size(), extra_phase), at);
      ps.upload(sph::columns::mass, std::vector<Real>(x.size(), Real(0.01)), at);
      ps.upload(sph::columns::density, std::vector<Real>(x.size(), Real(rho0)), at);
    }
    sim->advance();
    sim->advance();
    auto rho = test::by_id<Real>(sim->particles(), "density");
    auto x = test::by_id<Vec3>(sim->particles(), "position");
    rho.resize(std::size_t(n0));
    x.resize(std::size_t(n0));
    return std::make_pair(rho, x);
  };
  const auto plain = run(-1);
  const auto with_grains = run(phase::sediment);
  const auto with_fluid = run(phase::fluid);
  int same_rho = 0, same_x = 0, changed = 0;
  for (std::size_t i = 0; i < plain.first.size(); ++i) {
    same_rho += plain.first[i] == with_grains.first[i];
    same_x += norm2(plain.second[i] - with_grains.second[i]) == 0;
    changed += plain.first[i] != with_fluid.first[i];
  }
  REQUIRE(same_rho == int(plain.first.size()));
  REQUIRE(same_x == int(plain.second.size()));
  REQUIRE(changed > 0);
}

TEST_CASE("a slow grain resting on a solid deposits, a fast one does not", "[sediment]") {
  // A bed of two layers (top at z = 1.5 dx) under still fluid. Grains at cell corners 0.8 dx
  // above the top layer: 1.07 dx from the four bed particles below (within r_c = 1.1 dx), 0.73
  // dx from the nearest fluid (beyond fluid_gap 0.6 dx).
  auto s = make(test::backend(),
                {{"drag_law", "stokes"},
                 {"grain_diameter", "1e-4"},
                 {"deposit_speed", "0.01"},
                 {"deposit_delay", "0.01"}},
                10, 2, 1e-3);
  const std::int32_t first = s.sim->particles().next_id();
  const Real z = Real(1.5 * dx + 0.8 * dx), z_mid = Real(6 * dx);
  seed(*s.sim, {{0.03f, 0.03f, z}}, Vec3{0, 0, 0});           // slow, on the bed
  seed(*s.sim, {{0.07f, 0.07f, z}}, Vec3{0.5f, 0, 0});        // fast, on the bed
  seed(*s.sim, {{0.05f, 0.05f, z_mid}}, Vec3{0, 0, 0});       // slow, in the water
  seed(*s.sim, {{0.03f, 0.07f, z}}, Vec3{0, 0, 0}, Real(0));  // slow, just eroded
  s.tank->clear_solids_changed(s.sim->backend());
  s.sim->advance();
  const auto grains = grains_of(*s.sim, first);
  REQUIRE(grains.size() == 4);
  const Grain &slow = grains.at(first), &fast = grains.at(first + 1), &mid = grains.at(first + 2),
              &fresh = grains.at(first + 3);
  CHECK(slow.phase == phase::solid);
  CHECK(slow.body == 0);
  CHECK(slow.deposited == 1);
  CHECK(norm(slow.v) == 0);
  CHECK(fast.phase == phase::sediment);
  CHECK(fast.v.x > 0.2f);  // 0.5 exp(-dt / tau_p): still moving
  CHECK(mid.phase == phase::sediment);
  CHECK(fresh.phase == phase::sediment);  // suspended for less than deposit_delay
  CHECK(s.tank->solids_changed() == 1);
  // The deposit: the bed's Psi, its energy reset, and counted as deposited.
  const ParticleSet& ps = s.sim->particles();
  const auto id = ps.download(columns::id);
  const auto mass = ps.download(sph::columns::mass);
  const auto energy = ps.download<Real>("test_energy");
  for (std::size_t i = 0; i < id.size(); ++i) {
    if (id[i] == first) {
      CHECK(double(mass[i]) == Approx(rho0 * dx * dx * dx));
      CHECK(energy[i] == 0);
    }
    if (id[i] == first + 1) CHECK(energy[i] == 5);
  }
  const auto m = s.sim->measures();
  CHECK(m.at("sediment.deposited") == 1);
  CHECK(m.at("sediment.suspended") == 3);
  // The fresh grain deposits once it has been suspended deposit_delay (10 steps).
  for (int k = 0; k < 12; ++k) s.sim->advance();
  CHECK(grains_of(*s.sim, first).at(first + 3).phase == phase::solid);
  CHECK(grains_of(*s.sim, first).at(first + 2).phase == phase::sediment);
}

TEST_CASE("sediment: bad input is an error naming the key", "[sediment]") {
  REQUIRE_THROWS_WITH(
      test::create_plugin(PluginKind::phenomenon, "sediment", {{"grain_diameter", "-1e-4"}}),
      Catch::Contains("grain_diameter"));
  REQUIRE_THROWS_WITH(
      test::create_plugin(PluginKind::phenomenon, "sediment", {{"deposit_speed", "-1"}}),
      Catch::Contains("deposit_speed"));
  REQUIRE_THROWS_WITH(
      test::create_plugin(PluginKind::phenomenon, "sediment", {{"drag_law", "newton"}}),
      Catch::Contains("drag_law"));
  // No phase change in the scene: nothing to turn into sediment.
  REQUIRE_THROWS_WITH(make(test::backend(), {}, 6, 1, 1e-3, false),
                      Catch::Contains("no phenomenon of the scene detaches"));
  // A contact reach beyond the fluid's h (4 spacings of 1 cm against h = 2 cm).
  REQUIRE_THROWS_WITH(make(test::backend(), {{"contact_distance", "4"}}, 6, 1, 1e-3),
                      Catch::Contains("contact_distance"));
  // In a scene: the loader names where the value came from and the key.
  REQUIRE_THROWS_WITH(
      load(test::backend(), "sediment_erosion.yaml",
           {"writers=[]", "phenomena.0.log=\"\"", "phenomena.1.grain_diameter=-0.001"}),
      Catch::Contains("phenomena.1.grain_diameter") && Catch::Contains("out of range"));
}
