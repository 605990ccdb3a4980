// The sph sampler on every backend, with analytic shapes only (so that it also builds on
// the GPU machine's header-only configuration): exact count, determinism, containment,
// blue-noise spacing by brute force, and agreement with the one-thread reference.
#include <catch2/catch.hpp>
#include <cmath>

#include "backend_fixture.hpp"
#include "plugin_fixture.hpp"
#include "solvo/geometry/sampler.hpp"

using namespace solvo;
using namespace solvo::geometry;

namespace {

struct Spacing {
  double rho_min, rho_avg;  ///< nearest-neighbour distances / d_fcc
};

/// Brute-force nearest neighbours: the oracle for small sets.
Spacing spacing_of(const std::vector<Vec3>& x, double volume) {
  const double d_fcc = std::cbrt(std::sqrt(2.0) * volume / double(x.size()));
  double mn = 1e300, sum = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double best = 1e300;
    for (std::size_t j = 0; j < x.size(); ++j)
      if (j != i) best = std::min(best, double(norm2(x[i] - x[j])));
    mn = std::min(mn, std::sqrt(best));
    sum += std::sqrt(best);
  }
  return {mn / d_fcc, sum / double(x.size()) / d_fcc};
}

std::vector<Vec3> sample_sphere(Backend& b, std::int64_t count) {
  auto plugin = test::create_plugin(PluginKind::sampler, "sph", {});
  auto* s = dynamic_cast<Sampler*>(plugin.get());
  REQUIRE(s);
  auto sphere = make_sphere(0.05);
  const double spacing = std::cbrt(*sphere->volume() / double(count));
  const SdfGrid sdf = SdfGrid::evaluate(*sphere, 0.5 * spacing, 3 * spacing);
  SamplingTask task;
  task.backend = &b;
  task.sdf = &sdf;
  task.volume = *sphere->volume();
  task.spacing = spacing;
  task.count = count;
  return s->sample(task);
}

}  // namespace

TEST_CASE("sph samples are exact in number, deterministic on OpenMP and below the surface layer") {
  const std::int64_t n = 3000;
  const auto a = sample_sphere(test::backend(), n), b = sample_sphere(test::backend(), n);
  REQUIRE(std::int64_t(a.size()) == n);
  REQUIRE(b.size() == a.size());
  std::size_t same = 0, outside = 0;
  const double spacing = std::cbrt(4.0 / 3.0 * 3.14159265358979 * 1.25e-4 / double(n));
  for (std::size_t i = 0; i < a.size(); ++i) {
    same += a[i].x == b[i].x && a[i].y == b[i].y && a[i].z == b[i].z;
    // Half a spacing deep, less what the last half-step projection leaves (a quarter).
    outside += norm(a[i]) > 0.05 - 0.25 * spacing;
  }
  // On OpenMP the grid's order, and so every sum, is the same each run: the samples are
  // identical. CUDA's counting sort orders a cell's particles by atomics (design.md), so
  // the sums' rounding differs from run to run and the paths part: there the two runs are
  // alike in distribution (checked against the reference in the next test case).
  if (test::backend().kind() == BackendKind::openmp) CHECK(same == a.size());
  CHECK(outside == 0);
}

TEST_CASE("sph samples are blue noise and agree with the reference backend") {
  const std::int64_t n = 3000;
  const double volume = 4.0 / 3.0 * 3.14159265358979 * 1.25e-4;
  const Spacing s = spacing_of(sample_sphere(test::backend(), n), volume);
  INFO("rho_min " << s.rho_min << " rho_avg " << s.rho_avg);
  CHECK(s.rho_avg >= 0.85);
  CHECK(s.rho_min >= 0.65);  // a small sphere is mostly surface layer: a looser floor
  // Another backend sums in another order, so its particles take other paths; the
  // distribution's figures must agree with the one-thread reference (the blue-noise floors
  // above are the independent check, on the reference too).
  if (test::backend_is_reference()) {
    WARN("the backend is the one-thread reference: no cross-backend comparison");
    return;
  }
  const Spacing r = spacing_of(sample_sphere(test::reference(), n), volume);
  // rho_avg is a mean over 3000 particles: 1 % holds for any path; rho_min is the worst
  // particle's, which moves with the paths by up to about a tenth of the spacing.
  CHECK(s.rho_avg == Approx(r.rho_avg).epsilon(0.01));
  CHECK(s.rho_min == Approx(r.rho_min).margin(0.08));
}
