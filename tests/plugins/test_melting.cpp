// Melting, paper Eq. 6 as a rate (plugins/melting): the heat a solid particle gathers from
// a few heater particles against hand-computed sums, with a constant pan and a pan whose
// temperature varies across it; the temperature table and its bad input (the plugin's bad
// input, with file and line: tests/scenes/bad/melting_*.yaml).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "backend_fixture.hpp"
#include "heater_temperature.hpp"
#include "melting_kernels.hpp"
#include "melting_step.hpp"
#include "solvo/buffer.hpp"
#include "solvo/error.hpp"
#include "solvo/particle_set.hpp"
#include "solvo/phase.hpp"

using namespace solvo;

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
