// The sampling metrics on point sets whose figures are known: a face-centred cubic lattice
// (rho = 1, q6-bar = 0.575, uniform density) and uniform random points.
#include <catch2/catch.hpp>

#include "solvo/geometry/random.hpp"
#include "solvo/geometry/sampling_metrics.hpp"
#include "solvo/geometry/shape.hpp"

using namespace solvo;
using namespace solvo::geometry;

namespace {

/// FCC points of cube edge `a` filling [0, n a)^3 (4 per unit cell), centred on the origin.
std::vector<Vec3> fcc(int n, double a) {
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::vector<Vec3> x;
  const double shift = 0.5 * n * a - 0.25 * a;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& b : basis)
          x.push_back({Real((i + b[0]) * a - shift), Real((j + b[1]) * a - shift),
                       Real((k + b[2]) * a - shift)});
  return x;
}

}  // namespace

TEST_CASE("metrics of a face-centred cubic lattice") {
  const int n = 14;
  const double a = 0.01;
  const auto x = fcc(n, a);
  const double side = n * a;
  auto box = make_box({side, side, side});
  const SdfGrid sdf = SdfGrid::evaluate(*box, a / 4, a);
  const SamplingMetrics m = measure_sampling(x, sdf, side * side * side);
  CHECK(m.count == 4 * n * n * n);
  CHECK(m.rho_avg == Approx(1).epsilon(1e-4));  // d_fcc is the FCC neighbour distance
  CHECK(m.rho_min == Approx(1).epsilon(1e-4));
  CHECK(m.q6 == Approx(0.575).margin(0.005));  // Lechner & Dellago's FCC value
  CHECK(m.density_std < 1e-4);                 // every interior point sees the same
  CHECK(m.interior_count > 0);
  // The first shell of g(r) sits at the neighbour distance a / sqrt(2).
  std::size_t peak = 0;
  for (std::size_t b = 0; b < m.rdf.size(); ++b)
    if (m.rdf[b] > m.rdf[peak]) peak = b;
  CHECK((peak + 0.5) * m.rdf_dr * m.spacing ==
        Approx(a / std::sqrt(2.0)).margin(m.rdf_dr * m.spacing));
}

TEST_CASE("metrics of uniform random points") {
  auto box = make_box({0.2, 0.2, 0.2});
  const SdfGrid sdf = SdfGrid::evaluate(*box, 0.005, 0.02);
  Random rng(3);
  std::vector<Vec3> x(20000);
  for (auto& p : x)
    p = {Real(0.2 * rng.uniform() - 0.1), Real(0.2 * rng.uniform() - 0.1),
         Real(0.2 * rng.uniform() - 0.1)};
  const SamplingMetrics m = measure_sampling(x, sdf, 0.008);
  // Poisson process: mean nearest-neighbour distance Gamma(4/3) (3 / 4 pi n)^(1/3) = 0.554
  // n^(-1/3), i.e. 0.554 / 2^(1/6) = 0.494 in FCC units.
  CHECK(m.rho_avg == Approx(0.494).epsilon(0.02));
  CHECK(m.rho_min < 0.1);
  CHECK(m.q6 > 0.05);
  CHECK(m.q6 < 0.25);
  CHECK(m.density_std > 0.1);
  // g(r) of an ideal gas is 1 beyond the first bins.
  CHECK(m.rdf[40] == Approx(1).margin(0.1));
}
