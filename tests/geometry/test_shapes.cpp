// Analytic shapes against their closed forms, CSG and transforms, the shape catalog, and the
// SDF grid (trilinear lookups, volume, narrow band, cache).
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "solvo/geometry/sdf_grid.hpp"
#include "solvo/geometry/shape.hpp"
#include "solvo/geometry/shape_catalog.hpp"

using namespace solvo;
using namespace solvo::geometry;

namespace {
constexpr double pi = 3.14159265358979323846;

/// The volume of the shape by integrating its SDF grid at `cell`.
double grid_volume(const Shape& s, double cell) {
  return SdfGrid::evaluate(s, cell, 2 * cell).volume();
}
}  // namespace

TEST_CASE("primitives give exact distances at known points") {
  auto sphere = make_sphere(0.5);
  CHECK(sphere->distance({0, 0, 0}) == Approx(-0.5));
  CHECK(sphere->distance({1, 0, 0}) == Approx(0.5));
  auto box = make_box({2, 4, 6});
  CHECK(box->distance({0, 0, 0}) == Approx(-1));  // nearest face x = 1
  CHECK(box->distance({2, 0, 0}) == Approx(1));
  CHECK(box->distance({2, 3, 0}) == Approx(std::sqrt(2.0)));  // off an edge
  auto cyl = make_cylinder(1, 2);
  CHECK(cyl->distance({0, 0, 0}) == Approx(-1));
  CHECK(cyl->distance({0, 3, 0}) == Approx(2));
  CHECK(cyl->distance({3, 0, 0}) == Approx(2));
  auto capsule = make_capsule(0.5, 2);
  CHECK(capsule->distance({0, 2, 0}) == Approx(0.5));
  CHECK(capsule->distance({1, 0.3, 0}) == Approx(0.5));
  auto torus = make_torus(1, 0.25);
  CHECK(torus->distance({1, 0, 0}) == Approx(-0.25));
  CHECK(torus->distance({0, 0, 0}) == Approx(0.75));
  auto pill = make_pill(1, 0.5, 0.1);
  CHECK(pill->distance({0, 0.25, 0}) == Approx(0).margin(1e-12));  // the flat face
  CHECK(pill->distance({1, 0, 0}) == Approx(0).margin(1e-12));     // the side
  // The rounded rim: 45 degrees out from the rim centre (0.9, 0.15).
  CHECK(pill->distance({0.9 + 0.1 / std::sqrt(2.0), 0.15 + 0.1 / std::sqrt(2.0), 0}) ==
        Approx(0).margin(1e-12));
}

TEST_CASE("closed-form volumes agree with the integrated SDF") {
  // The grid integral is second order: 0.5 % at these cells.
  const double cell = 0.01;
  for (const auto& s :
       {make_sphere(0.3), make_box({0.4, 0.3, 0.2}), make_rounded_box({0.4, 0.3, 0.2}, 0.05),
        make_cylinder(0.2, 0.3), make_pill(0.2, 0.12, 0.04), make_capsule(0.1, 0.3),
        make_torus(0.25, 0.08)}) {
    INFO(s->key());
    CHECK(grid_volume(*s, cell) == Approx(*s->volume()).epsilon(0.005));
  }
  CHECK(*make_sphere(1)->volume() == Approx(4.0 / 3.0 * pi));
  CHECK(*make_torus(1, 0.5)->volume() == Approx(2 * pi * pi * 0.25));
}

TEST_CASE("union, difference, intersection and transforms") {
  auto a = make_sphere(0.5);
  auto moved = make_transformed(a, {{1, 0, 0}, Mat3d::identity(), 1});
  auto both = make_union({a, moved});
  CHECK(both->distance({1, 0, 0}) == Approx(-0.5));
  CHECK(both->distance({0.6, 0, 0}) == Approx(-0.1));  // inside the second only
  auto hollow = make_difference(make_sphere(1), {make_sphere(0.5)});
  CHECK(hollow->distance({0, 0, 0}) == Approx(0.5));  // in the hole
  CHECK(hollow->distance({0.75, 0, 0}) == Approx(-0.25));
  CHECK(grid_volume(*hollow, 0.02) == Approx(4.0 / 3.0 * pi * (1 - 0.125)).epsilon(0.01));
  // A half ball: the unit ball cut by the half-space x > 0 (a box reaching past it).
  auto half = make_intersection(
      {make_sphere(1), make_transformed(make_box({2, 4, 4}), {{1, 0, 0}, Mat3d::identity(), 1})});
  CHECK(half->distance({0.5, 0, 0}) == Approx(-0.5));
  CHECK(half->distance({-0.5, 0, 0}) == Approx(0.5));
  CHECK(half->bounds().lo.x == Approx(0));
  CHECK(grid_volume(*half, 0.02) == Approx(2.0 / 3.0 * pi).epsilon(0.01));

  Transform t;
  t.translation = {1, 2, 3};
  t.rotation = Transform::rotation_from_degrees({0, 0, 90});  // x -> y
  t.scale = 2;
  auto box = make_transformed(make_box({1, 0.2, 0.2}), t);  // long along x, then along y
  CHECK(box->distance({1, 2, 3}) == Approx(-0.2));
  CHECK(box->distance({1, 2 + 0.9, 3}) == Approx(-0.1));
  CHECK(box->distance({1 + 0.5, 2, 3}) == Approx(0.3));
  CHECK(*box->volume() == Approx(8 * 0.04));
  const Aabb b = box->bounds();
  CHECK(b.lo.y == Approx(1));
  CHECK(b.hi.y == Approx(3));
}

TEST_CASE("distance_along equals point-wise distances through transforms and CSG") {
  Transform t;
  t.translation = {0.1, -0.2, 0.3};
  t.rotation = Transform::rotation_from_degrees({10, 20, 30});
  t.scale = 1.5;
  auto s = make_difference(make_transformed(make_torus(0.4, 0.1), t), {make_sphere(0.2)});
  double row[17];
  s->distance_along({-1, 0.1, 0.05}, {0.125, 0.01, 0}, 17, row);
  for (int i = 0; i < 17; ++i)
    CHECK(row[i] == Approx(s->distance({-1 + 0.125 * i, 0.1 + 0.01 * i, 0.05})));
}

TEST_CASE("the catalog builds shapes from declared parameters") {
  const ShapeType* t = find_shape_type("pill");
  REQUIRE(t);
  Diagnostics errors;
  Parameters p = Parameters::bind(
      "shape", t->schema,
      MapSource(
          {{"radius", "0.01"}, {"height", "0.004"}, {"rim", "0.001"}, {"translate", "[1, 0, 0]"}}),
      errors);
  REQUIRE(errors.empty());
  std::vector<std::string> notes;
  auto s = make_shape(*t, p, {}, notes);
  CHECK(s->distance({1, 0, 0}) == Approx(-0.002));
  CHECK(find_shape_type("sphere"));
  CHECK_FALSE(find_shape_type("sphear"));
  // Impossible parameters are errors naming the shape.
  Parameters bad = Parameters::bind(
      "shape", t->schema, MapSource({{"radius", "0.01"}, {"height", "0.004"}, {"rim", "0.003"}}),
      errors);
  REQUIRE(errors.empty());
  CHECK_THROWS_WITH(make_shape(*t, bad, {}, notes), Catch::Contains("pill: rim"));
}

TEST_CASE("the SDF grid interpolates the shape and bounds it outside the grid") {
  auto s = make_sphere(0.5);
  const SdfGrid g = SdfGrid::evaluate(*s, 0.02, 0.1);
  CHECK(g.nodes(0) % 2 == 1);
  for (Vec3d p : {Vec3d{0.1, 0.2, -0.3}, Vec3d{0.49, 0, 0}, Vec3d{0.3, -0.3, 0.3}}) {
    // Trilinear interpolation of a distance field: error below cell^2 / (2 R) here.
    CHECK(g.distance(p) == Approx(s->distance(p)).margin(0.02 * 0.02 / 0.4 + 1e-6));
  }
  // Far from the surface the coarse narrow-band values stand: within a coarse diagonal.
  CHECK(g.distance({0, 0, 0}) == Approx(-0.5).margin(2 * std::sqrt(3.0) * 0.02));
  // Outside the grid: never less than the true distance.
  CHECK(g.distance({3, 0, 0}) >= 2.5 - 1e-6);
  CHECK(g.distance({3, 0, 0}) == Approx(2.5).margin(0.05));
  // The gradient is the outward normal.
  const SdfView v = g.host_view();
  const Vec3 n = v.gradient({0.5f, 0, 0});
  CHECK(n.x == Approx(1).margin(0.02));
  CHECK(std::fabs(n.y) < 0.02);
  CHECK(g.min_value() == Approx(-0.5).margin(0.05));
}

TEST_CASE("SDF grids are cached for meshes only, keyed by shape and grid") {
  const std::string dir = (std::filesystem::temp_directory_path() / "solvo-test-cache").string();
  std::filesystem::remove_all(dir);
  const Cache cache(dir);
  bool hit = true;
  SdfGrid::cached(*make_sphere(0.5), 0.05, 0.1, cache, &hit);
  CHECK_FALSE(hit);
  CHECK_FALSE(std::filesystem::exists(dir + "/sdf"));  // analytic: nothing cached
  std::filesystem::remove_all(dir);
}
