// rigid_bodies: mass properties from the volume masses, free fall (symplectic Euler, exact
// to rounding), a kinematic spin that turns every particle about the centre of mass, splitting,
// an elastic collision between two bodies, and the loads of several bodies (summed in one
// pass over the particles) against sums on the host.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <random>

#include "backend_fixture.hpp"
#include "plugin_fixture.hpp"
#include "solid_fixture.hpp"
#include "solvo/phase.hpp"
#include "solvo/simulation.hpp"

using namespace solvo;

namespace {

/// A solid of density 500 sampled on a 1 cm grid.
solids::SolidSpec solid(const std::string& name, geometry::ShapePtr shape,
                        const std::string& motion, Vec3 velocity = {0, 0, 0},
                        Vec3 omega = {0, 0, 0}) {
  solids::SolidSpec spec = test::grid_solid(name, std::move(shape), 0.01);
  spec.density = 500;
  spec.motion = motion;
  spec.velocity = velocity;
  spec.angular_velocity = omega;
  return spec;
}

/// The solids and the rigid_bodies plugin; no fluid, no container.
std::unique_ptr<Simulation> bodies(Backend& b, std::vector<solids::SolidSpec> specs, double end,
                                   std::map<std::string, std::string> rigid = {},
                                   double dt = 1e-3) {
  TimeSettings t;
  t.end_time = end;
  t.dt_max = dt;
  auto sim = std::make_unique<Simulation>(b, t);
  sim->set_domain({-1, -1, -1}, {1, 3, 1}, "test");  // no container: the grid's extent
  sim->add_plugin("solids", std::make_unique<solids::Solids>(std::move(specs)));
  sim->add_plugin("rigid_bodies", test::create_plugin(PluginKind::rigid, "rigid_bodies", rigid));
  return sim;
}

/// A 10 cm cube centred at (0, 1, 0) (or `shape`) with the given motion.
std::unique_ptr<Simulation> cube(Backend& b, const std::string& motion, Vec3 omega, double end,
                                 geometry::ShapePtr shape = nullptr,
                                 std::map<std::string, std::string> rigid = {}) {
  return bodies(
      b, {solid("cube", shape ? shape : test::cube_at({0, 1, 0}, 0.1), motion, {0, 0, 0}, omega)},
      end, std::move(rigid));
}

Vec3 centre_of(const ParticleSet& ps) {
  const auto x = ps.download<Vec3>("position");
  const auto m = ps.download<Real>("volume_mass");
  double total = 0, c[3] = {0, 0, 0};
  for (std::size_t i = 0; i < x.size(); ++i) {
    total += double(m[i]);
    for (int a = 0; a < 3; ++a) c[a] += double(m[i]) * double(at(x[i], a));
  }
  return {Real(c[0] / total), Real(c[1] / total), Real(c[2] / total)};
}

}  // namespace

TEST_CASE("a dynamic body falls as symplectic Euler predicts") {
  auto sim = cube(test::backend(), "dynamic", {0, 0, 0}, 0.1);
  sim->initialise();
  const Vec3 c0 = centre_of(sim->particles());
  CHECK(c0.y == Approx(1).margin(1e-5));
  sim->run();
  const double dt = 1e-3;
  const double n = double(sim->step());
  CHECK(n == 100);
  // v_k = -g k dt, y_n = y0 - g dt^2 n (n + 1) / 2.
  const Vec3 c = centre_of(sim->particles());
  CHECK(c.y == Approx(1 - 9.81 * dt * dt * n * (n + 1) / 2).epsilon(1e-5));
  CHECK(c.x == Approx(0).margin(1e-5));
  const auto v = sim->particles().download<Vec3>("velocity");
  CHECK(v[0].y == Approx(-9.81 * dt * n).epsilon(1e-5));
}

TEST_CASE("a kinematic body spins about its centre of mass") {
  auto sim = cube(test::backend(), "kinematic", {0, 2, 0}, 0.5);
  sim->initialise();
  const auto x0 = sim->particles().download<Vec3>("position");
  const auto id0 = sim->particles().download<std::int32_t>("id");
  sim->run();
  const auto x1 = sim->particles().download<Vec3>("position");
  const auto id1 = sim->particles().download<std::int32_t>("id");
  REQUIRE(x0.size() == x1.size());
  const double angle = 2 * 0.5;  // omega t about +y: x' = x cos + z sin, z' = -x sin + z cos
  std::vector<Vec3> start(x0.size());
  for (std::size_t i = 0; i < x0.size(); ++i) start[std::size_t(id0[i])] = x0[i];
  double worst = 0;
  for (std::size_t i = 0; i < x1.size(); ++i) {
    const Vec3 p = start[std::size_t(id1[i])];
    const double ex = p.x * std::cos(angle) + p.z * std::sin(angle);
    const double ez = -p.x * std::sin(angle) + p.z * std::cos(angle);
    worst = std::max({worst, std::fabs(double(x1[i].x) - ex), std::fabs(double(x1[i].z) - ez),
                      std::fabs(double(x1[i].y - p.y))});
  }
  CHECK(worst < 1e-5);
  const Vec3 c = centre_of(sim->particles());
  CHECK(c.y == Approx(1).margin(1e-5));  // spins in place
}

TEST_CASE("a kinematic body without a motion is refused") {
  solids::SolidSpec spec;
  Diagnostics errors;
  const Parameters p =
      Parameters::bind("solid", solids::solid_schema(),
                       MapSource({{"name", "spinner"}, {"motion", "kinematic"}}), errors);
  REQUIRE(errors.empty());
  CHECK_THROWS_WITH(solids::read_solid_keys(p, spec),
                    Catch::Contains("kinematic body needs a velocity or an angular_velocity"));
}

TEST_CASE("a body whose bridge dissolves splits into two, each with the parent's motion") {
  // Two 6 cm cubes 20 cm apart joined by a 1 cm bar, spinning about z at 1 rad/s.
  using geometry::make_box;
  using geometry::make_transformed;
  const geometry::Mat3d I = geometry::Mat3d::identity();
  auto dumbbell = make_transformed(
      geometry::make_union({make_transformed(make_box({0.06, 0.06, 0.06}), {{-0.1, 0, 0}, I, 1}),
                            make_transformed(make_box({0.06, 0.06, 0.06}), {{0.1, 0, 0}, I, 1}),
                            make_box({0.16, 0.01, 0.01})}),
      {{0, 1, 0}, I, 1});
  auto sim =
      cube(test::backend(), "dynamic", {0, 0, 1}, 0.002, dumbbell, {{"gravity", "[0, 0, 0]"}});
  sim->initialise();
  ParticleSet& ps = sim->particles();
  // Dissolve the bar: every solid particle with |x| < 0.07.
  auto x = ps.download<Vec3>("position");
  auto phase = ps.download<std::int32_t>("phase");
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::fabs(x[i].x) < 0.07f) phase[i] = phase::fluid;
  ps.upload("phase", phase);
  double before = 0, mass = 0;  // the parent's centre once the bar is gone
  {
    const auto m0 = ps.download<Real>("volume_mass");
    for (std::size_t i = 0; i < x.size(); ++i)
      if (phase[i] == phase::solid) {
        before += double(m0[i]) * double(x[i].x);
        mass += double(m0[i]);
      }
    before /= mass;
  }
  sim->advance();
  const auto* motion = sim->shared<sph::BodyMotionSet>();
  REQUIRE(motion);
  REQUIRE(motion->omega.size() == 2);
  x = ps.download<Vec3>("position");
  phase = ps.download<std::int32_t>("phase");
  const auto body = ps.download<std::int32_t>("body");
  const auto v = ps.download<Vec3>("velocity");
  const auto m = ps.download<Real>("volume_mass");
  // Mass-weighted: a rigid part's mean velocity is its centre's.
  double vy[2] = {0, 0}, cx[2] = {0, 0}, n[2] = {0, 0};
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (phase[i] != phase::solid) continue;
    const int side = x[i].x > 0 ? 1 : 0;
    vy[side] += double(m[i]) * double(v[i].y);
    cx[side] += double(m[i]) * double(x[i].x);
    n[side] += double(m[i]);
  }
  // Each end is one body, the two differ.
  std::int32_t id[2] = {-2, -2};
  bool consistent = true;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (phase[i] != phase::solid) continue;
    const int side = x[i].x > 0 ? 1 : 0;
    if (id[side] == -2) id[side] = body[i];
    consistent = consistent && id[side] == body[i];
  }
  CHECK(consistent);
  CHECK(id[0] != id[1]);
  // omega x (c_part - c) with omega = z: v_y = c_part,x - c_x (the grid's lattice is not
  // quite symmetric, so the parent's centre is measured, not assumed at 0).
  CHECK(vy[1] / n[1] == Approx(cx[1] / n[1] - before).epsilon(0.01));
  CHECK(vy[0] / n[0] == Approx(cx[0] / n[0] - before).epsilon(0.01));
  CHECK(cx[1] / n[1] == Approx(0.1).epsilon(0.15));
  CHECK(motion->omega[0].z == Approx(1).epsilon(1e-3));
  CHECK(motion->omega[1].z == Approx(1).epsilon(1e-3));
}

TEST_CASE("two bodies that collide head-on bounce apart, momentum conserved") {
  // Two 6 cm cubes 4 cm apart approach at 0.5 m/s each, without gravity or damping: an
  // elastic contact reverses the velocities, and the pair forces are equal and opposite.
  const double v0 = 0.5;
  auto sim =
      bodies(test::backend(),
             {solid("left", test::cube_at({-0.05, 1, 0}, 0.06), "dynamic", {Real(v0), 0, 0}),
              solid("right", test::cube_at({0.05, 1, 0}, 0.06), "dynamic", {Real(-v0), 0, 0})},
             0.12, {{"gravity", "[0, 0, 0]"}, {"contact_damping", "0"}}, 1e-4);
  sim->initialise();
  ParticleSet& ps = sim->particles();
  double closest = 1, worst_momentum = 0;
  while (sim->advance()) {
    const auto x = ps.download<Vec3>("position");
    const auto v = ps.download<Vec3>("velocity");
    const auto body = ps.download<std::int32_t>("body");
    const auto m = ps.download<Real>("volume_mass");
    double p = 0, scale = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      p += double(m[i]) * double(v[i].x);
      scale += double(m[i]) * v0;
      for (std::size_t j = 0; j < x.size(); ++j)
        if (body[i] != body[j] && body[i] == 0)
          closest = std::min(closest, double(norm(x[i] - x[j])));
    }
    worst_momentum = std::max(worst_momentum, std::fabs(p) / scale);
  }
  const auto v = ps.download<Vec3>("velocity");
  const auto body = ps.download<std::int32_t>("body");
  const auto x = ps.download<Vec3>("position");
  double vx[2] = {0, 0}, n[2] = {0, 0};
  for (std::size_t i = 0; i < v.size(); ++i) {
    vx[body[i]] += double(v[i].x);
    n[body[i]] += 1;
  }
  // Which body is which: the sampled order is left (0) then right (1).
  CHECK(vx[0] / n[0] == Approx(-v0).epsilon(0.05));
  CHECK(vx[1] / n[1] == Approx(v0).epsilon(0.05));
  CHECK(worst_momentum < 1e-4);
  // They touched (closer than the 4 cm start gap plus a spacing) but never overlapped:
  // penetration v / omega is about 2.4 mm of the 1 cm contact distance.
  CHECK(closest < 0.01);
  CHECK(closest > 0.005);
}

TEST_CASE("a body left with one particle, or none, moves on without a NaN") {
  auto sim = cube(test::backend(), "dynamic", {0, 0, 3}, 0.01);
  sim->initialise();
  ParticleSet& ps = sim->particles();
  auto phase = ps.download<std::int32_t>("phase");
  const auto x = ps.download<Vec3>("position");
  // Keep the corner particle (largest x + y + z) of the cube only.
  std::size_t corner = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i].x + x[i].y + x[i].z > x[corner].x + x[corner].y + x[corner].z) corner = i;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (i != corner) phase[i] = phase::fluid;
  ps.upload("phase", phase);
  sim->advance();
  for (const Vec3& v : ps.download<Vec3>("velocity")) REQUIRE(std::isfinite(double(norm(v))));
  for (const Vec3& p : ps.download<Vec3>("position")) REQUIRE(std::isfinite(double(norm(p))));
  // Then none: the body is empty, the step still runs.
  std::fill(phase.begin(), phase.end(), phase::fluid);
  ps.upload("phase", phase);
  sim->advance();
  for (const Vec3& p : ps.download<Vec3>("position")) REQUIRE(std::isfinite(double(norm(p))));
  const auto* motion = sim->shared<sph::BodyMotionSet>();
  REQUIRE(motion);
  CHECK(norm(motion->omega[0]) == 0);  // the empty body no longer spins
}

TEST_CASE("the loads of four bodies, summed in one pass, move each as Newton-Euler predicts") {
  // Four cubes of 70 000 particles at 5 mm in all (enough for the backend's threads to split
  // every pass), side by side so that the neighbour grid's order interleaves their
  // particles; no gravity, and on every particle a force uploaded as the fluid's. One step
  // from rest: v = dt F / M and omega = dt I^-1 T (no gyroscopic term at rest), with F, T
  // and I summed here on the host in double, body by body.
  const double s = 0.005, dt = 1e-3;
  std::vector<solids::SolidSpec> specs;
  const double edges[4] = {0.16, 0.12, 0.16, 0.05};
  double x0 = 0;
  for (int k = 0; k < 4; ++k) {
    solids::SolidSpec spec =
        test::grid_solid("cube" + std::to_string(k), test::cube_at({Real(x0), 1, 0}, edges[k]), s);
    spec.density = 500;
    spec.motion = "dynamic";
    specs.push_back(std::move(spec));
    x0 += edges[k] / 2 + 0.02 + (k < 3 ? edges[k + 1] / 2 : 0);
  }
  auto sim = bodies(test::backend(), std::move(specs), dt, {{"gravity", "[0, 0, 0]"}}, dt);
  sim->initialise();
  ParticleSet& ps = sim->particles();
  const auto x = ps.download<Vec3>("position");
  const auto m = ps.download<Real>("volume_mass");
  const auto body = ps.download<std::int32_t>("body");
  const auto id = ps.download<std::int32_t>("id");
  REQUIRE(x.size() > 65000);
  // A force with a torque about every axis, a uniform part and a random one.
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> noise(-1e-3f, 1e-3f);
  std::vector<Vec3> f(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    f[i] = Vec3{2e-4f + 0.01f * (x[i].y - 1) + noise(rng), 1e-4f + 0.01f * x[i].z + noise(rng),
                0.01f * x[i].x + noise(rng)};
  ps.upload("boundary_force", f);
  const auto* solids = sim->shared<geometry::SolidSet>();
  REQUIRE(solids);
  sim->advance();
  const auto* motion = sim->shared<sph::BodyMotionSet>();
  REQUIRE(motion);
  REQUIRE(motion->omega.size() == 4);
  const auto v1 = ps.download<Vec3>("velocity");
  const auto id1 = ps.download<std::int32_t>("id");
  std::vector<std::size_t> now(x.size());  // by id: where the particle is after the step
  for (std::size_t i = 0; i < id1.size(); ++i) now[std::size_t(id1[i])] = i;
  for (int k = 0; k < 4; ++k) {
    double M = 0, c[3] = {0, 0, 0};
    for (std::size_t i = 0; i < x.size(); ++i)
      if (body[i] == k) {
        M += double(m[i]);
        for (int a = 0; a < 3; ++a) c[a] += double(m[i]) * double(at(x[i], a));
      }
    for (double& ca : c) ca /= M;
    double F[3] = {0, 0, 0}, T[3] = {0, 0, 0}, I[3][3] = {}, mv[3] = {0, 0, 0};
    const double own = solids->solids[std::size_t(k)].spacing;  // (V / N)^(1/3)
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (body[i] != k) continue;
      const double r[3] = {x[i].x - c[0], x[i].y - c[1], x[i].z - c[2]};
      const double fi[3] = {f[i].x, f[i].y, f[i].z};
      for (int a = 0; a < 3; ++a) F[a] += fi[a];
      T[0] += r[1] * fi[2] - r[2] * fi[1];
      T[1] += r[2] * fi[0] - r[0] * fi[2];
      T[2] += r[0] * fi[1] - r[1] * fi[0];
      const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + own * own / 6;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) I[a][b] += double(m[i]) * ((a == b) * r2 - r[a] * r[b]);
      const Vec3 vi = v1[now[std::size_t(id[i])]];
      for (int a = 0; a < 3; ++a) mv[a] += double(m[i]) * double(at(vi, a));
    }
    // omega = dt I^-1 T by Cramer's rule.
    const auto det = [](const double A[3][3]) {
      return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
             A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
             A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
    };
    double omega[3], largest = 0;
    for (int col = 0; col < 3; ++col) {
      double A[3][3];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) A[a][b] = b == col ? T[a] : I[a][b];
      omega[col] = dt * det(A) / det(I);
      largest = std::max(largest, std::fabs(omega[col]));
    }
    INFO("body " << k << ": F = " << F[0] << ", " << F[1] << ", " << F[2]
                 << " N; omega = " << omega[0] << ", " << omega[1] << ", " << omega[2] << " rad/s");
    REQUIRE(largest > 1e-6);  // the torque is there
    for (int a = 0; a < 3; ++a) {
      // The mass-weighted mean particle velocity is the centre's, v = dt F / M (the spin
      // adds nothing to it): the body's sums agree with the host's to double rounding, the
      // float velocities and their mean to a few 1e-7 of the largest component.
      const double v = dt * F[a] / M;
      CHECK(mv[a] / M == Approx(v).margin(1e-5 * std::fabs(dt * F[0] / M) + 1e-12));
      // The published spin is float: 1e-6 of the largest component.
      CHECK(double(at(motion->omega[std::size_t(k)], a)) ==
            Approx(omega[a]).margin(1e-6 * largest));
    }
  }
}
