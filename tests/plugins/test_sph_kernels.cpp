// SPH kernels: normalisation and gradients against their definitions.
#include <catch2/catch.hpp>
#include <cmath>

#include "solvo/sph/kernels.hpp"
#include "solvo/sph/settings.hpp"

using namespace solvo;

namespace {
/// 4 pi int_0^h f(r) r^2 dr by the midpoint rule (f smooth: 1e-6 accuracy at 20000 points).
template <class F>
double radial_integral(F f, double h) {
  const int n = 20000;
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * h / n;
    sum += f(r) * r * r;
  }
  return 4 * M_PI * sum * h / n;
}
}  // namespace

TEST_CASE("poly6 and the cubic spline integrate to one", "[sph]") {
  for (double h : {0.02, 0.1, 1.0}) {
    const sph::Poly6 poly6{Real(h)};
    const sph::CubicSpline cubic{Real(h)};
    // float kernels: relative 1e-5 is several ulps of the summed values
    REQUIRE(radial_integral([&](double r) { return double(poly6.W(Real(r * r))); }, h) ==
            Approx(1.0).epsilon(1e-5));
    REQUIRE(radial_integral([&](double r) { return double(cubic.W(Real(r * r))); }, h) ==
            Approx(1.0).epsilon(1e-5));
    REQUIRE(poly6.W(poly6.h2) == 0);
    REQUIRE(cubic.W(Real(h * h * 1.0001)) == 0);
    REQUIRE(poly6.W(Real(h * h * 1.0001)) == 0);
  }
}

TEST_CASE("gradients are the derivatives of their kernels", "[sph]") {
  const double h = 0.1;
  const sph::CubicSpline cubic{Real(h)};
  const sph::SpikyGradient spiky{Real(h)};
  for (double r : {0.01, 0.03, 0.05, 0.07, 0.09}) {
    const Vec3 x{Real(r * 0.6), Real(r * 0.8), 0};  // |x| = r
    // cubic spline: grad W = dW/dr x / r, dW/dr by central differences
    const double e = 1e-4;
    const double dWdr =
        (double(cubic.W(Real((r + e) * (r + e)))) - double(cubic.W(Real((r - e) * (r - e))))) /
        (2 * e);
    const Vec3 g = cubic.grad(x, Real(r));
    REQUIRE(double(g.x) == Approx(dWdr * 0.6).epsilon(1e-2));
    REQUIRE(double(g.y) == Approx(dWdr * 0.8).epsilon(1e-2));
    // spiky: W = 15 / (pi h^6) (h - r)^3, so dW/dr = -45 / (pi h^6) (h - r)^2
    const double spiky_dWdr = -45 / (M_PI * std::pow(h, 6)) * (h - r) * (h - r);
    REQUIRE(double(spiky.grad(x, Real(r)).y) == Approx(spiky_dWdr * 0.8).epsilon(1e-5));
  }
  REQUIRE(norm(spiky.grad({0, 0, 0}, 0)) == 0);  // no self force
  const sph::ViscosityLaplacian lap{Real(h)};
  REQUIRE(double(lap.laplacian(0)) == Approx(45 / (M_PI * std::pow(h, 5))).epsilon(1e-5));
  REQUIRE(lap.laplacian(Real(h)) == 0);
}

TEST_CASE("wall pressure models: p_b of a boundary neighbour", "[sph]") {
  // Fluid particle i at p_i = 2000 Pa, rho_i = 1010 kg/m^3; rho0 = 1000; g = -9.81 y.
  sph::WallPressureModel m;
  m.rest_density = 1000;
  m.gravity = {0, Real(-9.81), 0};
  const Real p = 2000, rho = 1010, inv = Real(1e-6);  // 1 / rho0^2
  const Vec3 below{0, Real(0.01), 0};                 // x_i - x_b: the wall 1 cm below i
  const Vec3 beside{Real(0.01), 0, 0};
  m.mode = sph::WallPressure::akinci2012;  // eq. 10 as printed: no p_b
  REQUIRE(m.at(p, rho).term(below) == 0);
  m.mode = sph::WallPressure::mirrored;
  REQUIRE(double(m.at(p, rho).term(below)) == Approx(double(p * inv)).epsilon(1e-6));
  m.mode = sph::WallPressure::hydrostatic;
  // Below: the weight of 1 cm of fluid at rho_i added, 2000 + 1010 * 9.81 * 0.01 = 2099.081.
  REQUIRE(double(m.at(p, rho).term(below)) == Approx(2099.081e-6).epsilon(1e-5));
  // Beside: as mirrored; above, 1 m up: clamped at zero, as the fluid's own pressure is.
  REQUIRE(double(m.at(p, rho).term(beside)) == Approx(double(p * inv)).epsilon(1e-6));
  REQUIRE(m.at(p, rho).term(Vec3{0, -1, 0}) == 0);
}
