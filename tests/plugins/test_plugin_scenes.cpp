// Every plugin's short scene (tests/plugins/scenes/*.yaml, loaded as `solvo run` loads a
// scene) on the test's backend: a physics check that holds on every backend, then the final
// state against the same scene run on the one-thread reference, particle by particle (by
// id). Under [openmp1] the backend is the reference, so only the physics checks run there.
// gravity_box, wcsph, akinci2012, akinci2013, dissolution, melting, rigid_bodies and the sph
// sampler
// (the one sampler that runs on the backend) each run in one scene at least; the writers
// are host code and have tests of their own (tests/output).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "backend_fixture.hpp"
#include "by_id.hpp"
#include "scene.hpp"
#include "solvo/builtin_plugins.hpp"
#include "solvo/phase.hpp"
#include "solvo/simulation.hpp"
#include "solvo/solids/solids.hpp"
#include "solvo/sph/phase_change.hpp"
#include "solvo/sph/rigid_contracts.hpp"

using namespace solvo;

namespace {

/// The columns compared, ordered by particle id.
struct State {
  std::vector<Vec3> x, v;
  std::vector<std::int32_t> phase, body;
  std::vector<Real> mass;  ///< empty where no plugin has masses (gravity_box)
};

using test::by_id;

State state_of(const ParticleSet& ps) {
  return {by_id<Vec3>(ps, "position"), by_id<Vec3>(ps, "velocity"),
          by_id<std::int32_t>(ps, "phase"), by_id<std::int32_t>(ps, "body"),
          ps.has_field("mass") ? by_id<Real>(ps, "mass") : std::vector<Real>{}};
}

/// A scene run to its end on `b`: the state after initialise() and at the end.
struct Run {
  State start, end;
  std::int64_t steps = 0, grid_builds = 0;
  std::vector<Real> solid_mass, dissolved_at;  ///< by id; dissolution and melting scenes
  std::vector<Real> temperature;               ///< by id; melting scenes only
};

/// `overrides`: `solvo run --set` options.
Run run(Backend& b, const std::string& scene_file, const std::vector<std::string>& overrides = {}) {
  register_builtin_plugins();
  // SOLVO_TEST_SCENES_DIR: where the scenes are when the binary runs in another tree (the
  // GPU machine's copy, scripts/device-run.sh).
  const char* dir = std::getenv("SOLVO_TEST_SCENES_DIR");
  app::Scene scene =
      app::load_scene(std::string(dir ? dir : SOLVO_TEST_SCENES) + "/" + scene_file, overrides);
  Simulation sim(b, scene.time);
  for (auto& p : scene.plugins) sim.add_plugin(p.name, std::move(p.plugin));
  sim.initialise();
  Run r;
  r.start = state_of(sim.particles());
  sim.run();
  r.end = state_of(sim.particles());
  r.steps = sim.step();
  r.grid_builds = std::int64_t(sim.grid_builds());
  if (sim.particles().has_field("dissolved_at")) {
    r.solid_mass = by_id<Real>(sim.particles(), "solid_mass");
    r.dissolved_at = by_id<Real>(sim.particles(), "dissolved_at");
  }
  if (sim.particles().has_field("melted_at")) {
    r.solid_mass = by_id<Real>(sim.particles(), "solid_mass");
    r.dissolved_at = by_id<Real>(sim.particles(), "melted_at");
    r.temperature = by_id<Real>(sim.particles(), "temperature");
  }
  return r;
}

double largest_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, double(norm(a[i] - b[i])));
  return worst;
}

/// The scene on the test's backend against the one-thread reference: the same particles and
/// steps, positions (of the particles in the same phase in both) within `cuda_tolerance` (m)
/// on CUDA and bit for bit on OpenMP, where
/// every primitive gives the same bits for any thread count (exec.hpp: fixed partitions,
/// a stable counting sort, and the only thread-dependent reductions are maxima). Skipped,
/// with a warning, where the backend is the reference.
void compare_with_reference(const Run& r, const std::string& scene_file, double cuda_tolerance,
                            int cuda_phase_changes = 0) {
  if (test::backend_is_reference()) {
    WARN(scene_file << ": the backend is the one-thread reference: no cross-backend comparison");
    return;
  }
  const Run ref = run(test::reference(), scene_file);
  REQUIRE(r.end.x.size() == ref.end.x.size());
  // On CUDA a particle that detached in one run only is counted (up to cuda_phase_changes),
  // not measured: it flows off from another place.
  const bool cuda = test::backend().kind() == BackendKind::cuda;
  double worst = 0;
  int phase_changes = 0;
  for (std::size_t i = 0; i < r.end.phase.size(); ++i) {
    const bool differs = r.end.phase[i] != ref.end.phase[i];
    phase_changes += differs;
    if (cuda && differs) continue;
    worst = std::max(worst, double(norm(r.end.x[i] - ref.end.x[i])));
  }
  INFO(scene_file << ": " << r.steps << " steps (reference " << ref.steps
                  << "), largest position difference " << worst << " m, " << phase_changes
                  << " particles in another phase");
  if (test::backend().kind() == BackendKind::openmp) {
    REQUIRE(r.steps == ref.steps);
    REQUIRE(worst == 0);
    REQUIRE(phase_changes == 0);
  } else {
    // CUDA orders the particles of a cell by atomics and divides and takes roots in fast
    // math, so sums round otherwise and SPH amplifies the difference step by step; the
    // time step (CFL on the largest speed) may then differ by a step.
    REQUIRE(std::abs(r.steps - ref.steps) <= 1);
    REQUIRE(worst < cuda_tolerance);
    REQUIRE(phase_changes <= cuda_phase_changes);
  }
}

}  // namespace

TEST_CASE("gravity_box's scene: the ballistic trajectory, on every backend", "[scenes]") {
  const Run r = run(test::backend(), "gravity_box.yaml");
  REQUIRE(r.end.x.size() == 7 * 9 * 7);
  REQUIRE(r.steps == 200);
  // x0 + v0 t + g t^2 / 2, no wall reached; exact steps up to about an ulp per step
  // (test_gravity_box), so 200 steps of rounding at |x| < 1 m: 4 * 200 * 1.2e-7 * 2.
  const double t = 0.2, tol = 4 * 200 * 1.2e-7 * 2;
  for (std::size_t i = 0; i < r.end.x.size(); ++i) {
    const Vec3 x0 = r.start.x[i];
    CHECK(std::fabs(r.end.x[i].x - (x0.x + 1.5 * t)) < tol);
    CHECK(std::fabs(r.end.x[i].y - (x0.y - 0.5 * 9.81 * t * t)) < tol);
    CHECK(std::fabs(r.end.x[i].z - (x0.z + 0.7 * t)) < tol);
  }
  // The same arithmetic on every backend, no sums: the same bits as the reference (CUDA's
  // fused multiply-adds may round once differently per step: the bound above).
  compare_with_reference(r, "gravity_box.yaml", tol);
}

namespace {
/// The dam break's physics: the water stayed in the 0.3 x 0.2 x 0.04 m tank (fluid within
/// a spacing of the walls' inner faces) and its front advanced from 8 cm.
void dam_break_physics(const Run& r) {
  double front = 0;
  for (std::size_t i = 0; i < r.end.x.size(); ++i) {
    if (r.end.phase[i] != phase::fluid) continue;
    const Vec3 x = r.end.x[i];
    front = std::max(front, double(x.x));
    REQUIRE(x.x > -0.01f);
    REQUIRE(x.x < 0.31f);
    REQUIRE(x.y > -0.01f);
    REQUIRE(x.z > -0.01f);
    REQUIRE(x.z < 0.05f);
  }
  INFO("front at " << front << " m");
  REQUIRE(front > 0.09);
}
}  // namespace

TEST_CASE("wcsph and akinci2012's scene: a short dam break", "[scenes]") {
  const Run r = run(test::backend(), "dam_break.yaml");
  dam_break_physics(r);
  // 1 % of the 1 cm spacing after 0.05 s: far below any physical difference, above what the
  // rounding grows to (test_wcsph's dam break).
  compare_with_reference(r, "dam_break.yaml", 1e-4);
}

TEST_CASE("akinci2013's scene: the dam break with surface tension and adhesion", "[scenes]") {
  const Run r = run(test::backend(), "surface_tension.yaml");
  dam_break_physics(r);
  // Surface tension acts: the fluid differs from the dam break without it by more than
  // the cross-backend tolerance below (it pulls the front back, adhesion holds the walls).
  const Run plain = run(test::backend(), "dam_break.yaml");
  const double effect = largest_distance(r.end.x, plain.end.x);
  INFO("largest displacement by surface tension and adhesion " << effect << " m");
  REQUIRE(effect > 1e-3);
  compare_with_reference(r, "surface_tension.yaml", 1e-4);
}

TEST_CASE("dissolution's scene: water dissolves the top of an sph-sampled ball", "[scenes]") {
  const Run r = run(test::backend(), "dissolution.yaml");
  // Every particle that left the solid is fluid with its own solid mass (Eq. 4's m_s,
  // carried over exactly) and a time of dissolution; none left a solid otherwise.
  int solid0 = 0, solid1 = 0, dissolved = 0;
  for (std::size_t i = 0; i < r.end.x.size(); ++i) {
    const bool was = r.start.phase[i] == phase::solid, is = r.end.phase[i] == phase::solid;
    solid0 += was;
    solid1 += is;
    if (was && !is) {
      ++dissolved;
      CHECK(r.end.phase[i] == phase::fluid);
      CHECK(r.end.mass[i] == r.solid_mass[i]);
      CHECK(r.dissolved_at[i] >= 0);
    }
    if (r.dissolved_at[i] >= 0) CHECK((was && !is));
    CHECK(std::isfinite(double(norm(r.end.x[i]))));
  }
  INFO(dissolved << " of " << solid0 << " solid particles dissolved");
  REQUIRE(solid0 == 400);
  REQUIRE(dissolved > 0);
  REQUIRE(dissolved < solid0);  // from the surface in: the inside is left
  // The sph sampler sums in another order on CUDA (other start paths), and Eq. 2 is summed
  // in the fluid's force pass there with atomics: particles near E0 may detach a step
  // earlier or later, and the fluid around them flows otherwise (5 to 18 mm on an H100 and an
  // H200, 2026-12-24). So on CUDA this scene is compared by its detachments, a tenth of the
  // dissolved count; positions are compared by the scenes above and the melting scenes below.
  compare_with_reference(r, "dissolution.yaml", std::numeric_limits<double>::infinity(),
                         std::max(2, dissolved / 10));
}

TEST_CASE("a neighbour skin: the particles that detach join the fluid's reused list", "[scenes]") {
  // With a skin the grid and the fluid's neighbour list outlive a step, and the list holds
  // entries for the particles that were fluid when it was recorded: a particle that detaches
  // must make the next step build (NeighbourGrid::rebuild_request), or its density is summed
  // over no neighbours (the dissolution scene then diverged). The runs with a skin of 0.5 h
  // reuse the grid and detach as many particles as those without, within the tenth that two
  // summation orders may move across E0 (as between backends, compare_with_reference).
  for (const char* scene : {"dissolution.yaml", "melting.yaml"}) {
    INFO(scene);
    const Run every = run(test::backend(), scene);
    const Run reused = run(test::backend(), scene, {"fluid.neighbour_skin=0.5"});
    const auto detached = [](const Run& r) {
      int n = 0;
      for (std::size_t i = 0; i < r.end.phase.size(); ++i)
        n += r.start.phase[i] == phase::solid && r.end.phase[i] == phase::fluid;
      return n;
    };
    const int n = detached(every), m = detached(reused);
    INFO("detached " << n << " without a skin, " << m << " with 0.5 h (" << reused.grid_builds
                     << " grid builds in " << reused.steps << " steps)");
    REQUIRE(n > 0);
    REQUIRE(reused.grid_builds < reused.steps / 2);
    REQUIRE(std::abs(m - n) <= std::max(2, n / 10));
    for (const Vec3& x : reused.end.x) REQUIRE(std::isfinite(double(norm(x))));
  }
}

TEST_CASE("rigid_bodies' scene: two cubes dropped into water stay rigid", "[scenes]") {
  const Run r = run(test::backend(), "rigid_bodies.yaml");
  // Each body moves rigidly: every particle keeps its distance to its body's first particle
  // (float positions, x = c + R r: a few 1e-7 m at |x| < 0.2 m; measured 1e-8), and both fell.
  double falls[2] = {0, 0};
  for (std::int32_t k = 0; k < 2; ++k) {
    std::size_t first = r.end.x.size();
    double drift = 0, fall = 0;
    int n = 0;
    for (std::size_t i = 0; i < r.end.x.size(); ++i) {
      if (r.start.body[i] != k) continue;
      REQUIRE(r.end.phase[i] == phase::solid);
      if (first == r.end.x.size()) first = i;
      drift = std::max(drift, std::fabs(double(norm(r.end.x[i] - r.end.x[first])) -
                                        double(norm(r.start.x[i] - r.start.x[first]))));
      fall += double(r.start.x[i].y - r.end.x[i].y);
      ++n;
    }
    INFO("body " << k << ": " << n << " particles, distance drift " << drift << " m, mean fall "
                 << fall / n << " m");
    REQUIRE(n >= 64);  // 4 or 5 lattice points along each edge
    CHECK(drift < 2e-6);
    // In 0.06 s from rest: at most the free fall's g t^2 / 2 = 1.77 cm; the water 5 mm
    // below slows but does not stop them.
    CHECK(fall / n > 0.005);
    CHECK(fall / n < 0.0177);
    falls[k] = fall / n;
  }
  // The water acts on the bodies: it holds the light cube (500 kg/m^3) back more than the
  // heavy one (2000 kg/m^3), which free fall alone would drop alike (measured: 1.63 and
  // 1.73 cm).
  CHECK(falls[0] < falls[1] - 5e-4);
  // As the dam break's: the water's sums round otherwise on CUDA; the bodies' loads are
  // summed in double and add nothing to that.
  compare_with_reference(r, "rigid_bodies.yaml", 1e-4);
}

namespace {
/// The melting scenes' checks: melted particles are fluid with their solid mass and a melt
/// time, they lay in the block's lowest layers (within h of the pan), and some solid is left.
void check_melted(const Run& r, const char* scene, int& melted) {
  int solid0 = 0;
  melted = 0;
  for (std::size_t i = 0; i < r.end.x.size(); ++i) {
    const bool was = r.start.phase[i] == phase::solid, is = r.end.phase[i] == phase::solid;
    solid0 += was;
    if (was && !is) {
      ++melted;
      CHECK(r.end.phase[i] == phase::fluid);
      CHECK(r.end.mass[i] == r.solid_mass[i]);
      CHECK(r.dissolved_at[i] >= 0);
      CHECK(r.start.x[i].y < 0.02f);  // the fluid's h above the pan's top at y = 0
    }
    if (r.dissolved_at[i] >= 0) CHECK((was && !is));
    CHECK(std::isfinite(double(norm(r.end.x[i]))));
  }
  INFO(scene << ": " << melted << " of " << solid0 << " solid particles melted");
  REQUIRE(solid0 == 343);  // 7 x 7 x 7 on the grid
  REQUIRE(melted > 0);
  REQUIRE(melted < solid0);
}
}  // namespace

TEST_CASE("melting's scene (Eq. 6): the block's bottom melts, the hot side first", "[scenes]") {
  const Run r = run(test::backend(), "melting.yaml");
  int melted = 0;
  check_melted(r, "melting.yaml", melted);
  // The pan is hotter towards +x (500 K/m): that side melts first.
  double hot = 0, cold = 0;
  int n_hot = 0, n_cold = 0;
  for (std::size_t i = 0; i < r.end.x.size(); ++i) {
    if (r.dissolved_at[i] < 0) continue;
    if (r.start.x[i].x > 0.055f) hot += r.dissolved_at[i], ++n_hot;
    if (r.start.x[i].x < 0.045f) cold += r.dissolved_at[i], ++n_cold;
  }
  REQUIRE(n_hot > 0);
  REQUIRE(n_cold > 0);
  INFO("mean melt time: hot side " << hot / n_hot << " s (" << n_hot << "), cold side "
                                   << cold / n_cold << " s (" << n_cold << ")");
  CHECK(hot / n_hot < cold / n_cold);
  compare_with_reference(r, "melting.yaml", 1e-3, std::max(2, melted / 10));
}

TEST_CASE("melting's scene (conduction): heat melts the block's bottom, temperatures bounded",
          "[scenes]") {
  const Run r = run(test::backend(), "melting_conduction.yaml");
  int melted = 0;
  check_melted(r, "melting_conduction.yaml", melted);
  // The maximum principle: every fluid and solid temperature between the ice's start and
  // the plate's; no solid above its melting temperature.
  for (std::size_t i = 0; i < r.end.x.size(); ++i) {
    if (r.end.phase[i] != phase::fluid && r.end.phase[i] != phase::solid) continue;
    CHECK(r.temperature[i] >= Real(263.15 - 0.01));
    CHECK(r.temperature[i] <= Real(373.15 + 0.01));
    if (r.end.phase[i] == phase::solid) CHECK(r.temperature[i] <= Real(273.15 + 0.01));
  }
  compare_with_reference(r, "melting_conduction.yaml", 1e-3, std::max(2, melted / 10));
}
