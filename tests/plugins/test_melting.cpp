// Melting, paper Eq. 6 as a rate (plugins/melting): the heat a solid particle gathers from
// a few heater particles against hand-computed sums, with a constant pan and a pan whose
// temperature varies across it; the temperature table and its bad input (the plugin's bad
// input, with file and line: tests/scenes/bad/melting_*.yaml); heat_model conduction against
// analytic solutions, with Dirichlet and with fixed-flux heaters.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "backend_fixture.hpp"
#include "heater_temperature.hpp"
#include "melting_kernels.hpp"
#include "melting_step.hpp"
#include "solvo/buffer.hpp"
#include "solvo/error.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/particle_set.hpp"
#include "solvo/phase.hpp"

using namespace solvo;

namespace {
/// With SOLVO_TEST_CSV_DIR set, a validation case writes its curves there as NAME.csv for
/// the docs' plots (scripts/melting-plots.py); otherwise nothing.
void write_csv(const std::string& name, const std::string& header,
               const std::vector<std::vector<double>>& rows) {
  const char* dir = std::getenv("SOLVO_TEST_CSV_DIR");
  if (!dir || !*dir) return;
  std::ofstream out(std::string(dir) + "/" + name + ".csv");
  out.precision(9);
  out << header << "\n";
  for (const auto& r : rows) {
    for (std::size_t k = 0; k < r.size(); ++k) out << (k ? "," : "") << r[k];
    out << "\n";
  }
}
}  // namespace

namespace {

constexpr double pi = 3.14159265358979323846;
double poly6(double r2, double h) {
  return r2 >= h * h ? 0 : 315 / (64 * pi * std::pow(h, 9)) * std::pow(h * h - r2, 3);
}

/// s at the origin (solid, m_vs = 2); heaters h1 at (0.5, 0, 0), h2 at (0, -0.3, 0), h3 at
/// (0, 0, 1.5) beyond the support h = 1; a fluid particle f at (0, 0.2, 0) and a wall w (not
/// a heater) at (-0.2, 0, 0), which must add nothing.
struct Scene {
  ParticleSet ps;
  explicit Scene(Backend& b) : ps(b) {
    ps.append(6);
    ps.upload(
        "position",
        std::vector<Vec3>{
            {0, 0, 0}, {0.5f, 0, 0}, {0, -0.3f, 0}, {0, 0, 1.5f}, {0, 0.2f, 0}, {-0.2f, 0, 0}});
    ps.upload("phase", std::vector<std::int32_t>{phase::solid, phase::boundary, phase::boundary,
                                                 phase::boundary, phase::fluid, phase::boundary});
    ps.add_field<std::int32_t>("heater", "", false);
    for (const char* f : {"volume_mass", "temperature", "heat_energy"})
      ps.add_field<Real>(f, "", false);
    ps.upload("heater", std::vector<std::int32_t>{0, 1, 1, 1, 0, 0});
    ps.upload("volume_mass", std::vector<Real>{2, 0, 0, 0, 0, 0});
    ps.upload("heat_energy", std::vector<Real>(6, 0));
  }
  melting::Views views() {
    return {ps.field<Vec3>("position").data,
            ps.field<std::int32_t>("phase").data,
            ps.field<std::int32_t>("heater").data,
            ps.field<Real>("volume_mass").data,
            ps.field<Real>("temperature").data,
            ps.field<Real>("heat_energy").data,
            ps.size()};
  }
  /// One step of Eq. 6; returns E_s of the solid particle.
  double heat(Backend& b, melting::HeaterField f, melting::Settings s, double dt) {
    NeighbourGrid grid(b, {-2, -2, -2}, {2, 2, 2}, 1);
    grid.build(ps);
    Buffer<std::uint8_t> cells;
    melting::heat(b, grid, views(), f, s, Real(dt), cells);
    const auto phase = ps.download<std::int32_t>("phase");
    const auto e = ps.download<Real>("heat_energy");
    for (std::size_t i = 0; i < e.size(); ++i)
      if (phase[i] == phase::solid) return double(e[i]);
    return -1;
  }
  std::vector<double> heater_temperatures() {
    // in the order of the heaters' positions above (the grid sorted the set)
    const auto x = ps.download<Vec3>("position");
    const auto t = ps.download<Real>("temperature");
    const auto heater = ps.download<std::int32_t>("heater");
    std::vector<double> out(3, -1);
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!heater[i]) continue;
      const int k = x[i].x > 0.4f ? 0 : x[i].y < -0.2f ? 1 : 2;
      out[std::size_t(k)] = double(t[i]);
    }
    return out;
  }
};

}  // namespace

TEST_CASE("Eq. 6: a solid particle gathers dt c m_vs sum_h V_h theta_h W from heaters within h") {
  Backend& b = test::backend();
  const double h = 1, c = 0.5, vh = 0.1, dt = 0.01, m_vs = 2;
  const melting::Settings s{Real(h), Real(vh), Real(c)};
  {
    // A constant pan at 80 K: h1 (r^2 = 0.25) and h2 (r^2 = 0.09) count, h3 is beyond h.
    Scene sc(b);
    const melting::HeaterField f{80, {0, 0, 0}, {0, 0, 0}};
    const double expected = dt * c * m_vs * vh * (80 * poly6(0.25, h) + 80 * poly6(0.09, h));
    CHECK(sc.heat(b, f, s, dt) == Approx(expected).epsilon(1e-5));
    // E_s accumulates: a second step of twice the length adds twice as much.
    CHECK(sc.heat(b, f, s, 2 * dt) == Approx(3 * expected).epsilon(1e-5));
  }
  {
    // A pan hotter towards +x: theta = 50 + 40 x around the centre (0, 0, 0), so
    // theta(h1) = 70, theta(h2) = 50, theta(h3) = 50.
    Scene sc(b);
    const melting::HeaterField f{50, {40, 0, 0}, {0, 0, 0}};
    const double expected = dt * c * m_vs * vh * (70 * poly6(0.25, h) + 50 * poly6(0.09, h));
    CHECK(sc.heat(b, f, s, dt) == Approx(expected).epsilon(1e-5));
    const auto t = sc.heater_temperatures();
    CHECK(t[0] == Approx(70).epsilon(1e-6));
    CHECK(t[1] == Approx(50).epsilon(1e-6));
    CHECK(t[2] == Approx(50).epsilon(1e-6));
  }
  {
    // A cold pan (theta = 0) adds nothing; neither do the fluid and the wall that is not a
    // heater, however close.
    Scene sc(b);
    CHECK(sc.heat(b, {0, {0, 0, 0}, {0, 0, 0}}, s, dt) == 0);
  }
}

TEST_CASE("Eq. 6 with a heater at the solid particle's own place counts W(0)") {
  Backend& b = test::backend();
  Scene sc(b);
  sc.ps.upload("position", std::vector<Vec3>{{0, 0, 0}}, 1);  // h1 onto s
  const double expected = 1.0 * 1 * 2 * 1 * (10 * poly6(0, 1) + 10 * poly6(0.09, 1));
  CHECK(sc.heat(b, {10, {0, 0, 0}, {0, 0, 0}}, {1, 1, 1}, 1) == Approx(expected).epsilon(1e-5));
}

TEST_CASE("temperature table: linear between entries, held outside them") {
  const auto t = melting::TemperatureTable::parse("0 20, 2 100, 4 60", "here");
  CHECK(t.at(-1) == 20);
  CHECK(t.at(0) == 20);
  CHECK(t.at(1) == Approx(60));
  CHECK(t.at(2) == Approx(100));
  CHECK(t.at(3.5) == Approx(70));
  CHECK(t.at(10) == 60);
  CHECK(t.min() == 20);
  CHECK(t.max() == 100);
  CHECK(melting::TemperatureTable(35).at(7) == 35);
  CHECK(melting::TemperatureTable::parse("1.5 30", "here").at(0) == 30);
}

TEST_CASE("temperature table: bad tables are errors naming the entry and the place") {
  using Catch::Contains;
  CHECK_THROWS_WITH(
      melting::TemperatureTable::parse("0 20, 2 100, 2 60", "scene.yaml:9:5"),
      Contains("entry 2 '2 60'") && Contains("increase strictly") && Contains("scene.yaml:9:5"));
  CHECK_THROWS_WITH(melting::TemperatureTable::parse("0 20, -1 100", "x"),
                    Contains("entry 1") && Contains("increase strictly"));
  CHECK_THROWS_WITH(melting::TemperatureTable::parse("0 20, 1 -5", "x"),
                    Contains("entry 1") && Contains("negative"));
  CHECK_THROWS_WITH(melting::TemperatureTable::parse("0 20, 1", "x"),
                    Contains("entry 1 '1'") && Contains("not a pair"));
  CHECK_THROWS_WITH(melting::TemperatureTable::parse("0 20; 1 30", "x"), Contains("not a pair"));
  CHECK_THROWS_WITH(melting::TemperatureTable::parse("0 nan", "x"), Contains("not a pair"));
  CHECK_THROWS_WITH(melting::TemperatureTable::parse("0 20,", "x"), Contains("entry 1 ''"));
}

// ---------------------------------------------------------------------------------------
// heat_model conduction (Cleary & Monaghan 1999) on static particle lattices.

namespace {

/// A lattice of spacing d, h = 2 d, for the heat equation: per particle its material, e and
/// T. A 1D problem along x is laterally uniform: the lattice is three particles wide in y
/// and z (h reaches only the next lateral neighbours), and after every step the outer rows
/// take the values of the middle one, as the neighbours of an infinitely wide slab would.
struct Material {
  double rho, c, k, tm, latent, t0;
};
struct HeatLattice {
  ParticleSet ps;
  double d;
  std::vector<int> ix;  ///< x index of each particle, in the set's order after the grid build
  std::vector<bool> centre;
  std::unique_ptr<NeighbourGrid> grid;
  melting::ConductionSettings settings;
  bool lateral_sync;

  /// Particles at x = (i + 1/2) d for i in [i0, i1), heaters where heater(i), of material(i).
  template <class Heater, class Mat>
  HeatLattice(Backend& b, double d_, int i0, int i1, int lateral, Heater heater, Mat material,
              double fluid_c, bool sync)
      : ps(b), d(d_), lateral_sync(sync) {
    std::vector<Vec3> x;
    std::vector<std::int32_t> phase, is_heater;
    std::vector<Real> vol, k, c, tm, latent, e, t, m;
    for (int i = i0; i < i1; ++i)
      for (int j = -lateral; j <= lateral; ++j)
        for (int l = -lateral; l <= lateral; ++l) {
          x.push_back(Vec3{Real((i + 0.5) * d), Real(j * d), Real(l * d)});
          const bool hot = heater(i);
          const Material mat = material(i);
          phase.push_back(hot ? phase::boundary : phase::solid);
          is_heater.push_back(hot ? 1 : 0);
          vol.push_back(Real(d * d * d));
          m.push_back(Real(mat.rho * d * d * d));
          k.push_back(Real(mat.k));
          c.push_back(Real(mat.c));
          tm.push_back(Real(mat.tm));
          latent.push_back(Real(mat.latent));
          t.push_back(Real(mat.t0));
          e.push_back(Real(mat.c * mat.t0));
        }
    const Index n = Index(x.size());
    ps.append(n);
    ps.upload("position", x);
    ps.upload("phase", phase);
    ps.add_field<std::int32_t>("heater", "", false);
    ps.upload("heater", is_heater);
    for (const char* f : {"mass", "density", "solid_mass", "thermal_volume", "conductivity",
                          "heat_capacity", "melting_temperature", "latent_heat", "enthalpy",
                          "temperature", "conduction_rate", "heater_weight"})
      ps.add_field<Real>(f, "", false);
    ps.add_field<std::int32_t>("heater_faces", "", false);
    ps.upload("heater_faces", std::vector<std::int32_t>(x.size(), 0));
    ps.upload("solid_mass", m);
    ps.upload("thermal_volume", vol);
    ps.upload("conductivity", k);
    ps.upload("heat_capacity", c);
    ps.upload("melting_temperature", tm);
    ps.upload("latent_heat", latent);
    ps.upload("enthalpy", e);
    ps.upload("temperature", t);
    const Real h = Real(2 * d);
    settings = {h, Real(0.01) * h * h, 1, Real(fluid_c), 0, 0, Real(d * d)};
    const Real lo = Real((i0 - 1) * d), hi = Real((i1 + 1) * d), w = Real((lateral + 1) * d);
    grid = std::make_unique<NeighbourGrid>(b, Vec3{lo, -w, -w}, Vec3{hi, w, w}, h);
    grid->build(ps);  // sorts the set once; the lattice does not move
    const auto xs = ps.download<Vec3>("position");
    for (const Vec3& p : xs) {
      ix.push_back(int(std::lround(double(p.x) / d - 0.5)));
      centre.push_back(std::abs(double(p.y)) < 0.1 * d && std::abs(double(p.z)) < 0.1 * d);
    }
  }
  melting::ConductionViews views() { return melting::conduction_views(ps); }
  melting::Views heater_views() {
    return {ps.field<Vec3>("position").data,
            ps.field<std::int32_t>("phase").data,
            ps.field<std::int32_t>("heater").data,
            nullptr,
            ps.field<Real>("temperature").data,
            nullptr,
            ps.size()};
  }
  /// Fixed-flux heaters of q W/m^2: every heater particle emits q d^2 through its +x face.
  void flux_heaters(double q) {
    settings.flux = 1;
    settings.heat_flux = Real(q);
    const auto heater = ps.download<std::int32_t>("heater");
    std::vector<std::int32_t> faces(heater.size(), 0);
    for (std::size_t i = 0; i < faces.size(); ++i) faces[i] = heater[i] ? 1 : 0;  // +x
    ps.upload("heater_faces", faces);
  }
  void step(Backend& b, double theta, double dt) {
    melting::conduct(b, *grid, heater_views(), views(), {Real(theta), {0, 0, 0}, {0, 0, 0}},
                     settings, Real(dt));
    if (!lateral_sync) return;
    auto e = ps.download<Real>("enthalpy");
    auto t = ps.download<Real>("temperature");
    std::map<int, std::pair<Real, Real>> mid;
    for (std::size_t i = 0; i < e.size(); ++i)
      if (centre[i]) mid[ix[i]] = {e[i], t[i]};
    for (std::size_t i = 0; i < e.size(); ++i) std::tie(e[i], t[i]) = mid[ix[i]];
    ps.upload("enthalpy", e);
    ps.upload("temperature", t);
  }
  /// (x, value) along the middle row, sorted by x.
  std::vector<std::pair<double, double>> profile(const char* column) {
    const auto v = ps.download<Real>(column);
    std::vector<std::pair<double, double>> out;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (centre[i]) out.emplace_back((ix[i] + 0.5) * d, double(v[i]));
    std::sort(out.begin(), out.end());
    return out;
  }
};

}  // namespace

TEST_CASE("conduction into a semi-infinite slab follows the erf solution within 1 %") {
  // A slab at T0 = 300 K from x = 0, heaters at T1 = 400 K below it (two layers). rho = 1000,
  // c = 1000, k = 1: alpha = 1e-6 m^2/s; d = 1 mm, h = 2 d. At t = 100 s the profile reaches
  // about 3 sqrt(alpha t) = 30 d into the slab of 80 d. The Dirichlet boundary lies on the
  // heater row nearest the slab, x_b = -d / 2, as on a finite-difference grid.
  Backend& b = test::backend();
  const double d = 1e-3, alpha = 1e-6, t_end = 100, dt = 0.1 * d * d / alpha;
  const Material slab{1000, 1000, 1, 1e6, 0, 300};
  HeatLattice lat(
      b, d, -2, 80, 1, [](int i) { return i < 0; },
      [&](int i) { return i < 0 ? Material{1000, 1000, 1, 1e6, 0, 400} : slab; }, 1000, true);
  const int steps = int(std::lround(t_end / dt));
  for (int s = 0; s < steps; ++s) lat.step(b, 400, dt);
  double worst = 0;
  std::vector<std::vector<double>> rows;
  for (const auto& [x, t] : lat.profile("temperature")) {
    if (x < 0) continue;
    const double exact = 400 - 100 * std::erf((x + 0.5 * d) / (2 * std::sqrt(alpha * t_end)));
    worst = std::max(worst, std::abs(t - exact) / 100);
    rows.push_back({x, t, exact});
  }
  write_csv("conduction_erf", "x_m,temperature_K,exact_K", rows);
  INFO("max error relative to the temperature jump: " << worst);
  WARN("erf profile: max error " << worst * 100 << " % of the jump after " << steps << " steps");
  CHECK(worst < 0.01);
}

namespace {
/// The root of lambda exp(lambda^2) erf(lambda) = St / sqrt(pi) (one-phase Stefan problem).
double stefan_lambda(double stefan) {
  double lo = 1e-9, hi = 5;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    (m * std::exp(m * m) * std::erf(m) > stefan / std::sqrt(pi) ? hi : lo) = m;
  }
  return 0.5 * (lo + hi);
}
/// Worst relative error of the melting front against 2 lambda sqrt(alpha t) at six times in
/// [t_end / 2, t_end], on a lattice of n particles per centimetre.
double stefan_front_error(Backend& b, int n) {
  // A solid at its melting temperature T_m = 300 K heated from x_b = -d / 2 at 400 K:
  // rho = 1000, c = 1000 (solid and melt), k = 1, L = 1e5 J/kg: Stefan number
  // c (T1 - T_m) / L = 1, lambda = 0.6201. The front is the melted enthalpy along the row,
  // sum of min(max((e - c T_m) / L, 0), 1) d, from x_b.
  const double length = 0.01, d = length / n, alpha = 1e-6, latent = 1e5;
  const double lambda = stefan_lambda(1000 * 100 / latent);
  const Material ice{1000, 1000, 1, 300, latent, 300};
  HeatLattice lat(
      b, d, -2, n, 1, [](int i) { return i < 0; },
      [&](int i) { return i < 0 ? Material{1000, 1000, 1, 1e6, 0, 400} : ice; }, 1000, true);
  const double t_end = 0.04 * length * length / alpha, dt0 = 0.1 * d * d / alpha;
  double worst = 0, t = 0;
  std::vector<std::vector<double>> rows;
  for (int k = 1; k <= 6; ++k) {
    const double t_k = t_end * (0.5 + 0.1 * (k - 1));
    const int steps = int(std::ceil((t_k - t) / dt0));
    const double dt = (t_k - t) / steps;
    for (int s = 0; s < steps; ++s) lat.step(b, 400, dt);
    t = t_k;
    double front = 0.5 * d;
    for (const auto& [x, e] : lat.profile("enthalpy"))
      if (x > 0) front += std::min(std::max((e - 1000 * 300) / latent, 0.0), 1.0) * d;
    const double exact = 2 * lambda * std::sqrt(alpha * t);
    worst = std::max(worst, std::abs(front - exact) / exact);
    rows.push_back({t, front, exact});
  }
  write_csv("stefan_front_" + std::to_string(n), "t_s,front_m,exact_m", rows);
  return worst;
}
}  // namespace

TEST_CASE("one-phase Stefan problem: the front follows 2 lambda sqrt(alpha t) within 5 %") {
  Backend& b = test::backend();
  const double coarse = stefan_front_error(b, 16), fine = stefan_front_error(b, 32);
  WARN("Stefan front: worst error " << coarse * 100 << " % at 16 particles/cm, " << fine * 100
                                    << " % at 32");
  CHECK(coarse < 0.05);
  CHECK(fine < 0.05);
  CHECK(fine < coarse);
}

TEST_CASE("two materials in contact: the two-slab solution within 2 % (harmonic mean k)") {
  // A (x < 0): rho 1000, c 1000, k 1 at 400 K; B (x > 0): rho 2000, c 500, k 4 at 300 K.
  // The contact temperature is T_i = (b_A T_A + b_B T_B) / (b_A + b_B), b = sqrt(k rho c),
  // and each side an erf profile of its own diffusivity about it.
  Backend& b = test::backend();
  const double d = 1e-3, t_end = 25;
  const Material A{1000, 1000, 1, 1e6, 0, 400}, B{2000, 500, 4, 1e6, 0, 300};
  const double alpha_a = A.k / (A.rho * A.c), alpha_b = B.k / (B.rho * B.c);
  const double dt = 0.1 * d * d / std::max(alpha_a, alpha_b);
  HeatLattice lat(
      b, d, -60, 60, 1, [](int) { return false; }, [&](int i) { return i < 0 ? A : B; }, 1000,
      true);
  const int steps = int(std::lround(t_end / dt));
  for (int s = 0; s < steps; ++s) lat.step(b, 0, dt);
  const double ba = std::sqrt(A.k * A.rho * A.c), bb = std::sqrt(B.k * B.rho * B.c);
  const double ti = (ba * 400 + bb * 300) / (ba + bb);
  double worst = 0;
  for (const auto& [x, t] : lat.profile("temperature")) {
    const double exact = x < 0 ? ti + (400 - ti) * std::erf(-x / (2 * std::sqrt(alpha_a * t_end)))
                               : ti + (300 - ti) * std::erf(x / (2 * std::sqrt(alpha_b * t_end)));
    worst = std::max(worst, std::abs(t - exact) / 100);
  }
  WARN("two slabs: max error " << worst * 100 << " % of the jump, contact at " << ti << " K");
  CHECK(worst < 0.02);
}

TEST_CASE("conduction with adiabatic walls conserves the enthalpy to 1e-6 per 1000 steps") {
  // An 8 x 8 x 8 block, half of material A at 350 K, half of B at 300 K, inside a wall layer
  // (boundary particles that are not heaters take no part: adiabatic). Sum of m e in double.
  Backend& b = test::backend();
  const double d = 1e-3;
  const Material A{1000, 1000, 1, 1e6, 0, 350}, B{500, 2000, 3, 1e6, 0, 300};
  // The block: x in [0, 8), lateral 3.5 either side (8 rows); walls are rows outside.
  HeatLattice lat(
      b, d, -1, 9, 4, [](int) { return false; }, [&](int i) { return i < 4 ? A : B; }, 1000, false);
  {
    // The outer shell: walls (phase boundary, not heaters).
    auto x = lat.ps.download<Vec3>("position");
    auto phase = lat.ps.download<std::int32_t>("phase");
    for (std::size_t i = 0; i < x.size(); ++i)
      if (lat.ix[i] < 0 || lat.ix[i] > 7 || std::abs(x[i].y) > 3.5f * float(d) ||
          std::abs(x[i].z) > 3.5f * float(d))
        phase[i] = phase::boundary;
    lat.ps.upload("phase", phase);
  }
  auto total = [&] {
    const auto e = lat.ps.download<Real>("enthalpy");
    const auto m = lat.ps.download<Real>("solid_mass");
    const auto phase = lat.ps.download<std::int32_t>("phase");
    double h = 0;
    for (std::size_t i = 0; i < e.size(); ++i)
      if (phase[i] == phase::solid) h += double(m[i]) * double(e[i]);
    return h;
  };
  auto spread = [&] {
    const auto t = lat.ps.download<Real>("temperature");
    const auto phase = lat.ps.download<std::int32_t>("phase");
    double lo = 1e30, hi = -1e30;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (phase[i] == phase::solid)
        lo = std::min(lo, double(t[i])), hi = std::max(hi, double(t[i]));
    return hi - lo;
  };
  const double h0 = total();
  const double dt = 0.1 * d * d * std::min(A.rho * A.c / A.k, B.rho * B.c / B.k);
  for (int s = 0; s < 1000; ++s) lat.step(b, 0, dt);
  const double drift = std::abs(total() - h0) / h0;
  WARN("enthalpy drift over 1000 steps: " << drift << " relative; temperature spread " << spread()
                                          << " K (50 K at the start)");
  CHECK(drift < 1e-6);
  CHECK(spread() < 25);  // heat did flow
}

TEST_CASE("fixed-flux heaters emit into the pyramids of their exposed faces") {
  using melting::faces_towards;
  const std::int32_t top = 4, top_and_plus_x = 4 | 1, bottom = 8;  // +y; +y and +x; -y
  CHECK(faces_towards(top, {0, 1, 0}));
  CHECK(faces_towards(top, {0.9f, 1, -0.9f}));    // inside the pyramid
  CHECK(faces_towards(top, {1, 1, 0}));           // on its edge
  CHECK_FALSE(faces_towards(top, {1.1f, 1, 0}));  // beside: the +x face's pyramid
  CHECK_FALSE(faces_towards(top, {0, -1, 0}));    // below
  CHECK_FALSE(faces_towards(top, {0, 0, 0}));
  CHECK(faces_towards(top_and_plus_x, {1.1f, 1, 0}));
  CHECK_FALSE(faces_towards(top_and_plus_x, {-1.1f, 1, 0}));
  // A pan's bottom row emits nothing upwards, however close.
  CHECK_FALSE(faces_towards(bottom, {0.2f, 1, 0}));
  CHECK(faces_towards(bottom, {0.2f, -1, 0}));
  CHECK(faces_towards(16 | 32, {0, 0.5f, -1}));
  CHECK_FALSE(faces_towards(16, {0, 0.5f, -1}));
}

TEST_CASE("a fixed-flux heater: the surface temperature of a semi-infinite slab within 2 %") {
  // The slab of the erf case (rho = 1000, c = 1000, k = 1, alpha = 1e-6 m^2/s, d = 1 mm,
  // h = 2 d) at T0 = 300 K from x = 0, one layer of heaters at x = -d / 2 emitting q = 1e4 W/m^2
  // through their +x face (nothing else conducts there: adiabatic but for the flux). Constant
  // flux into a half-space (Carslaw & Jaeger 1959, 2.9):
  //   T(x, t) = T0 + (2 q / k) sqrt(alpha t / pi) exp(-x^2 / (4 alpha t))
  //                - (q x / k) erfc(x / (2 sqrt(alpha t))),
  //   T(0, t) = T0 + 2 q sqrt(t / pi) / sqrt(k rho c)   (112.8 K above T0 at t = 100 s).
  // The surface temperature from the two rows nearest it, extrapolated linearly to x = 0.
  // Five particles wide: every heater next to the middle row has its full set of receivers.
  Backend& b = test::backend();
  const double d = 1e-3, alpha = 1e-6, k = 1, rho = 1000, c = 1000, q = 1e4, t_end = 100;
  const double dt = 0.1 * d * d / alpha;
  const Material slab{rho, c, k, 1e6, 0, 300};
  HeatLattice lat(
      b, d, -1, 80, 2, [](int i) { return i < 0; }, [&](int) { return slab; }, 1000, true);
  lat.flux_heaters(q);
  const int steps = int(std::lround(t_end / dt));
  for (int s = 0; s < steps; ++s) lat.step(b, 0, dt);
  const auto profile = lat.profile("temperature");
  auto exact = [&](double x) {
    const double s = std::sqrt(alpha * t_end);
    return 300 + 2 * q / k * std::sqrt(alpha * t_end / pi) * std::exp(-x * x / (4 * s * s)) -
           q * x / k * std::erfc(x / (2 * s));
  };
  const double rise = exact(0) - 300;
  REQUIRE(std::abs(rise - 2 * q * std::sqrt(t_end / pi) / std::sqrt(k * rho * c)) < 1e-9 * rise);
  double t1 = 0, t2 = 0, worst = 0;
  for (const auto& [x, t] : profile) {
    if (x < 0) continue;
    if (std::abs(x - 0.5 * d) < 0.1 * d) t1 = t;
    if (std::abs(x - 1.5 * d) < 0.1 * d) t2 = t;
    worst = std::max(worst, std::abs(t - exact(x)) / rise);
  }
  const double surface = 1.5 * t1 - 0.5 * t2;
  const double surface_error = std::abs(surface - exact(0)) / rise;
  WARN("fixed flux: surface " << surface << " K vs " << exact(0) << " K, error "
                              << surface_error * 100 << " % of the rise; profile max error "
                              << worst * 100 << " % after " << steps << " steps");
  CHECK(surface_error < 0.02);
  CHECK(worst < 0.02);
}

TEST_CASE("fixed-flux heaters with adiabatic walls: the enthalpy grows by q A t to 1e-6") {
  // The two-material block of the conservation case inside its wall shell, the shell's face
  // at x = -d / 2 (its 7 x 7 points facing the block) made heaters emitting q = 1.5e4 W/m^2
  // through +x: A = 49 d^2.
  // Over 1000 steps the block gains q A t (about a fifth of its enthalpy); the other walls
  // are adiabatic. Sum of m e in double.
  Backend& b = test::backend();
  const double d = 1e-3, q = 1.5e4;
  const Material A{1000, 1000, 1, 1e6, 0, 350}, B{500, 2000, 3, 1e6, 0, 300};
  HeatLattice lat(
      b, d, -1, 9, 4, [](int) { return false; }, [&](int i) { return i < 4 ? A : B; }, 1000, false);
  int heaters = 0;
  {
    auto x = lat.ps.download<Vec3>("position");
    auto phase = lat.ps.download<std::int32_t>("phase");
    auto heater = lat.ps.download<std::int32_t>("heater");
    for (std::size_t i = 0; i < x.size(); ++i) {
      const bool inside = std::abs(x[i].y) < 3.5f * float(d) && std::abs(x[i].z) < 3.5f * float(d);
      if (lat.ix[i] < 0 || lat.ix[i] > 7 || !inside) phase[i] = phase::boundary;
      if (lat.ix[i] == -1 && inside) heater[i] = 1, ++heaters;
    }
    lat.ps.upload("phase", phase);
    lat.ps.upload("heater", heater);
  }
  REQUIRE(heaters == 49);
  lat.flux_heaters(q);
  auto total = [&] {
    const auto e = lat.ps.download<Real>("enthalpy");
    const auto m = lat.ps.download<Real>("solid_mass");
    const auto phase = lat.ps.download<std::int32_t>("phase");
    double h = 0;
    for (std::size_t i = 0; i < e.size(); ++i)
      if (phase[i] == phase::solid) h += double(m[i]) * double(e[i]);
    return h;
  };
  const double h0 = total();
  const double dt = 0.1 * d * d * std::min(A.rho * A.c / A.k, B.rho * B.c / B.k);
  const int steps = 1000;
  for (int s = 0; s < steps; ++s) lat.step(b, 0, dt);
  const double gain = total() - h0, expected = q * heaters * d * d * steps * dt;
  // The heaters' power in the last step's rates: sum_a m_a de_a/dt (the conduction part
  // cancels pairwise) against q A.
  double power = 0;
  {
    const auto rate = lat.ps.download<Real>("conduction_rate");
    const auto m = lat.ps.download<Real>("solid_mass");
    const auto phase = lat.ps.download<std::int32_t>("phase");
    for (std::size_t i = 0; i < rate.size(); ++i)
      if (phase[i] == phase::solid) power += double(m[i]) * double(rate[i]);
  }
  const double power_error = std::abs(power - q * heaters * d * d) / (q * heaters * d * d);
  // Against the enthalpy, as the conservation case: float e accumulates its rounding over
  // the steps (that case drifts 6e-7 of the enthalpy with no flux at all).
  const double error = std::abs(gain - expected) / (h0 + expected);
  WARN("fixed flux: enthalpy gain " << gain << " J vs q A t = " << expected << " J ("
                                    << expected / h0 * 100 << " % of the start), error " << error
                                    << " of the enthalpy, " << std::abs(gain - expected) / expected
                                    << " of q A t; last step's power off q A by " << power_error);
  CHECK(error < 1e-6);
  CHECK(power_error < 1e-6);
}
