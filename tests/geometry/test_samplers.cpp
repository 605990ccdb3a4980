// The four samplers on every backend: counts, containment, determinism, their defining
// properties, the sph sampler's quality goals inside the bunny, and volume mass (Eq. 4).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>

#include "backend_fixture.hpp"
#include "plugin_fixture.hpp"
#include "solvo/geometry/mesh.hpp"
#include "solvo/geometry/sampling_metrics.hpp"
#include "solvo/geometry/solid_sampling.hpp"

using namespace solvo;
using namespace solvo::geometry;

namespace {

std::unique_ptr<Sampler> sampler(const std::string& name,
                                 const std::map<std::string, std::string>& keys = {}) {
  auto p = test::create_plugin(PluginKind::sampler, name, keys);
  return std::unique_ptr<Sampler>(dynamic_cast<Sampler*>(p.release()));
}

/// A request for `shape` sampled by `s` (no cache); spacing and count left to the caller.
SolidRequest request(const std::string& name, ShapePtr shape, Sampler& s,
                     const std::string& sampler_name = "sph") {
  SolidRequest r;
  r.name = name;
  r.shape = std::move(shape);
  r.sampler = &s;
  r.sampler_name = sampler_name;
  r.use_cache = false;
  return r;
}

SampledSolid sample(ShapePtr shape, Sampler& s, double spacing, std::int64_t count = 0) {
  SolidRequest r = request("test solid", std::move(shape), s, "test");
  r.spacing = spacing;
  r.count = count;
  return sample_solid(r, test::backend(), Cache("/nonexistent/solvo-test-cache"));
}

double min_distance(const std::vector<Vec3>& x) {
  double best = 1e300;  // brute force: the oracle
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      best = std::min(best, double(norm2(x[i] - x[j])));
  return std::sqrt(best);
}

void expect_inside(const SampledSolid& s, const Shape& shape, double depth = 0) {
  std::size_t outside = 0;
  for (const Vec3& p : s.positions) outside += shape.distance({p.x, p.y, p.z}) > -depth + 1e-6;
  CHECK(outside == 0);
}

}  // namespace

TEST_CASE("grid samples the lattice points inside the shape") {
  auto sphere = make_sphere(0.05);
  auto g = sampler("grid");
  const SampledSolid s = sample(sphere, *g, 0.005);
  // Lattice points in a ball: V / h^3 = 4189, within the lattice-point error.
  CHECK(double(s.count) == Approx(*sphere->volume() / 1.25e-7).epsilon(0.02));
  CHECK(min_distance(s.positions) == Approx(0.005).epsilon(1e-4));
  expect_inside(s, *sphere);
}

TEST_CASE("random samples are seeded, exact in number and inside") {
  auto box = make_rounded_box({0.1, 0.06, 0.04}, 0.01);
  auto a = sampler("random", {{"seed", "5"}});
  auto b = sampler("random", {{"seed", "6"}});
  const SampledSolid s1 = sample(box, *a, 0, 3000), s2 = sample(box, *a, 0, 3000),
                     s3 = sample(box, *b, 0, 3000);
  CHECK(s1.count == 3000);
  CHECK(s1.positions.front().x == s2.positions.front().x);
  CHECK(s1.positions.back().z == s2.positions.back().z);
  CHECK(s1.positions.front().x != s3.positions.front().x);
  expect_inside(s1, *box);
}

TEST_CASE("poisson keeps its disk radius and fills the shape") {
  auto torus = make_torus(0.05, 0.02);
  auto fixed = sampler("poisson", {{"radius_factor", "0.8"}});
  const SampledSolid s = sample(torus, *fixed, 0.004);
  CHECK(min_distance(s.positions) >= 0.8 * 0.004 * (1 - 1e-5));
  expect_inside(s, *torus);
  // Calibrated radius: the count lands near V / h^3.
  auto autor = sampler("poisson");
  const SampledSolid c = sample(torus, *autor, 0.004);
  CHECK(double(c.count) == Approx(*torus->volume() / (0.004 * 0.004 * 0.004)).epsilon(0.05));
}

TEST_CASE("samplers refuse impossible requests, naming the solid") {
  auto s = sampler("grid");
  CHECK_THROWS_WITH(sample(make_sphere(0.01), *s, 0.05),
                    Catch::Contains("test solid") && Catch::Contains("larger than the shape"));
  CHECK_THROWS_WITH(sample(make_sphere(0.01), *s, 1e-5),
                    Catch::Contains("too many") || Catch::Contains("cannot be made"));
}

TEST_CASE("volume mass (Eq. 4) is independent of the sampling resolution") {
  // The paper's sphere-pour resolutions (section 4): 8 538 and 22 274 particles.
  auto sphere = make_sphere(0.05);
  auto s = sampler("sph");
  double total[2];
  const std::int64_t counts[2] = {8538, 22274};
  for (int r = 0; r < 2; ++r) {
    SolidRequest q = request("sphere", sphere, *s);
    q.count = counts[r];
    q.density = 1200;
    const SampledSolid solid = sample_solid(q, test::backend(), Cache("/nonexistent"));
    total[r] = 0;
    for (Real m : solid.mass.volume_mass) total[r] += double(m);
    CHECK(solid.mass.particle_mass == Approx(1200 * *sphere->volume() / double(counts[r])));
    CHECK(solid.mass.interior > std::size_t(counts[r] / 5));
    // Interior rho_s is the kernel sum of a blue-noise packing: within a few % of rho.
    CHECK(total[r] == Approx(1200 * *sphere->volume()).epsilon(0.05));
  }
  CHECK(total[1] == Approx(total[0]).epsilon(0.01));
}

TEST_CASE("a refined solid is sampled finer inside its refine shape (Fig. 5)") {
  // A ball of 5 cm, 6 mm spacing below y = 0, 4 mm above (the box covers the upper half).
  auto ball = make_sphere(0.05);
  auto upper = make_transformed(make_box({0.2, 0.1, 0.2}), {{0, 0.05, 0}, Mat3d::identity(), 1});
  auto s = sampler("sph");
  SolidRequest q = request("ball", ball, *s);
  q.spacing = 0.006;
  q.refine = upper;
  q.refine_spacing = 0.004;
  q.density = 1000;
  const SampledSolid solid = sample_solid(q, test::backend(), Cache("/nonexistent"));
  const double half = 0.5 * *ball->volume();
  std::int64_t below = 0, above = 0;
  double m_below = 0, m_above = 0;
  std::int64_t n_below = 0, n_above = 0;
  for (std::size_t i = 0; i < solid.positions.size(); ++i) {
    const Vec3 p = solid.positions[i];
    (p.y > 0 ? above : below) += 1;
    if (solid.mass.surface[i] || std::fabs(p.y) < 0.01f) continue;  // away from the seam
    (p.y > 0 ? m_above : m_below) += double(solid.mass.volume_mass[i]);
    (p.y > 0 ? n_above : n_below) += 1;
  }
  CHECK(double(below) == Approx(half / (0.006 * 0.006 * 0.006)).epsilon(0.03));
  CHECK(double(above) == Approx(half / (0.004 * 0.004 * 0.004)).epsilon(0.03));
  CHECK(solid.count == below + above);
  // One particle mass m_s = rho V / N; Eq. 4's m_vs = (V / N) rho_s with rho_s the local
  // kernel sum, so the finely sampled half has the larger volume mass, by (6/4)^3 = 3.4.
  CHECK(solid.mass.particle_mass == Approx(1000 * *ball->volume() / double(solid.count)));
  CHECK((m_above / double(n_above)) / (m_below / double(n_below)) == Approx(3.375).epsilon(0.1));
}

#ifdef SOLVO_BUNNY_PATH
TEST_CASE("sph sampling of the bunny meets the blue-noise goals") {
  std::vector<std::string> notes;
  // $SOLVO_BUNNY overrides the build tree's copy (on the GPU machine, say).
  const char* path = std::getenv("SOLVO_BUNNY") ? std::getenv("SOLVO_BUNNY") : SOLVO_BUNNY_PATH;
  auto bunny = load_mesh_shape(path, notes);
  auto s = sampler("sph");
  SolidRequest q = request("bunny", bunny, *s);
  q.count = 22000;
  const SampledSolid solid = sample_solid(q, test::backend(), Cache("/nonexistent"));
  const SamplingMetrics m = measure_sampling(solid.positions, solid.sdf, solid.volume);
  INFO("rho_avg " << m.rho_avg << " rho_min " << m.rho_min << " q6 " << m.q6 << " std "
                  << m.density_std);
  CHECK(m.count == 22000);
  CHECK(m.rho_avg >= 0.85);
  CHECK(m.rho_min >= 0.70);
  CHECK(m.q6 <= 0.25);
  CHECK(m.density_std <= 0.01);
  // The outermost particles sit about half a spacing below the surface.
  CHECK(-m.surface_layer_distance == Approx(0.5 * m.spacing).epsilon(0.15));
}
#endif
