// bubbles against analytic results on every backend: the mean squared displacement of
// Brownian motion (6 D t), the terminal rise of the drag law, spawning within h of detached
// particles with the scene's mean count, removal at the free surface, and the same bubbles for
// 1 and 2 OpenMP threads. The fluid is a still lattice published as the fluid solver would
// (sph::Settings, sph::HydrostaticState) and never moves, so v_f = 0 exactly.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "backend_fixture.hpp"
#include "plugin_fixture.hpp"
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
constexpr double g = 9.81;

/// n^3 fluid particles at rest, (i + 1/2) dx, z up; every `solid_every`-th particle (0: none) is
/// solid until the detacher turns it fluid, with density `solid_density` (0 as the solids leave
/// it: no pass sums a solid's density). The domain reaches `headroom` above the top. With
/// `wcsph_gravity` the tank publishes gravity as wcsph does without hydrostatic_start: in
/// sph::Settings (wall_pressure.gravity), the hydrostatic state's gravity 0.
class StillTank final : public Plugin {
 public:
  StillTank(int n, int solid_every, double headroom, double shear = 0, double solid_density = rho0,
            bool wcsph_gravity = false)
      : n_(n),
        solid_every_(solid_every),
        headroom_(headroom),
        shear_(shear),
        solid_density_(solid_density),
        wcsph_gravity_(wcsph_gravity) {}
  void setup(Simulation& sim) override {
    ParticleSet& ps = sim.particles();
    ps.add_field(sph::columns::mass, "kg");
    ps.add_field(sph::columns::density, "kg/m^3");
    std::vector<Vec3> x;
    std::vector<std::int32_t> phase;
    for (int k = 0; k < n_; ++k)
      for (int j = 0; j < n_; ++j)
        for (int i = 0; i < n_; ++i) {
          x.push_back(Vec3{Real((i + 0.5) * dx), Real((j + 0.5) * dx), Real((k + 0.5) * dx)});
          const bool solid = solid_every_ > 0 && int(x.size()) % solid_every_ == 0;
          phase.push_back(solid ? phase::solid : phase::fluid);
        }
    const Index first = ps.append(std::int64_t(x.size()));
    ps.upload(columns::position, x, first);
    ps.upload(columns::phase, phase, first);
    ps.upload(sph::columns::mass, std::vector<Real>(x.size(), Real(rho0 * dx * dx * dx)), first);
    std::vector<Real> rho(x.size(), Real(rho0));
    for (std::size_t i = 0; i < x.size(); ++i)
      if (phase[i] == phase::solid) rho[i] = Real(solid_density_);
    ps.upload(sph::columns::density, rho, first);
    std::vector<Vec3> v(x.size(), Vec3{0, 0, 0});
    for (std::size_t i = 0; i < x.size(); ++i) v[i].x = Real(shear_ * double(x[i].z));
    ps.upload(columns::velocity, v, first);  // a velocity field that never moves the fluid
    const double top = n_ * dx;
    sim.set_domain({0, 0, 0}, {Real(top), Real(top), Real(top + headroom_)}, "tank");
    sim.request_neighbours(Real(h));
    sph::WallPressureModel walls;
    if (wcsph_gravity_) walls.gravity = Vec3{0, 0, Real(-g)};
    sim.share(sph::Settings{Real(h), Real(rho0), 20, sph::Kernel::muller, walls});
    sim.share(sph::HydrostaticState{{0, 0, 1}, top, rho0, wcsph_gravity_ ? 0.0 : g, 1e5, 7});
  }

 private:
  int n_, solid_every_;
  double headroom_, shear_, solid_density_;
  bool wcsph_gravity_;
};

/// A phase change of its own (not dissolution's): at step `at`, every solid particle turns
/// fluid and records the time in `test_changed_at`, listed in sph::Detachments.
class Detacher final : public Plugin {
 public:
  explicit Detacher(std::int64_t at) : at_(at) {}
  void setup(Simulation& sim) override {
    ParticleSet& ps = sim.particles();
    ps.add_field<Real>("test_changed_at", "s");
    ps.upload("test_changed_at", std::vector<Real>(ps.size(), Real(-1)));
    sph::Detachments d;
    d.changed_at.push_back("test_changed_at");
    sim.share(d);
    sim.schedule(Stage::phenomena, "detacher", [this](Simulation& s) {
      if (s.step() != at_) return;
      ParticleSet& p = s.particles();
      auto phase = p.download(columns::phase);
      auto t = p.download<Real>("test_changed_at");
      for (std::size_t i = 0; i < phase.size(); ++i)
        if (phase[i] == phase::solid) {
          phase[i] = phase::fluid;
          t[i] = Real(s.time());
        }
      p.upload(columns::phase, phase);
      p.upload("test_changed_at", t);
    });
  }

 private:
  std::int64_t at_;
};

std::unique_ptr<Simulation> make(Backend& b, std::map<std::string, std::string> keys, int n,
                                 double dt, int solid_every = 0, std::int64_t detach_at = -1,
                                 double headroom = 0.05, double shear = 0,
                                 double solid_density = rho0, bool wcsph_gravity = false) {
  TimeSettings t;
  t.end_time = 1e9;
  t.dt_max = dt;
  auto sim = std::make_unique<Simulation>(b, t);
  sim->add_plugin("tank", std::make_unique<StillTank>(n, solid_every, headroom, shear,
                                                      solid_density, wcsph_gravity));
  if (detach_at >= 0) sim->add_plugin("detacher", std::make_unique<Detacher>(detach_at));
  sim->add_plugin("bubbles", test::create_plugin(PluginKind::phenomenon, "bubbles", keys));
  sim->initialise();
  return sim;
}

/// Appends bubbles at `x` with radius r (as the plugin's birth does).
void seed(Simulation& sim, const std::vector<Vec3>& x, Real r) {
  ParticleSet& ps = sim.particles();
  const Index first = ps.append(std::int64_t(x.size()));
  ps.upload(columns::position, x, first);
  ps.upload(columns::phase, std::vector<std::int32_t>(x.size(), phase::bubble), first);
  ps.upload("radius", std::vector<Real>(x.size(), r), first);
  ps.upload("bubble_seen", std::vector<std::int32_t>(x.size(), 1), first);
}

struct Bubble {
  Vec3 x, v;
  Real radius, age;
};
/// The bubbles by id.
std::map<std::int32_t, Bubble> bubbles_of(const Simulation& sim) {
  const ParticleSet& ps = sim.particles();
  const auto id = ps.download(columns::id);
  const auto phase = ps.download(columns::phase);
  const auto x = ps.download(columns::position);
  const auto v = ps.download(columns::velocity);
  const auto r = ps.download<Real>("radius");
  const auto a = ps.download<Real>("age");
  std::map<std::int32_t, Bubble> out;
  for (std::size_t i = 0; i < id.size(); ++i)
    if (phase[i] == phase::bubble) out[id[i]] = {x[i], v[i], r[i], a[i]};
  return out;
}

/// Points on a jittered grid in the box [lo, hi] (deterministic).
std::vector<Vec3> cloud(int count, Vec3 lo, Vec3 hi) {
  std::vector<Vec3> x;
  std::uint32_t s = 12345;
  const auto next = [&] {
    s = s * 1664525u + 1013904223u;
    return double(s >> 8) / double(1 << 24);
  };
  for (int i = 0; i < count; ++i)
    x.push_back(Vec3{Real(lo.x + (hi.x - lo.x) * next()), Real(lo.y + (hi.y - lo.y) * next()),
                     Real(lo.z + (hi.z - lo.z) * next())});
  return x;
}

}  // namespace

TEST_CASE("Brownian bubbles in still fluid: mean squared displacement 6 D t", "[bubbles]") {
  // 10 000 bubbles in the middle of a 20^3 tank, no rise. The estimate of <|dx|^2> from N
  // bubbles has a relative standard deviation of sqrt(2/3 / N) = 0.8 %: 5 % is 6 of them.
  const double D = 1e-6, dt = 1e-3;
  auto sim = make(test::backend(), {{"diffusion", "1e-6"}, {"drag_law", "none"}}, 20, dt);
  seed(*sim, cloud(10000, {0.06f, 0.06f, 0.06f}, {0.14f, 0.14f, 0.14f}), Real(1e-4));
  const auto start = bubbles_of(*sim);
  REQUIRE(start.size() == 10000);
  for (int check = 1; check <= 5; ++check) {
    for (int s = 0; s < 40; ++s) sim->advance();
    // The bubbles moved once per step after the first (the first step's resize work ran in
    // initialise, before they were seeded): age is the time each has moved.
    const auto now = bubbles_of(*sim);
    REQUIRE(now.size() == start.size());  // none reached the surface or left
    double msd = 0;
    for (const auto& [id, b] : now) msd += double(norm2(b.x - start.at(id).x));
    msd /= double(now.size());
    const double t = double(now.begin()->second.age);
    REQUIRE(t == Approx(40 * check * dt).epsilon(1e-5));
    INFO("t = " << t << " s, MSD " << msd << " m^2, 6 D t " << 6 * D * t);
    REQUIRE(msd == Approx(6 * D * t).epsilon(0.05));
  }
}

TEST_CASE("bubbles rise at the terminal velocity of the drag law", "[bubbles]") {
  const double dt = 1e-3, steps = 100;
  // g from the fluid's gravity, also where the fluid did not start hydrostatic (wcsph's
  // default: its hydrostatic state's gravity is 0, which the rise read before).
  for (const bool wcsph_gravity : {false, true})
    DYNAMIC_SECTION("stokes: v_t = 2/9 (rho_l - rho_g) g r^2 / mu, gravity in "
                    << (wcsph_gravity ? "sph::Settings" : "sph::HydrostaticState")) {
      const double r = 1e-4, mu = 1e-3, rho_g = 1.2;
      const double vt = 2.0 / 9.0 * (rho0 - rho_g) * g * r * r / mu;  // 2.18 cm/s
      auto sim = make(test::backend(),
                      {{"diffusion", "0"}, {"drag_law", "stokes"}, {"liquid_viscosity", "1e-3"}},
                      20, dt, 0, -1, 0.05, 0, rho0, wcsph_gravity);
      seed(*sim, cloud(500, {0.05f, 0.05f, 0.03f}, {0.15f, 0.15f, 0.1f}), Real(r));
      const auto start = bubbles_of(*sim);
      for (int s = 0; s < steps; ++s) sim->advance();
      const auto now = bubbles_of(*sim);
      REQUIRE(now.size() == start.size());
      for (const auto& [id, b] : now) {
        const double t = double(b.age);
        REQUIRE(double(b.x.z - start.at(id).x.z) == Approx(vt * t).epsilon(0.02));
        REQUIRE(double(b.v.z) == Approx(vt).epsilon(0.02));
        REQUIRE(std::abs(double(b.x.x - start.at(id).x.x)) < 1e-6);  // still fluid: v_f = 0
      }
    }
  SECTION("constant: v_t = rise_velocity, whatever the radius") {
    auto sim =
        make(test::backend(),
             {{"diffusion", "0"}, {"drag_law", "constant"}, {"rise_velocity", "0.05"}}, 20, dt);
    seed(*sim, cloud(200, {0.05f, 0.05f, 0.03f}, {0.15f, 0.15f, 0.08f}), Real(3e-3));
    const auto start = bubbles_of(*sim);
    for (int s = 0; s < steps; ++s) sim->advance();
    for (const auto& [id, b] : bubbles_of(*sim))
      REQUIRE(double(b.x.z - start.at(id).x.z) == Approx(0.05 * double(b.age)).epsilon(0.02));
  }
}

TEST_CASE("bubbles move with the fluid's velocity interpolated at them", "[bubbles]") {
  // A shear v = (a z, 0, 0) held on the lattice (the fluid never moves): interpolated at a
  // bubble deeper than h inside, v_f = a z up to the lattice's weighted centroid (measured
  // within 0.3 % of a z for both; 1 % here). Both interpolations, one step, no rise, no
  // Brownian motion.
  const double a = 2.0, dt = 1e-3;
  for (const char* mode : {"sph", "nodes"}) {
    auto sim =
        make(test::backend(), {{"diffusion", "0"}, {"drag_law", "none"}, {"interpolation", mode}},
             20, dt, 0, -1, 0.05, a);
    seed(*sim, cloud(400, {0.05f, 0.05f, 0.05f}, {0.15f, 0.15f, 0.15f}), Real(1e-4));
    const auto start = bubbles_of(*sim);
    sim->advance();
    const auto now = bubbles_of(*sim);
    REQUIRE(now.size() == start.size());
    for (const auto& [id, b] : now) {
      const double z = double(start.at(id).x.z);
      INFO(mode << ": bubble at z = " << z);
      REQUIRE(double(b.v.x) == Approx(a * z).epsilon(0.01));
      REQUIRE(double(b.x.x - start.at(id).x.x) == Approx(a * z * dt).epsilon(0.01));
      REQUIRE(std::abs(double(b.v.z)) < 0.01 * a * z);
    }
  }
}

TEST_CASE("bubbles are born within h of particles that detached, Poisson mean count", "[bubbles]") {
  // Every 3rd particle of a 20^3 tank detaches at step 5: 2666 detachments with mean 2.5.
  const double mean = 2.5;
  auto sim = make(test::backend(),
                  {{"mean_count", "2.5"},
                   {"diffusion", "1e-6"},
                   {"seed", "7"},
                   {"radius_distribution", "uniform"},
                   {"radius_min", "1e-4"},
                   {"radius_max", "3e-4"}},
                  20, 1e-3, 3, 5);
  for (int s = 0; s <= 5; ++s) sim->advance();  // step 5 detaches, after its phenomena stage
  REQUIRE(bubbles_of(*sim).empty());
  sim->advance();  // step 6 spawns them at its start
  const ParticleSet& ps = sim->particles();
  const auto x = ps.download(columns::position);
  const auto t = ps.download<Real>("test_changed_at");
  std::vector<Vec3> detached;
  const auto phase = ps.download(columns::phase);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (t[i] >= 0) {
      REQUIRE(phase[i] == phase::fluid);  // bubbles carry -1
      detached.push_back(x[i]);
    }
  REQUIRE(detached.size() == 8000 / 3);
  const auto born = bubbles_of(*sim);
  for (const auto& [id, b] : born) {
    REQUIRE(b.age == 0);
    REQUIRE(b.radius >= Real(1e-4));
    REQUIRE(b.radius <= Real(3e-4));
    double nearest = 1e30;
    for (const Vec3& d : detached) nearest = std::min(nearest, double(norm(b.x - d)));
    REQUIRE(nearest <= h * (1 + 1e-5));
  }
  // The mean count per detachment: standard error sqrt(lambda / N) (Poisson variance lambda).
  const double n = double(detached.size());
  const double measured = double(born.size()) / n;
  const double se = std::sqrt(mean / n);
  INFO("mean count " << measured << " (scene " << mean << ", standard error " << se << ")");
  REQUIRE(std::abs(measured - mean) < 3 * se);
  // No second spawn from the same particles.
  sim->advance();
  std::int64_t young = 0;
  for (const auto& [id, b] : bubbles_of(*sim)) young += b.age == 0 ? 1 : 0;
  REQUIRE(young == 0);
}

TEST_CASE("bubbles above a still tank's free surface are removed within one step", "[bubbles]") {
  // The lattice's top layer is at 0.195 m; its Shepard sum falls to 1/2 about there. Bubbles
  // at least 0.6 h above the top layer sit where S is near 0; those h below it have full S.
  const double top = 0.195, dt = 1e-3;
  auto sim =
      make(test::backend(),
           {{"diffusion", "1e-7"}, {"drag_law", "constant"}, {"rise_velocity", "2"}}, 20, dt);
  auto above = cloud(300, {0.02f, 0.02f, Real(top + 0.6 * h)}, {0.18f, 0.18f, 0.24f});
  auto below = cloud(300, {0.02f, 0.02f, 0.1f}, {0.18f, 0.18f, Real(top - h)});
  above.insert(above.end(), below.begin(), below.end());
  seed(*sim, above, Real(1e-4));
  sim->advance();
  std::size_t high = 0;
  for (const auto& [id, b] : bubbles_of(*sim)) high += b.x.z > Real(top + 0.6 * h) ? 1 : 0;
  REQUIRE(high == 0);  // none of the 300 above survived the step
  // Rising at 2 m/s (2 mm a step, h / 10), every bubble reaches the surface within 50 steps:
  // one that is above it after a step is gone after the next.
  std::set<std::int32_t> was_above;
  std::size_t seen_above = 0;
  for (int s = 0; s < 80; ++s) {
    sim->advance();
    const auto now = bubbles_of(*sim);
    for (const std::int32_t id : was_above) REQUIRE(now.count(id) == 0);
    was_above.clear();
    for (const auto& [id, b] : now)
      if (b.x.z > Real(top + 0.6 * h)) was_above.insert(id);
    seen_above += was_above.size();
  }
  REQUIRE(bubbles_of(*sim).empty());  // all 300 from below rose and were removed
  REQUIRE(seen_above < 300);          // most were removed before they got that high
}

TEST_CASE("the same seed gives the same bubbles with 1 and 2 OpenMP threads, and on CUDA",
          "[bubbles]") {
  // Spawning and 100 steps of motion. On OpenMP, bit for bit. On CUDA the same streams draw the
  // same numbers, but cbrt, sin, cos, exp and the neighbour sums round differently: the same
  // bubbles are born (the Poisson counts use no such function) and, after 100 steps, agree to
  // 1e-5 m; a bubble at the removal threshold may go one step earlier or later, so 1 % of
  // them may be missing on either side.
  const std::map<std::string, std::string> keys = {{"mean_count", "1.5"},
                                                   {"seed", "2026"},
                                                   {"diffusion", "1e-6"},
                                                   {"radius_distribution", "lognormal"},
                                                   {"radius", "2e-4"}};
  const auto run = [&](Backend& b) {
    auto sim = make(b, keys, 16, 1e-3, 4, 2);
    for (int s = 0; s < 100; ++s) sim->advance();
    return bubbles_of(*sim);
  };
  const bool cuda = test::backend().kind() == BackendKind::cuda;
  auto one = make_backend("openmp", BackendOptions{1});
  const auto reference = run(*one);
  REQUIRE(reference.size() > 1000);
  std::map<std::int32_t, Bubble> other;
  if (cuda) {
    other = run(test::backend());
  } else {
    auto two = make_backend("openmp", BackendOptions{2});
    other = run(*two);
  }
  if (!cuda) REQUIRE(other.size() == reference.size());
  std::size_t common = 0;
  for (const auto& [id, b] : reference) {
    if (!other.count(id)) {
      REQUIRE(cuda);
      continue;
    }
    ++common;
    const Bubble& o = other.at(id);
    if (cuda) {
      REQUIRE(norm(o.x - b.x) < 1e-5f);
      REQUIRE(o.radius == Approx(b.radius).epsilon(1e-5));
    } else {
      REQUIRE(o.x.x == b.x.x);
      REQUIRE(o.x.y == b.x.y);
      REQUIRE(o.x.z == b.x.z);
      REQUIRE(o.v.x == b.v.x);
      REQUIRE(o.v.y == b.v.y);
      REQUIRE(o.v.z == b.v.z);
      REQUIRE(o.radius == b.radius);
      REQUIRE(o.age == b.age);
    }
  }
  REQUIRE(double(common) >= 0.99 * double(std::max(reference.size(), other.size())));
}

TEST_CASE("two-way bubbles give the fluid their buoyancy, one-way ones nothing", "[bubbles]") {
  // The fluid's momentum after a step: dt sum_b (rho_l - rho_g) 4/3 pi r^3 g up, the weights
  // (m_j / rho_j) W_jb / S_f(b) of each bubble summing to 1 (only rounding, float sums of
  // some 30 terms); without two_way the fluid keeps v = 0 exactly. The bubbles seeded after
  // set-up enter the simulation's grid at the first step's build, so the second step pushes.
  const double r = 2e-3, dt = 1e-3, rho_g = 1.2;
  for (const bool two_way : {true, false}) {
    auto sim = make(test::backend(),
                    {{"diffusion", "0"},
                     {"drag_law", "none"},
                     {"gas_density", "1.2"},
                     {"two_way", two_way ? "true" : "false"}},
                    20, dt);
    const auto x = cloud(300, {0.05f, 0.05f, 0.05f}, {0.15f, 0.15f, 0.15f});
    seed(*sim, x, Real(r));
    sim->advance();
    sim->advance();
    const ParticleSet& ps = sim->particles();
    const auto phase = ps.download(columns::phase);
    const auto v = ps.download(columns::velocity);
    const auto m = ps.download(sph::columns::mass);
    double p[3] = {0, 0, 0};
    for (std::size_t i = 0; i < v.size(); ++i)
      if (phase[i] == phase::fluid) {
        p[0] += double(m[i]) * double(v[i].x);
        p[1] += double(m[i]) * double(v[i].y);
        p[2] += double(m[i]) * double(v[i].z);
      }
    const double expected =
        dt * 300 * (rho0 - rho_g) * 4.0 / 3.0 * 3.14159265358979 * r * r * r * g;
    INFO("two_way " << two_way << ": fluid momentum " << p[0] << " " << p[1] << " " << p[2]
                    << " kg m/s, expected " << (two_way ? expected : 0.0));
    if (two_way) {
      REQUIRE(p[2] == Approx(expected).epsilon(1e-4));
      REQUIRE(std::abs(p[0]) < 1e-4 * expected);
      REQUIRE(std::abs(p[1]) < 1e-4 * expected);
    } else {
      REQUIRE(p[0] == 0);
      REQUIRE(p[1] == 0);
      REQUIRE(p[2] == 0);
    }
  }
}

TEST_CASE("bubbles beside particles detached in the step before: no NaN and momentum kept",
          "[bubbles]") {
  // Every 5th particle is solid with density 0 (as the solids leave it) and turns fluid at the
  // end of step 0; the bubbles run at the start of step 1, before any density pass, and meet
  // those particles with density 0. Their volume m / 0 was infinite: the sums around them NaN
  // (one-way: the bubbles there removed), and the two-way push dt / 0 times 0 a NaN velocity
  // (the reduced antacid scene diverged so). With the rest density for them: every velocity
  // finite, no bubble removed, and the fluid gains dt sum_b F_b (weights summing to 1).
  const double r = 2e-3, dt = 1e-3, rho_g = 1.2;
  for (const bool two_way : {true, false}) {
    auto sim = make(test::backend(),
                    {{"diffusion", "0"},
                     {"drag_law", "none"},
                     {"mean_count", "0"},
                     {"gas_density", "1.2"},
                     {"two_way", two_way ? "true" : "false"}},
                    20, dt, 5, 0, 0.05, 0, 0.0);
    const auto x = cloud(300, {0.05f, 0.05f, 0.05f}, {0.15f, 0.15f, 0.15f});
    seed(*sim, x, Real(r));
    sim->advance();  // step 0: the bubbles enter the grid; the detacher turns the solids fluid
    sim->advance();  // step 1: the bubbles move (and push) beside the particles of density 0
    const ParticleSet& ps = sim->particles();
    const auto phase = ps.download(columns::phase);
    const auto v = ps.download(columns::velocity);
    const auto m = ps.download(sph::columns::mass);
    const auto rho = ps.download(sph::columns::density);
    double p[3] = {0, 0, 0};
    std::size_t fluid = 0, unsummed = 0, bubbles = 0, finite = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (std::isfinite(double(v[i].x)) && std::isfinite(double(v[i].y)) &&
          std::isfinite(double(v[i].z)))
        ++finite;
      if (phase[i] == phase::bubble) ++bubbles;
      if (phase[i] != phase::fluid) continue;
      ++fluid;
      if (rho[i] == 0) ++unsummed;
      p[0] += double(m[i]) * double(v[i].x);
      p[1] += double(m[i]) * double(v[i].y);
      p[2] += double(m[i]) * double(v[i].z);
    }
    const double expected =
        dt * 300 * (rho0 - rho_g) * 4.0 / 3.0 * 3.14159265358979 * r * r * r * g;
    INFO("two_way " << two_way << ": " << unsummed << " fluid particles of density 0, " << bubbles
                    << " bubbles, fluid momentum " << p[0] << " " << p[1] << " " << p[2]
                    << " kg m/s, expected " << (two_way ? expected : 0.0));
    REQUIRE(fluid == 8000);
    REQUIRE(unsummed == 1600);  // the test is about them: detached, never summed
    REQUIRE(finite == v.size());
    REQUIRE(bubbles == 300);  // all deep in the fluid: none removed
    if (two_way) {
      REQUIRE(p[2] == Approx(expected).epsilon(1e-4));
      REQUIRE(std::abs(p[0]) < 1e-4 * expected);
      REQUIRE(std::abs(p[1]) < 1e-4 * expected);
    } else {
      REQUIRE(p[2] == 0);
    }
  }
}

TEST_CASE("bubbles: bad input is named", "[bubbles]") {
  const auto bad = [](std::map<std::string, std::string> keys) {
    REQUIRE_THROWS(test::create_plugin(PluginKind::phenomenon, "bubbles", keys));
  };
  bad({{"radius", "-1e-4"}});
  bad({{"radius", "0"}});
  bad({{"diffusion", "-1"}});
  bad({{"mean_count", "-0.5"}});
  bad({{"drag_law", "oseen"}});
  bad({{"radius_distribution", "uniform"}});  // no range
  bad({{"radius_distribution", "uniform"}, {"radius_min", "3e-4"}, {"radius_max", "1e-4"}});
  bad({{"drag_law", "constant"}});  // no rise_velocity
  REQUIRE_NOTHROW(test::create_plugin(PluginKind::phenomenon, "bubbles", {}));
}
