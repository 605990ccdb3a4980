// Dissolution, paper Eq. 2-3, on hand-computed cases on every backend: the excitation of a
// solid particle from approaching, receding and distant fluid particles, the spin term,
// Eq. 3 as printed, and the phase change past E0 conserving mass.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "backend_fixture.hpp"
#include "dissolution_kernels.hpp"
#include "dissolution_step.hpp"
#include "dissolution_views.hpp"
#include "plugin_fixture.hpp"
#include "solid_fixture.hpp"
#include "solvo/buffer.hpp"
#include "solvo/neighbour_list.hpp"
#include "solvo/particle_set.hpp"
#include "solvo/phase.hpp"
#include "solvo/simulation.hpp"
#include "wcsph_kernels.hpp"
#include "wcsph_views.hpp"

using namespace solvo;

namespace {

constexpr double pi = 3.14159265358979323846;
double poly6(double r2, double h) {
  return 315 / (64 * pi * std::pow(h, 9)) * std::pow(h * h - r2, 3);
}

struct Scene {
  ParticleSet ps;
  explicit Scene(Backend& b) : ps(b) {
    // s at the origin (solid, m_vs = 2, m_s = 0.7); f1 approaching along -x at speed 2;
    // f2 receding along +y; f3 beyond the support h = 1.
    ps.append(4);
    ps.upload("position", std::vector<Vec3>{{0, 0, 0}, {0.5f, 0, 0}, {0, 0.5f, 0}, {0, 0, 1.5f}});
    ps.upload("velocity", std::vector<Vec3>{{0, 0, 0}, {-2, 0, 0}, {0, 1, 0}, {0, 0, -5}});
    ps.upload("phase",
              std::vector<std::int32_t>{phase::solid, phase::fluid, phase::fluid, phase::fluid});
    ps.upload("body", std::vector<std::int32_t>{0, -1, -1, -1});
    for (const char* f :
         {"mass", "density", "volume_mass", "solid_mass", "activation_energy", "excitation",
          "dissolved_at", "solid_fraction", "exposure_support", "exposure_volume"})
      ps.add_field<Real>(f, "", false);
    ps.upload("mass", std::vector<Real>{0.1f, 1, 1, 1});  // the solid's: its Akinci Psi
    ps.upload("density", std::vector<Real>{0, 1000, 1000, 1000});
    ps.upload("volume_mass", std::vector<Real>{2, 0, 0, 0});
    ps.upload("solid_mass", std::vector<Real>{0.7f, 0, 0, 0});
    ps.upload("activation_energy", std::vector<Real>{1e30f, 0, 0, 0});
    ps.upload("dissolved_at", std::vector<Real>{-1, -1, -1, -1});
  }
  dissolution::Views views() { return dissolution::views_of(ps); }
};

double excite(Backend& b, Scene& s, bool unit,
              dissolution::BodyMotion motion = {nullptr, nullptr, 0}) {
  NeighbourGrid grid(b, {-2, -2, -2}, {2, 2, 2}, 1);
  grid.build(s.ps);
  Buffer<std::uint8_t> cells;
  dissolution::excite(b, grid, s.views(),
                      dissolution::Settings{1, {Real(1e-5), unit}, 1000, Real(0.75)}, motion,
                      cells);
  const auto phase = s.ps.download<std::int32_t>("phase");
  const auto e = s.ps.download<Real>("excitation");
  for (std::size_t i = 0; i < e.size(); ++i)
    if (phase[i] == phase::solid) return double(e[i]);
  return -1;
}

/// A block of 8^3 solid particles of body 0 (spacing 1/3 of the support h = 1, so that the
/// inner ones are buried deeper than h) in a cloud of fluid (and a few wall particles) with
/// random velocities, some of it inside the block's stencil cells.
std::unique_ptr<ParticleSet> block_in_fluid_cloud(Backend& b) {
  const double h = 1;
  std::vector<Vec3> x, v;
  std::vector<std::int32_t> phase;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) {
        x.push_back(Vec3{float(i), float(j), float(k)} * float(h / 3));
        v.push_back(Vec3{0, 0, 0});
        phase.push_back(phase::solid);
      }
  std::uint32_t seed = 12345;
  auto u = [&] {
    seed = seed * 1664525u + 1013904223u;
    return float(seed >> 8) / float(1 << 24);
  };
  for (int n = 0; n < 3000; ++n) {
    const Vec3 p{u() * 6 - 2.5f, u() * 6 - 2.5f, u() * 6 - 2.5f};
    if (p.x > -0.1f && p.x < 2.45f && p.y > -0.1f && p.y < 2.45f && p.z > -0.1f && p.z < 2.45f)
      continue;  // not inside the block
    x.push_back(p);
    v.push_back(Vec3{u() * 2 - 1, u() * 2 - 1, u() * 2 - 1});
    phase.push_back(n % 50 == 0 ? phase::boundary : phase::fluid);
  }
  const std::size_t n = x.size();
  auto set = std::make_unique<ParticleSet>(b);
  ParticleSet& ps = *set;
  ps.append(Index(n));
  ps.upload("position", x);
  ps.upload("velocity", v);
  ps.upload("phase", phase);
  ps.upload("body", std::vector<std::int32_t>(n, 0));
  for (const char* f :
       {"mass", "density", "volume_mass", "solid_mass", "activation_energy", "excitation",
        "dissolved_at", "solid_fraction", "exposure_support", "exposure_volume"})
    ps.add_field<Real>(f, "", false);
  std::vector<Real> mass(n), density(n, 1000);
  for (std::size_t i = 0; i < n; ++i) mass[i] = phase[i] == phase::solid ? 0.05f : 1 + u();
  ps.upload("mass", mass);
  ps.upload("density", density);
  ps.upload("volume_mass", std::vector<Real>(n, 2));
  ps.upload("activation_energy", std::vector<Real>(n, 1e30f));
  ps.upload("excitation", std::vector<Real>(n, 0));
  return set;
}

}  // namespace

TEST_CASE("Eq. 2-3: excitation from approaching fluid only, weighted by poly6") {
  Backend& b = test::backend();
  const double eps = 1e-5, w = poly6(0.25, 1), m_rho = 1.0 / 1000;
  {
    Scene s(b);
    // f1: |v_l| = (v_f - v_s) . unit(x_s - x_f) = 2; f2 recedes: |v_l| = 0, only eps.
    const double expected = 0.5 * 2 * (m_rho * (2 + eps) * (2 + eps) * w + m_rho * eps * eps * w);
    CHECK(excite(b, s, true) == Approx(expected).epsilon(1e-5));
    // Accumulates: a second step adds as much again.
    CHECK(excite(b, s, true) == Approx(2 * expected).epsilon(1e-5));
  }
  {
    Scene s(b);
    // As printed: (v_f - v_s) . (x_s - x_f) = (-2)(-0.5) = 1.
    const double expected = 0.5 * 2 * (m_rho * (1 + eps) * (1 + eps) * w + m_rho * eps * eps * w);
    CHECK(excite(b, s, false) == Approx(expected).epsilon(1e-5));
  }
  {
    Scene s(b);
    // Spin omega = z about (-1, 0, 0): v_w = |omega x r| = 1 at the solid particle.
    Buffer<Vec3> omega(b, std::vector<Vec3>{{0, 0, 1}}), centre(b, std::vector<Vec3>{{-1, 0, 0}});
    const double expected =
        0.5 * 2 * (m_rho * (3 + eps) * (3 + eps) * w + m_rho * (1 + eps) * (1 + eps) * w);
    CHECK(excite(b, s, true, {omega.data(), centre.data(), 1}) == Approx(expected).epsilon(1e-5));
  }
}

TEST_CASE("past E0 a solid particle becomes fluid with its own mass") {
  Backend& b = test::backend();
  Scene s(b);
  s.ps.upload("activation_energy", std::vector<Real>{2e-3f, 0, 0, 0});
  NeighbourGrid grid(b, {-2, -2, -2}, {2, 2, 2}, 1);
  grid.build(s.ps);
  const dissolution::Settings settings{1, {Real(1e-5), true}, 1000, Real(0.75)};
  Buffer<std::uint8_t> cells;
  dissolution::excite(b, grid, s.views(), settings, dissolution::BodyMotion{nullptr, nullptr, 0},
                      cells);
  // 2.64e-3 J > 2e-3 J, and alone in its body: phi_s = Psi W(0) / rho0
  {
    const auto phi = s.ps.download<Real>("solid_fraction");
    const auto ids = s.ps.download<std::int32_t>("id");
    for (std::size_t i = 0; i < ids.size(); ++i)
      if (ids[i] == 0) CHECK(phi[i] == Approx(0.1 / 1000 * poly6(0, 1)).epsilon(1e-5));
  }
  Buffer<Index> changed(b, std::vector<Index>{0});
  Buffer<Index> stale(b, std::vector<Index>{0});
  dissolution::detach(b, s.views(), settings, 0.25, changed.data(), stale.data());
  CHECK(changed.at(0) == 1);  // the boundary plugin recomputes the solids' Psi
  CHECK(stale.at(0) == 1);    // and the exposure volumes are recomputed
  const auto phase = s.ps.download<std::int32_t>("phase");
  const auto body = s.ps.download<std::int32_t>("body");
  const auto mass = s.ps.download<Real>("mass");
  const auto when = s.ps.download<Real>("dissolved_at");
  const auto id = s.ps.download<std::int32_t>("id");
  for (std::size_t i = 0; i < phase.size(); ++i) {
    CHECK(phase[i] == phase::fluid);
    if (id[i] == 0) {
      CHECK(body[i] == -1);
      CHECK(mass[i] == Approx(0.7));  // m_s: the solid's mass carried into the fluid
      CHECK(when[i] == Approx(0.25));
    } else {
      CHECK(mass[i] == 1);
      CHECK(when[i] == -1);
    }
  }
}

TEST_CASE("a solid particle against a wall stays solid past E0 (no room for fluid)") {
  // The case above, with the receding fluid particle f2 turned into a wall particle of
  // Psi 1200: phi_s = (0.1 W(0) + 1200 W(0.5)) / rho0 = 0.79 > exposure 0.75.
  Backend& b = test::backend();
  Scene s(b);
  s.ps.upload("activation_energy", std::vector<Real>{2e-3f, 0, 0, 0});
  s.ps.upload("phase",
              std::vector<std::int32_t>{phase::solid, phase::fluid, phase::boundary, phase::fluid});
  s.ps.upload("mass", std::vector<Real>{0.1f, 1, 1200, 1});
  NeighbourGrid grid(b, {-2, -2, -2}, {2, 2, 2}, 1);
  grid.build(s.ps);
  const dissolution::Settings settings{1, {Real(1e-5), true}, 1000, Real(0.75)};
  Buffer<std::uint8_t> cells;
  dissolution::excite(b, grid, s.views(), settings, dissolution::BodyMotion{nullptr, nullptr, 0},
                      cells);
  Buffer<Index> changed(b, std::vector<Index>{0});
  dissolution::detach(b, s.views(), settings, 0.25, changed.data(), nullptr);
  CHECK(changed.at(0) == 0);  // nothing detached: the solids' Psi stays
  const auto phase = s.ps.download<std::int32_t>("phase");
  const auto id = s.ps.download<std::int32_t>("id");
  const auto e = s.ps.download<Real>("excitation");
  const auto phi = s.ps.download<Real>("solid_fraction");
  for (std::size_t i = 0; i < phase.size(); ++i)
    if (id[i] == 0) {
      CHECK(e[i] > 2e-3f);  // excited past E0 by f1 ...
      CHECK(phi[i] == Approx((0.1 * poly6(0, 1) + 1200 * poly6(0.25, 1)) / 1000).epsilon(1e-4));
      CHECK(phase[i] == phase::solid);  // ... but walled in
    }
}

TEST_CASE("Eq. 2 over the cells that hold fluid equals the sum over every particle") {
  // A block of 8^3 solid particles (spacing h/3, so that the inner ones are buried deeper
  // than h) in a cloud of fluid with random velocities, some of it inside the block's
  // stencil cells; a grid of cells h/2. Every solid particle's excitation and, at outputs,
  // its phi_s against brute force over all particles in double.
  Backend& b = test::backend();
  const double h = 1;
  const auto set = block_in_fluid_cloud(b);
  ParticleSet& ps = *set;
  const std::size_t n = std::size_t(ps.size());
  NeighbourGrid grid(b, {-3, -3, -3}, {4, 4, 4}, Real(h), 2);
  grid.build(ps);
  const dissolution::Settings settings{Real(h), {Real(1e-5), true}, 1000, Real(0.75)};
  Buffer<std::uint8_t> cells;
  dissolution::excite(b, grid, dissolution::views_of(ps), settings,
                      dissolution::BodyMotion{nullptr, nullptr, 0}, cells);
  SOLVO_RUN_KERNEL(b, phase_change_exposure, grid.view(),
                   dissolution::phase_change_views(dissolution::views_of(ps)),
                   dissolution::phase_change_rule(settings), true);
  const auto xs = ps.download<Vec3>("position"), vs = ps.download<Vec3>("velocity");
  const auto ph = ps.download<std::int32_t>("phase");
  const auto m = ps.download<Real>("mass");
  const auto e = ps.download<Real>("excitation"), phi = ps.download<Real>("solid_fraction");
  int buried = 0, excited = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (ph[s] != phase::solid) continue;
    double sum = 0, fraction = 0;
    for (std::size_t f = 0; f < n; ++f) {
      const double rx = xs[s].x - xs[f].x, ry = xs[s].y - xs[f].y, rz = xs[s].z - xs[f].z;
      const double r2 = rx * rx + ry * ry + rz * rz;
      if (r2 >= h * h) continue;
      if (ph[f] != phase::fluid) {
        fraction += m[f] / 1000.0 * poly6(r2, h);
        continue;
      }
      const double r = std::sqrt(r2);
      double vl =
          r > 0
              ? ((vs[f].x - vs[s].x) * rx + (vs[f].y - vs[s].y) * ry + (vs[f].z - vs[s].z) * rz) / r
              : 0;
      vl = std::max(vl, 0.0) + 1e-5;
      sum += m[f] / 1000.0 * vl * vl * poly6(r2, h);
    }
    const double expected = 0.5 * 2 * sum;
    if (expected == 0) ++buried;
    if (expected > 1e-6) ++excited;
    CHECK(double(e[s]) == Approx(expected).epsilon(1e-4).margin(1e-12));
    CHECK(double(phi[s]) == Approx(fraction).epsilon(1e-4));
  }
  CHECK(buried > 0);    // the case has buried particles ...
  CHECK(excited > 50);  // ... and exposed ones

  // phi_s at the solid's own scale: h_e = 2.6 solid spacings, V_e = 1 / sum_k W(x_s - x_k, h_e)
  // over the solid particles (itself included), walls with their Psi / rho0.
  const double he = 2.6 * h / 3;
  std::vector<Real> support(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (ph[i] == phase::solid) support[i] = Real(he);
  ps.upload("exposure_support", support);
  dissolution::Settings own = settings;
  own.solid_support = true;
  SOLVO_RUN_KERNEL(b, phase_change_exposure_volumes, grid.view(),
                   dissolution::phase_change_views(dissolution::views_of(ps)),
                   dissolution::phase_change_rule(own), nullptr);
  SOLVO_RUN_KERNEL(b, phase_change_exposure, grid.view(),
                   dissolution::phase_change_views(dissolution::views_of(ps)),
                   dissolution::phase_change_rule(own), true);
  const auto phi_own = ps.download<Real>("solid_fraction");
  auto dist2 = [&](std::size_t i, std::size_t j) {
    const double rx = xs[i].x - xs[j].x, ry = xs[i].y - xs[j].y, rz = xs[i].z - xs[j].z;
    return rx * rx + ry * ry + rz * rz;
  };
  std::vector<double> ve(n, 0);
  for (std::size_t s = 0; s < n; ++s) {
    if (ph[s] != phase::solid) continue;
    double sum = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (ph[k] == phase::solid && dist2(s, k) < he * he) sum += poly6(dist2(s, k), he);
    ve[s] = 1 / sum;
  }
  for (std::size_t s = 0; s < n; ++s) {
    if (ph[s] != phase::solid) continue;
    double fraction = 0;
    for (std::size_t b2 = 0; b2 < n; ++b2) {
      const double r2 = dist2(s, b2);
      if (r2 >= he * he || ph[b2] == phase::fluid) continue;
      fraction += (ph[b2] == phase::solid ? ve[b2] : m[b2] / 1000.0) * poly6(r2, he);
    }
    CHECK(double(phi_own[s]) == Approx(fraction).epsilon(1e-4));
  }
}

namespace {

/// phi_s of a lattice cube of side 6 at spacing d, in the middle of a face and one layer in.
std::pair<double, double> face_and_second_layer(Backend& b, double d, bool solid_support) {
  const int n = int(std::lround(6 / d));
  std::vector<Vec3> x;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        x.push_back(Vec3{float((i + 0.5) * d), float((j + 0.5) * d), float((k + 0.5) * d)});
  ParticleSet ps(b);
  ps.append(Index(x.size()));
  ps.upload("position", x);
  ps.upload("phase", std::vector<std::int32_t>(x.size(), phase::solid));
  ps.upload("body", std::vector<std::int32_t>(x.size(), 0));
  for (const char* f :
       {"mass", "density", "volume_mass", "solid_mass", "activation_energy", "excitation",
        "dissolved_at", "solid_fraction", "exposure_support", "exposure_volume"})
    ps.add_field<Real>(f, "", false);
  const double h = 2;  // the fluid's support: 4 and 8 spacings
  // The Akinci volumes over a lattice are those of its bulk only inside; at the faces they
  // are larger, as akinci2012 computes them (1 / sum W): here from the same lattice sum.
  std::vector<Real> psi(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    double sum = 0;
    for (const Vec3& y : x) {
      const double r2 = double(dot(x[i] - y, x[i] - y));
      if (r2 < h * h) sum += poly6(r2, h);
    }
    psi[i] = Real(1000 / sum);
  }
  ps.upload("mass", psi);
  ps.upload("exposure_support", std::vector<Real>(x.size(), Real(2.6 * d)));
  NeighbourGrid grid(b, {-1, -1, -1}, {7, 7, 7}, Real(h));
  grid.build(ps);
  dissolution::Settings s{Real(h), {Real(1e-5), true}, 1000, Real(0.98)};
  s.solid_support = solid_support;
  const dissolution::Views v = dissolution::views_of(ps);
  SOLVO_RUN_KERNEL(b, phase_change_exposure_volumes, grid.view(),
                   dissolution::phase_change_views(v), dissolution::phase_change_rule(s), nullptr);
  SOLVO_RUN_KERNEL(b, phase_change_exposure, grid.view(), dissolution::phase_change_views(v),
                   dissolution::phase_change_rule(s), true);
  const auto phi = ps.download<Real>("solid_fraction");
  const auto pos = ps.download<Vec3>("position");
  double face = -1, second = -1;
  const float c = float((n / 2 + 0.5) * d);
  for (std::size_t i = 0; i < pos.size(); ++i) {
    if (pos[i].y != c || pos[i].z != c) continue;
    if (pos[i].x == float(0.5 * d)) face = phi[i];
    if (pos[i].x == float(1.5 * d)) second = phi[i];
  }
  return {face, second};
}

}  // namespace

TEST_CASE("Eq. 2 summed in the fluid's force pass equals the dissolution's own pass") {
  // The block in its fluid cloud, spinning about z through (1, 1, 1) at 3 rad/s (v_w): E_s
  // from the dissolution's own pass against E_s from wcsph's force pass, which adds each
  // fluid particle's term to its solid neighbours' sums (sph::ExcitationRequest), folded in
  // by excite_from_sums; with the grid and with the fluid's neighbour list. Only where the
  // sums happen differs.
  Backend& b = test::backend();
  const auto set = block_in_fluid_cloud(b);
  ParticleSet& ps = *set;
  const std::size_t n = std::size_t(ps.size());
  for (const char* f : {"pressure", "boundary_viscosity", "excitation_sum"})
    ps.add_field<Real>(f, "", false);
  ps.add_field<Vec3>("acceleration", "", false);
  NeighbourGrid grid(b, {-3, -3, -3}, {4, 4, 4}, 1, 2);
  grid.build(ps);
  const dissolution::Settings settings{1, {Real(1e-5), true}, 1000, Real(0.75)};
  Buffer<Vec3> omega(b, std::vector<Vec3>{{0, 0, 3}}), centre(b, std::vector<Vec3>{{1, 1, 1}});
  const dissolution::BodyMotion spin{omega.data(), centre.data(), 1};
  Buffer<std::uint8_t> cells;
  dissolution::excite(b, grid, dissolution::views_of(ps), settings, spin, cells);
  const auto own = ps.download<Real>("excitation");
  const auto phase = ps.download<std::int32_t>("phase");
  const auto density = ps.download<Real>("density");
  wcsph::FluidParameters p{};
  p.h = 1;
  p.rest_density = 1000;
  p.stiffness = 1;
  p.gamma = 7;
  p.sound_speed = 10;
  p.alpha = Real(0.02);
  p.kernel = sph::Kernel::muller;
  p.viscosity = wcsph::ViscosityKind::artificial;
  p.excitation = settings.excitation;
  p.spin = spin;
  for (const bool listed : {false, true}) {
    ps.upload("excitation", std::vector<Real>(n, 0));
    wcsph::FluidViews f = wcsph::views_of(ps);
    f.excitation_sums = ps.field<Real>("excitation_sum").data;
    f.body = ps.field<std::int32_t>("body").data;
    NeighbourList list;
    if (listed) {  // the density pass records the list; the own pass saw rho_f = 1000
      bool record = false;
      f.neighbours = list.prepare(b, grid, ps.size(), 96, record);
      SOLVO_RUN_KERNEL(b, wcsph_density, grid.view(), f, p, record);
      ps.upload("density", density);
    }
    SOLVO_RUN_KERNEL(b, wcsph_forces, grid.view(), f, p);
    dissolution::excite_from_sums(b, grid, dissolution::views_of(ps), settings, f.excitation_sums);
    const auto fused = ps.download<Real>("excitation");
    const auto sums = ps.download<Real>("excitation_sum");
    double largest = 0, error = 0, left = 0;
    for (std::size_t i = 0; i < n; ++i) {
      left = std::max(left, std::abs(double(sums[i])));
      if (phase[i] != phase::solid) continue;
      largest = std::max(largest, double(own[i]));
      error = std::max(error, std::abs(double(fused[i]) - double(own[i])));
    }
    INFO((listed ? "with the list" : "with the grid")
         << ": largest E_s " << largest << ", largest difference " << error);
    REQUIRE(largest > 0.1);  // the spin and the cloud excite the block
    // Single precision, the same terms summed in another order: 1e-5 of the largest E_s.
    CHECK(error < 1e-5 * largest);
    CHECK(left == 0);  // the sums are cleared for the next step
  }
}

TEST_CASE("at the solid's own scale the exposure rule sees the same layers at any spacing") {
  // With the fluid's h the second layer of a finer solid lies deeper inside the kernel's
  // reach of the surface, and its phi_s falls towards the outermost layer's: which layers
  // a threshold exposes depends on the sampling (the sphere pour's knife edge). With
  // h_e = 2.6 solid spacings and self-normalised volumes the sums are those of one lattice
  // in units of its spacing: equal at d = 0.5 and 0.25 (rounding), the face below 0.98,
  // the layer under it above 1.
  Backend& b = test::backend();
  const auto coarse = face_and_second_layer(b, 0.5, true),
             fine = face_and_second_layer(b, 0.25, true);
  CHECK(coarse.first > 0.85);  // 0.926 (found, not the -1 of a particle missed)
  CHECK(coarse.first == Approx(fine.first).epsilon(1e-4));
  CHECK(coarse.second == Approx(fine.second).epsilon(1e-4));
  CHECK(coarse.first < 0.98);
  CHECK(coarse.second > 1.0);
  const auto coarse_h = face_and_second_layer(b, 0.5, false),
             fine_h = face_and_second_layer(b, 0.25, false);
  CHECK(fine_h.second > 0.85);
  CHECK(coarse_h.second - fine_h.second > 0.1);  // 1.054 and 0.927 with the fluid's h
}

namespace {
/// A fixed cube of 6 cm (5 mm grid) under a block of water at 1 cm that starts to fall onto
/// it, three steps with Eq. 2 summed by `pass` (no particle can reach E0): the solid's E_s
/// (0 for the other particles).
std::vector<Real> excitation_of_a_submerged_cube(const std::string& pass) {
  TimeSettings t;
  t.end_time = 1;
  t.max_steps = 3;
  Simulation sim(test::backend(), t);
  sim.add_plugin("wcsph", test::create_plugin(PluginKind::fluid, "wcsph",
                                              {{"spacing", "0.01"},
                                               {"block_min", "[0.02, 0.02, 0.02]"},
                                               {"block_max", "[0.18, 0.2, 0.18]"}}));
  sim.add_plugin("akinci2012",
                 test::create_plugin(PluginKind::boundary, "akinci2012",
                                     {{"box_min", "[0, 0, 0]"}, {"box_max", "[0.2, 0.3, 0.2]"}}));
  solids::SolidSpec cube = test::grid_solid("cube", test::cube_at({0.1, 0.08, 0.1}, 0.06), 0.005);
  cube.density = 1200;
  sim.add_plugin("solids",
                 std::make_unique<solids::Solids>(std::vector<solids::SolidSpec>{std::move(cube)}));
  sim.add_plugin("dissolution", test::create_plugin(PluginKind::phenomenon, "dissolution",
                                                    {{"specific_activation_energy", "1e12"},
                                                     {"excitation_pass", pass},
                                                     {"log", ""}}));
  sim.run();
  auto e = sim.particles().download<Real>("excitation");
  const auto phase = sim.particles().download<std::int32_t>("phase");
  for (std::size_t i = 0; i < e.size(); ++i)
    if (phase[i] != phase::solid) e[i] = 0;
  return e;
}
}  // namespace

TEST_CASE("excitation_pass: both passes excite a submerged solid, the own pass reproducibly") {
  // Through the plugin in a run: with `fluid` the sums come from wcsph's force pass
  // (sph::ExcitationRequest), with `own` from the dissolution's pass after the integration.
  // The fluid falls from rest, so after three steps the force pass has seen its velocities
  // after 0, 1 and 2 steps and the own pass after 1, 2 and 3: E_s grows as v^2, and the own
  // pass finds about (1 + 4 + 9) / (0 + 1 + 4) = 2.8 times as much.
  const auto own = excitation_of_a_submerged_cube("own");
  const auto fluid = excitation_of_a_submerged_cube("fluid");
  REQUIRE(own.size() == fluid.size());
  double sum_own = 0, sum_fluid = 0;
  for (std::size_t i = 0; i < own.size(); ++i) {
    sum_own += double(own[i]);
    sum_fluid += double(fluid[i]);
  }
  INFO("sum of E_s: own pass " << sum_own << " J, force pass " << sum_fluid << " J");
  REQUIRE(sum_fluid > 0);
  CHECK(sum_own / sum_fluid > 2.0);
  CHECK(sum_own / sum_fluid < 3.5);
  // On OpenMP the own pass gives the same bits every run (CUDA's grid orders a cell's
  // particles by atomics, so its sums round differently from run to run).
  if (test::backend().kind() == BackendKind::openmp)
    CHECK(excitation_of_a_submerged_cube("own") == own);
}
