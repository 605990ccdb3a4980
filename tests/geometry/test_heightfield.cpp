// The heightfield shape (terrain): heights from a 16- and an 8-bit grayscale PNG (written here
// with libpng), from .npy arrays (written here with xtensor) and from seeded Perlin noise,
// reproduced at the grid nodes; inside/outside and the conservative distance bound; bad
// files as errors that say what is wrong.
#include <png.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>
#include <xtensor/xarray.hpp>
#include <xtensor/xnpy.hpp>

#include "solvo/geometry/heightfield.hpp"
#include "solvo/geometry/sdf_grid.hpp"
#include "solvo/geometry/shape_catalog.hpp"

using namespace solvo;
using namespace solvo::geometry;

namespace {

namespace fs = std::filesystem;

fs::path temp(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "solvo_test_heightfield";
  fs::create_directories(dir);
  return dir / name;
}

/// Writes `values` (rows x cols, row-major) as a PNG of `depth` bits and colour type `colour`
/// (gray: one channel; RGB: the value in all three).
std::string write_png(const std::string& name, int rows, int cols,
                      const std::vector<unsigned>& values, int depth,
                      int colour = PNG_COLOR_TYPE_GRAY) {
  const std::string path = temp(name).string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  REQUIRE(f);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, png_uint_32(cols), png_uint_32(rows), depth, colour, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const int channels = colour == PNG_COLOR_TYPE_RGB ? 3 : 1, bytes = depth / 8;
  std::vector<png_byte> row(std::size_t(cols * channels * bytes));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c)
      for (int k = 0; k < channels; ++k) {
        const unsigned v = values[std::size_t(r * cols + c)];
        png_byte* at = &row[std::size_t((c * channels + k) * bytes)];
        if (bytes == 2) {
          at[0] = png_byte(v >> 8);
          at[1] = png_byte(v & 0xff);
        } else {
          at[0] = png_byte(v);
        }
      }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
  return path;
}

/// The height of the surface above (x, z): where the distance changes sign along y.
double surface_at(const Shape& s, double x, double z, double lo, double hi) {
  REQUIRE(s.distance({x, lo, z}) < 0);
  REQUIRE(s.distance({x, hi, z}) > 0);
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    (s.distance({x, m, z}) <= 0 ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

/// The node (r, c) of a rows x cols grid over sx x sz centred at the origin.
Vec3d node(int r, int c, int rows, int cols, double sx, double sz) {
  return {-sx / 2 + c * sx / (cols - 1), 0, -sz / 2 + r * sz / (rows - 1)};
}

/// The shape of the catalog's heightfield type with these keys.
ShapePtr catalog_heightfield(std::map<std::string, std::string> keys) {
  const ShapeType* t = find_shape_type("heightfield");
  REQUIRE(t);
  Diagnostics errors;
  const Parameters p = Parameters::bind("shape", t->schema, MapSource(std::move(keys)), errors);
  INFO(errors.str());
  REQUIRE(errors.empty());
  std::vector<std::string> notes;
  return make_shape(*t, p, {}, notes);
}

/// Every point of the ball of radius |d(p)| around p is on p's side: d is a lower bound of
/// the true distance (checked on random points of the ball).
void check_bound(const Shape& s, const Vec3d& p, std::mt19937& rng) {
  const double d = s.distance(p);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    Vec3d q{u(rng), u(rng), u(rng)};
    if (norm(q) > 1) continue;
    const Vec3d x = p + 0.999 * std::fabs(d) * q;
    INFO("p = (" << p.x << ", " << p.y << ", " << p.z << "), d = " << d);
    REQUIRE((s.distance(x) > 0) == (d > 0));
  }
}

}  // namespace

TEST_CASE("heightfield: a 16-bit PNG's heights at the grid nodes, inside and outside",
          "[heightfield]") {
  const int rows = 4, cols = 3;
  const std::vector<unsigned> gray{0,     65535, 30000, 1000,  20000, 40000,
                                   65535, 5,     12345, 50000, 60000, 100};
  const std::string path = write_png("h16.png", rows, cols, gray, 16);
  const double sx = 0.3, sz = 0.6, scale = 0.2, base = -0.05;
  const ShapePtr s = catalog_heightfield({{"file", path},
                                          {"size", "[0.3, 0.6]"},
                                          {"height_scale", "0.2"},
                                          {"base", "-0.05"},
                                          {"translate", "[1, 2, 3]"}});
  const Vec3d t{1, 2, 3};
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const Vec3d n = node(r, c, rows, cols, sx, sz) + t;
      // Nodes on the footprint's rim: a hair inside, where the surface is the node's height
      // to first order.
      const double x = std::clamp(n.x, t.x - sx / 2 + 1e-9, t.x + sx / 2 - 1e-9);
      const double z = std::clamp(n.z, t.z - sz / 2 + 1e-9, t.z + sz / 2 - 1e-9);
      const double h = gray[std::size_t(r * cols + c)] / 65535.0 * scale;
      INFO("node " << r << ", " << c);
      CHECK(surface_at(*s, x, z, t.y + base + 1e-6, t.y + scale + 0.01) - t.y ==
            Approx(h).margin(1e-6));
    }
  // Outside: beside the footprint, under the base, above the highest node.
  CHECK(s->distance(t + Vec3d{0.2, 0.0, 0}) > 0);
  CHECK(s->distance(t + Vec3d{0, 0.0, 0.35}) > 0);
  CHECK(s->distance(t + Vec3d{0, -0.06, 0}) > 0);
  CHECK(s->distance(t + Vec3d{0, 0.21, 0}) > 0);
  // Exact where the nearest boundary is the base or a side.
  CHECK(s->distance(t + Vec3d{0, -0.15, 0}) == Approx(0.1));
  CHECK(s->distance(t + Vec3d{0.25, -0.04, 0}) == Approx(0.1));
  // Inside: just above the base everywhere (every height is >= 0 > base).
  CHECK(s->distance(t + Vec3d{0.1, -0.049, -0.25}) < 0);
  const auto b = s->bounds();
  CHECK(b.lo.y == Approx(t.y + base));
  CHECK(b.hi.y == Approx(t.y + scale));
  // The volume: each bilinear cell's mean height over the base.
  double v = 0;
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c + 1 < cols; ++c) {
      double m = 0;
      for (int k : {r * cols + c, r * cols + c + 1, (r + 1) * cols + c, (r + 1) * cols + c + 1})
        m += gray[std::size_t(k)] / 65535.0 * scale / 4;
      v += (m - base) * (sx / (cols - 1)) * (sz / (rows - 1));
    }
  REQUIRE(s->volume());
  CHECK(*s->volume() == Approx(v));
  CHECK(SdfGrid::evaluate(*s, 0.004, 0.008).volume() == Approx(v).epsilon(0.03));
  // The distance is a lower bound of the true one, on both sides.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-0.2, 0.2), uy(-0.1, 0.25), uz(-0.35, 0.35);
  for (int i = 0; i < 200; ++i) check_bound(*s, t + Vec3d{ux(rng), uy(rng), uz(rng)}, rng);
}

TEST_CASE("heightfield: 8-bit PNG, float and integer .npy, noise", "[heightfield]") {
  SECTION("8-bit PNG: gray / 255") {
    const std::string path = write_png("h8.png", 2, 2, {0, 255, 51, 102}, 8);
    const HeightGrid g = read_height_png(path, 2.0);
    REQUIRE(g.rows == 2);
    REQUIRE(g.cols == 2);
    CHECK(g.heights == std::vector<double>{0, 2, 0.4, 0.8});
  }
  SECTION(".npy float64 and int16, C and Fortran order: value x height_scale") {
    xt::xarray<double> a = {{0.0, 0.1, 0.2}, {0.3, 0.4, 0.5}};
    const std::string f8 = temp("h.npy").string();
    xt::dump_npy(f8, a);
    const HeightGrid g = read_height_npy(f8, 2.0);
    REQUIRE(g.rows == 2);
    REQUIRE(g.cols == 3);
    for (int i = 0; i < 6; ++i) CHECK(g.heights[std::size_t(i)] == Approx(0.2 * i));
    xt::xarray<std::int16_t> b = {{1, 2}, {3, 4}, {5, 6}};
    const std::string i2 = temp("h_int.npy").string();
    xt::dump_npy(i2, b);
    const HeightGrid gi = read_height_npy(i2, 0.01);
    REQUIRE(gi.rows == 3);
    CHECK(gi.heights == std::vector<double>{0.01, 0.02, 0.03, 0.04, 0.05, 0.06});
    xt::xarray<float, xt::layout_type::column_major> c = {{1, 2, 3}, {4, 5, 6}};
    const std::string fo = temp("h_fortran.npy").string();
    xt::dump_npy(fo, c);
    const HeightGrid gf = read_height_npy(fo, 1.0);
    CHECK(gf.heights == std::vector<double>{1, 2, 3, 4, 5, 6});
    // Through the catalog: node heights of the .npy surface.
    const ShapePtr s = catalog_heightfield({{"file", f8}, {"size", "[1, 2]"}});
    CHECK(surface_at(*s, 0.0, -1 + 1e-9, 0.001, 1) == Approx(0.1).margin(1e-6));
    CHECK(surface_at(*s, 0.5 - 1e-9, 1 - 1e-9, 0.001, 1) == Approx(0.5).margin(1e-6));
  }
  SECTION("noise: seeded, within [0, height_scale], the same for the same seed") {
    NoiseSettings n;
    n.seed = 3;
    n.resolution = 33;
    const HeightGrid a = noise_heights(n, 0.1), b = noise_heights(n, 0.1);
    n.seed = 4;
    const HeightGrid c = noise_heights(n, 0.1);
    REQUIRE(a.heights.size() == 33u * 33u);
    CHECK(a.heights == b.heights);
    CHECK(a.heights != c.heights);
    CHECK(a.key == b.key);
    CHECK(a.key != c.key);
    double lo = 1, hi = 0;
    for (double h : a.heights) {
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
    CHECK(lo >= 0);
    CHECK(hi <= 0.1);
    CHECK(hi - lo > 0.02);  // not flat
    const ShapePtr s = catalog_heightfield(
        {{"seed", "3"}, {"resolution", "33"}, {"height_scale", "0.1"}, {"base", "-0.02"}});
    // Node (r, c) = (16, 8) of the 1 x 1 m footprint.
    CHECK(surface_at(*s, -0.25, 0.0, -0.019, 0.2) == Approx(a.heights[16 * 33 + 8]).margin(1e-6));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.6, 0.6), uy(-0.05, 0.15);
    for (int i = 0; i < 200; ++i) check_bound(*s, {u(rng), uy(rng), u(rng)}, rng);
  }
  SECTION("noise tiled along x: both ends match, the rest is still noise") {
    NoiseSettings n;
    n.seed = 5;
    n.resolution = 33;
    const HeightGrid plain = noise_heights(n, 0.1);
    n.tile_x = true;
    const HeightGrid tiled = noise_heights(n, 0.1);
    double end_gap = 0, plain_gap = 0;
    for (int r = 0; r < 33; ++r) {
      const auto h = [&](const HeightGrid& g, int c) { return g.heights[std::size_t(r * 33 + c)]; };
      end_gap = std::max(end_gap, std::abs(h(tiled, 0) - h(tiled, 32)));
      plain_gap = std::max(plain_gap, std::abs(h(plain, 0) - h(plain, 32)));
      CHECK(h(tiled, 0) == Approx(h(plain, 0)).margin(1e-12));  // u = 0: the noise itself
    }
    CHECK(end_gap < 1e-9);
    CHECK(plain_gap > 1e-3);  // untiled noise does not match: not a vacuous case
    CHECK(tiled.key != plain.key);
  }
}

TEST_CASE("heightfield: bad files and sizes are errors that say what is wrong", "[heightfield]") {
  const std::string rgb = write_png("rgb.png", 2, 2, {0, 1, 2, 3}, 8, PNG_COLOR_TYPE_RGB);
  CHECK_THROWS_WITH(read_height_png(rgb, 1), Catch::Contains("not a grayscale PNG (it is RGB)"));
  const std::string junk = temp("junk.png").string();
  std::FILE* f = std::fopen(junk.c_str(), "wb");
  std::fputs("not an image", f);
  std::fclose(f);
  CHECK_THROWS_WITH(read_height_png(junk, 1), Catch::Contains("not a PNG file"));
  // A PNG cut short: its signature and header, then nothing.
  const std::string whole = write_png("whole.png", 8, 8, std::vector<unsigned>(64, 9), 8);
  const auto bytes = fs::file_size(whole);
  fs::copy_file(whole, temp("cut.png"), fs::copy_options::overwrite_existing);
  fs::resize_file(temp("cut.png"), bytes / 2);
  CHECK_THROWS_WITH(read_height_png(temp("cut.png").string(), 1),
                    Catch::Contains("unreadable PNG"));
  CHECK_THROWS_WITH(read_height_png(temp("missing.png").string(), 1),
                    Catch::Contains("cannot open the file"));
  xt::xarray<double> cube = xt::zeros<double>({2, 2, 2});
  const std::string three = temp("cube.npy").string();
  xt::dump_npy(three, cube);
  CHECK_THROWS_WITH(read_height_npy(three, 1),
                    Catch::Contains("needs a 2-D array, this one has 3 dimensions"));
  xt::xarray<double> nan = {{0.0, std::nan("")}, {1.0, 2.0}};
  const std::string bad = temp("nan.npy").string();
  xt::dump_npy(bad, nan);
  CHECK_THROWS_WITH(read_height_npy(bad, 1), Catch::Contains("at row 0, column 1 is not finite"));
  CHECK_THROWS_WITH(read_height_npy(junk, 1), Catch::Contains("not a readable .npy file"));
  xt::xarray<double> row = {{1.0, 2.0, 3.0}};
  const std::string one = temp("row.npy").string();
  xt::dump_npy(one, row);
  CHECK_THROWS_WITH(read_height_npy(one, 1), Catch::Contains("at least 2 x 2 heights"));
  // Sizes and the base: the catalog's checks (non-positive size) and make_heightfield's.
  const ShapeType* t = find_shape_type("heightfield");
  Diagnostics errors;
  Parameters::bind("shape", t->schema, MapSource({{"size", "[0, 1]"}}, "scene.yaml:4:5"), errors);
  CHECK_THAT(errors.str(), Catch::Contains("scene.yaml:4:5: size: shape: value 0 of 'size' is "
                                           "out of range (0, inf)"));
  HeightGrid g{2, 2, {0, 0, 0, 0}, "flat"};
  CHECK_THROWS_WITH(make_heightfield(g, 1, 1, 0), Catch::Contains("nowhere above base"));
  CHECK_THROWS_WITH(make_heightfield(g, -1, 1, -1), Catch::Contains("size must be positive"));
}

TEST_CASE("heightfield: the distance bound is local: exact over flat ground beside a spike",
          "[heightfield]") {
  // 9 x 9 nodes over 0.8 x 0.8 m, flat at 0.1 m but for one node of 0.5 m at the corner
  // (-0.4, -0.4): a slope of 4 there. Over the far corner the surface is flat for 0.6 m.
  std::vector<double> h(81, 0.1);
  h[0] = 0.5;
  const ShapePtr s = make_heightfield(HeightGrid{9, 9, h, "spike"}, 0.8, 0.8, 0.0);
  CHECK(s->distance({0.3, 0.15, 0.3}) == Approx(0.05));   // above: exact
  CHECK(s->distance({0.3, 0.07, 0.3}) == Approx(-0.03));  // below: exact
  CHECK(s->distance({0.3, 0.02, 0.3}) == Approx(-0.02));  // nearest the base
  // Next to the spike the bound is smaller than the vertical distance, and still a bound.
  const double near = s->distance({-0.35, 0.6, -0.35});
  CHECK(near > 0);
  CHECK(near < 0.6 - 0.5);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 0.5), uy(-0.05, 0.7);
  for (int i = 0; i < 300; ++i) check_bound(*s, {u(rng), uy(rng), u(rng)}, rng);
}
