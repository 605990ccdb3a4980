// The heightfield shape and its three sources of heights: grayscale PNG (libpng), NumPy .npy
// (xtensor's reader) and fractal Perlin noise (libnoise).
#include "solvo/geometry/heightfield.hpp"

#include <png.h>

#include <libnoise/noise.h>
#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <xtensor/xnpy.hpp>

#include "solvo/error.hpp"
#include "solvo/geometry/hash.hpp"

namespace solvo::geometry {

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string hex(std::uint64_t h) {
  std::ostringstream s;
  s << std::hex << h;
  return s.str();
}

void check_grid(const HeightGrid& g, const std::string& what) {
  if (g.rows < 2 || g.cols < 2)
    throw Error(what + ": a heightfield needs at least 2 x 2 heights, got " +
                std::to_string(g.rows) + " x " + std::to_string(g.cols));
  for (std::size_t i = 0; i < g.heights.size(); ++i)
    if (!std::isfinite(g.heights[i]))
      throw Error(what + ": height " + number(g.heights[i]) + " at row " +
                  std::to_string(i / std::size_t(g.cols)) + ", column " +
                  std::to_string(i % std::size_t(g.cols)) + " is not finite");
}

std::string content_key(const HeightGrid& g) {
  std::uint64_t h = fnv1a(g.heights.data(), g.heights.size() * sizeof(double));
  return std::to_string(g.rows) + "x" + std::to_string(g.cols) + ":" + hex(h);
}

/// The most heights a grid may have (an 8192 x 8192 image), so that a corrupt header cannot
/// ask for any amount of memory.
constexpr std::uint64_t max_nodes = std::uint64_t(1) << 26;

// libpng reports errors through longjmp; this keeps every C++ object outside the jump (the
// caller's vector and message), as libpng's manual asks.
struct PngRead {
  std::FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[256] = {};
};

void png_error_handler(png_structp png, png_const_charp text) {
  auto* r = static_cast<PngRead*>(png_get_error_ptr(png));
  std::snprintf(r->message, sizeof r->message, "%s", text);
  png_longjmp(png, 1);
}
void png_warning_handler(png_structp, png_const_charp) {}

/// Reads the image into `gray` (row-major) and its size; false with r.message on error.
/// Sets `colour` to the PNG colour type found when it is not plain grayscale.
bool read_png_gray(PngRead& r, std::vector<std::uint16_t>& gray, std::vector<png_byte>& row,
                   png_uint_32& width, png_uint_32& height, int& depth, int& colour) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_init_io(r.png, r.file);
  png_read_info(r.png, r.info);
  width = png_get_image_width(r.png, r.info);
  height = png_get_image_height(r.png, r.info);
  depth = png_get_bit_depth(r.png, r.info);
  colour = png_get_color_type(r.png, r.info);
  if (colour != PNG_COLOR_TYPE_GRAY) return true;
  if (std::uint64_t(width) * height > max_nodes) {
    std::snprintf(r.message, sizeof r.message, "%u x %u pixels: more than %llu heights",
                  unsigned(width), unsigned(height), static_cast<unsigned long long>(max_nodes));
    return false;
  }
  if (depth < 8) {
    png_set_expand_gray_1_2_4_to_8(r.png);
    png_read_update_info(r.png, r.info);
  }
  const png_size_t row_bytes = png_get_rowbytes(r.png, r.info);
  gray.assign(std::size_t(width) * height, 0);
  row.assign(row_bytes, 0);
  const int bytes = depth == 16 ? 2 : 1;
  for (png_uint_32 y = 0; y < height; ++y) {
    png_read_row(r.png, row.data(), nullptr);
    for (png_uint_32 x = 0; x < width; ++x)
      gray[std::size_t(y) * width + x] =
          bytes == 2 ? std::uint16_t((row[2 * x] << 8) | row[2 * x + 1]) : row[x];
  }
  png_read_end(r.png, nullptr);
  return true;
}

const char* colour_name(int colour) {
  switch (colour) {
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      return "grayscale with alpha";
    case PNG_COLOR_TYPE_PALETTE:
      return "a palette (indexed colour)";
    case PNG_COLOR_TYPE_RGB:
      return "RGB";
    case PNG_COLOR_TYPE_RGB_ALPHA:
      return "RGBA";
  }
  return "an unknown colour type";
}

template <class T>
void append_values(xt::detail::npy_file& file, std::vector<double>& out) {
  // The adaptor keeps the file's order (C or Fortran) in its strides, so indexing (i, j)
  // gives row i, column j either way.
  const auto a = std::move(file).cast<T>();
  out.clear();
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.shape()[0]; ++i)
    for (std::size_t j = 0; j < a.shape()[1]; ++j) out.push_back(double(a(i, j)));
}

class Heightfield final : public Shape {
 public:
  Heightfield(HeightGrid grid, double size_x, double size_z, double base)
      : g_(std::move(grid)), hx_(size_x / 2), hz_(size_z / 2), base_(base) {
    dx_ = size_x / (g_.cols - 1);
    dz_ = size_z / (g_.rows - 1);
    top_ = *std::max_element(g_.heights.begin(), g_.heights.end());
    // The steepest slope of each cell of the bilinear surface: in a cell, dH/dx lies between
    // the slopes of its two edges along x (likewise z), so |grad H|^2 <= gx^2 + gz^2 with
    // those edge maxima. Level k of the pyramid holds the maximum over blocks of 2^k x 2^k
    // cells, so that the steepest slope in any window of cells takes four lookups.
    const int cr = g_.rows - 1, cc = g_.cols - 1;
    std::vector<double> level(std::size_t(cr) * std::size_t(cc));
    for (int r = 0; r < cr; ++r)
      for (int c = 0; c < cc; ++c) {
        const double gx = std::max(std::fabs(at(r, c + 1) - at(r, c)),
                                   std::fabs(at(r + 1, c + 1) - at(r + 1, c))) /
                          dx_;
        const double gz = std::max(std::fabs(at(r + 1, c) - at(r, c)),
                                   std::fabs(at(r + 1, c + 1) - at(r, c + 1))) /
                          dz_;
        level[std::size_t(r) * std::size_t(cc) + std::size_t(c)] = gx * gx + gz * gz;
      }
    slope2_.push_back({cr, cc, std::move(level)});
    while (slope2_.back().rows > 1 || slope2_.back().cols > 1) {
      const Level& fine = slope2_.back();
      Level coarse{(fine.rows + 1) / 2, (fine.cols + 1) / 2, {}};
      coarse.max.assign(std::size_t(coarse.rows) * std::size_t(coarse.cols), 0.0);
      for (int r = 0; r < fine.rows; ++r)
        for (int c = 0; c < fine.cols; ++c) {
          double& m =
              coarse.max[std::size_t(r / 2) * std::size_t(coarse.cols) + std::size_t(c / 2)];
          m = std::max(m, fine.at(r, c));
        }
      slope2_.push_back(std::move(coarse));
    }
  }

  // Inside/outside is exact: base <= y <= H(x, z) within the footprint, H bilinear. The
  // distance is a conservative bound, |d| <= the true distance, with the exact sign: the
  // solid is the intersection of {y <= H(x, z)} (H clamped outside the footprint), {y >= base}
  // and the footprint's prism, and d = max of one bound per set (the distance to an
  // intersection is at least each set's; inside, the nearest boundary's). The base's and the
  // sides' are exact. The surface's: with v = y - H(x, z), the nearest surface point q is at
  // most |v| away (the point straight above or below is on the surface), so it lies over the
  // square of half-width |v| around (x, z); if G bounds the slope of the cells under that
  // square, H(q) differs from H(x, z) by at most G s over a horizontal offset s, and
  // |p - q|^2 >= s^2 + (|v| - G s)^2 >= v^2 / (1 + G^2). So d = v / sqrt(1 + G^2), G the
  // steepest cell in the window (a slope pyramid). Samplers and the SDF grid get the right
  // sign everywhere and a distance exact on flat terrain, the base and the sides, too small
  // by at most sqrt(1 + G^2) near steep cells; a `depth` band of layers measures that depth.
  double distance(const Vec3d& p) const override {
    const double v = p.y - surface(p.x, p.z), r = std::fabs(v);
    const double u = (p.x + hx_) / dx_, w = (p.z + hz_) / dz_;
    const auto cell = [](double t, int n) {
      return int(std::clamp(std::floor(t), 0.0, double(n - 1)));
    };
    const double g2 = steepest(cell(w - r / dz_, g_.rows - 1), cell(w + r / dz_, g_.rows - 1),
                               cell(u - r / dx_, g_.cols - 1), cell(u + r / dx_, g_.cols - 1));
    const double top = v / std::sqrt(1 + g2);
    const double bottom = base_ - p.y;
    const double qx = std::fabs(p.x) - hx_, qz = std::fabs(p.z) - hz_;
    const double sides =
        std::sqrt(std::pow(std::fmax(qx, 0.0), 2) + std::pow(std::fmax(qz, 0.0), 2)) +
        std::fmin(std::fmax(qx, qz), 0.0);
    return std::fmax(top, std::fmax(bottom, sides));
  }
  Aabb bounds() const override { return {{-hx_, base_, -hz_}, {hx_, std::max(top_, base_), hz_}}; }
  std::optional<double> volume() const override {
    // Exact where the surface is above the base everywhere: a bilinear cell's mean height is
    // the mean of its corners.
    double v = 0;
    for (int r = 0; r + 1 < g_.rows; ++r)
      for (int c = 0; c + 1 < g_.cols; ++c) {
        const double h[4] = {at(r, c), at(r, c + 1), at(r + 1, c), at(r + 1, c + 1)};
        for (double x : h)
          if (x < base_) return std::nullopt;
        v += (0.25 * (h[0] + h[1] + h[2] + h[3]) - base_) * dx_ * dz_;
      }
    return v;
  }
  std::string key() const override {
    return "heightfield(" + g_.key + "," + number(2 * hx_) + "," + number(2 * hz_) + "," +
           number(base_) + ")";
  }

 private:
  double at(int r, int c) const { return g_.heights[std::size_t(r) * std::size_t(g_.cols) + c]; }
  /// The largest squared slope of the cells in rows r0..r1, columns c0..c1 (inclusive): at
  /// the pyramid level whose blocks are at least as large as the window, which it then
  /// overlaps in at most 2 x 2 blocks.
  double steepest(int r0, int r1, int c0, int c1) const {
    std::size_t k = 0;
    while (k + 1 < slope2_.size() && (1 << k) < std::max(r1 - r0 + 1, c1 - c0 + 1)) ++k;
    const Level& l = slope2_[k];
    double m = 0;
    for (int r = r0 >> k; r <= (r1 >> k); ++r)
      for (int c = c0 >> k; c <= (c1 >> k); ++c) m = std::max(m, l.at(r, c));
    return m;
  }
  /// The bilinear surface at (x, z), clamped to the footprint.
  double surface(double x, double z) const {
    const double u = std::clamp((x + hx_) / dx_, 0.0, double(g_.cols - 1));
    const double w = std::clamp((z + hz_) / dz_, 0.0, double(g_.rows - 1));
    const int c = std::min(int(u), g_.cols - 2), r = std::min(int(w), g_.rows - 2);
    const double s = u - c, t = w - r;
    return (1 - t) * ((1 - s) * at(r, c) + s * at(r, c + 1)) +
           t * ((1 - s) * at(r + 1, c) + s * at(r + 1, c + 1));
  }

  HeightGrid g_;
  double hx_, hz_, base_;
  double dx_ = 0, dz_ = 0, top_ = 0;
  struct Level {
    int rows, cols;
    std::vector<double> max;  ///< squared slopes, row-major
    double at(int r, int c) const { return max[std::size_t(r) * std::size_t(cols) + c]; }
  };
  std::vector<Level> slope2_;  ///< level 0: each cell's; level k: blocks of 2^k x 2^k
};

}  // namespace

HeightGrid read_height_png(const std::string& path, double height_scale) {
  const std::string what = "heightfield '" + path + "'";
  PngRead r;
  r.file = std::fopen(path.c_str(), "rb");
  if (!r.file) throw Error(what + ": cannot open the file");
  png_byte signature[8] = {};
  if (std::fread(signature, 1, 8, r.file) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    std::fclose(r.file);
    throw Error(what + ": not a PNG file (no PNG signature)");
  }
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r, png_error_handler, png_warning_handler);
  r.info = r.png ? png_create_info_struct(r.png) : nullptr;
  if (!r.info) {
    if (r.png) png_destroy_read_struct(&r.png, nullptr, nullptr);
    std::fclose(r.file);
    throw Error(what + ": libpng could not start");
  }
  png_set_sig_bytes(r.png, 8);
  std::vector<std::uint16_t> gray;
  std::vector<png_byte> row;
  png_uint_32 width = 0, height = 0;
  int depth = 0, colour = 0;
  const bool ok = read_png_gray(r, gray, row, width, height, depth, colour);
  png_destroy_read_struct(&r.png, &r.info, nullptr);
  std::fclose(r.file);
  if (!ok) throw Error(what + ": unreadable PNG (libpng: " + std::string(r.message) + ")");
  if (colour != PNG_COLOR_TYPE_GRAY)
    throw Error(what + ": not a grayscale PNG (it is " + colour_name(colour) +
                "); save the heights as 8- or 16-bit grayscale");
  HeightGrid g;
  g.rows = int(height);
  g.cols = int(width);
  const double full = depth == 16 ? 65535.0 : 255.0;
  g.heights.resize(gray.size());
  for (std::size_t i = 0; i < gray.size(); ++i) g.heights[i] = gray[i] / full * height_scale;
  check_grid(g, what);
  g.key = "png:" + content_key(g);
  return g;
}

HeightGrid read_height_npy(const std::string& path, double height_scale) {
  const std::string what = "heightfield '" + path + "'";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(what + ": cannot open the file");
  xt::detail::npy_file file = [&] {
    try {
      return xt::detail::load_npy_file(in);
    } catch (const std::exception& e) {
      throw Error(what + ": not a readable .npy file (" + e.what() + ")");
    }
  }();
  if (!in) throw Error(what + ": the .npy file is truncated (fewer bytes than its header says)");
  if (file.m_shape.size() != 2) {
    std::string shape;
    for (auto n : file.m_shape) shape += (shape.empty() ? "" : ", ") + std::to_string(n);
    throw Error(what + ": a heightfield needs a 2-D array, this one has " +
                std::to_string(file.m_shape.size()) + " dimensions (shape (" + shape + "))");
  }
  if (std::uint64_t(file.m_shape[0]) * file.m_shape[1] > max_nodes)
    throw Error(what + ": " + std::to_string(file.m_shape[0]) + " x " +
                std::to_string(file.m_shape[1]) + " heights, more than " +
                std::to_string(max_nodes));
  HeightGrid g;
  g.rows = int(file.m_shape[0]);
  g.cols = int(file.m_shape[1]);
  const std::string type = file.m_typestring;
  if (type == "<f8")
    append_values<double>(file, g.heights);
  else if (type == "<f4")
    append_values<float>(file, g.heights);
  else if (type == "<i8")
    append_values<std::int64_t>(file, g.heights);
  else if (type == "<i4")
    append_values<std::int32_t>(file, g.heights);
  else if (type == "<i2")
    append_values<std::int16_t>(file, g.heights);
  else if (type == "|i1")
    append_values<std::int8_t>(file, g.heights);
  else if (type == "<u8")
    append_values<std::uint64_t>(file, g.heights);
  else if (type == "<u4")
    append_values<std::uint32_t>(file, g.heights);
  else if (type == "<u2")
    append_values<std::uint16_t>(file, g.heights);
  else if (type == "|u1")
    append_values<std::uint8_t>(file, g.heights);
  else
    throw Error(what + ": array type '" + type +
                "' is not a little-endian float or integer type (f4, f8, i1..i8, u1..u8)");
  for (double& h : g.heights) h *= height_scale;
  check_grid(g, what);
  g.key = "npy:" + content_key(g);
  return g;
}

HeightGrid noise_heights(const NoiseSettings& s, double height_scale) {
  noise::module::Perlin perlin;
  perlin.SetSeed(s.seed);
  perlin.SetOctaveCount(s.octaves);
  perlin.SetFrequency(s.frequency);
  perlin.SetPersistence(s.persistence);
  perlin.SetLacunarity(s.lacunarity);
  HeightGrid g;
  g.rows = g.cols = s.resolution;
  g.heights.resize(std::size_t(g.rows) * std::size_t(g.cols));
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      // The middle coordinate off the lattice: Perlin noise is 0 at integer points.
      const double u = double(c) / (g.cols - 1), w = double(r) / (g.rows - 1);
      const auto at = [&](double a, double b) { return perlin.GetValue(a, 0.371, b); };
      // Tiling along an axis: the noise blended with itself one footprint away,
      // (1 - u) n(u) + u n(u - 1), equal at both ends (a terrain for a periodic channel).
      double v;
      if (s.tile_x && s.tile_z)
        v = (1 - u) * (1 - w) * at(u, w) + u * (1 - w) * at(u - 1, w) + (1 - u) * w * at(u, w - 1) +
            u * w * at(u - 1, w - 1);
      else if (s.tile_x)
        v = (1 - u) * at(u, w) + u * at(u - 1, w);
      else if (s.tile_z)
        v = (1 - w) * at(u, w) + w * at(u, w - 1);
      else
        v = at(u, w);
      g.heights[std::size_t(r) * std::size_t(g.cols) + std::size_t(c)] =
          0.5 * (std::clamp(v, -1.0, 1.0) + 1) * height_scale;
    }
  check_grid(g, "heightfield noise");
  g.key = "noise:" + std::to_string(s.seed) + "," + std::to_string(s.octaves) + "," +
          (s.tile_x ? "tx," : "") + (s.tile_z ? "tz," : "") + number(s.frequency) + "," +
          number(s.persistence) + "," + number(s.lacunarity) + "," + content_key(g);
  return g;
}

ShapePtr make_heightfield(HeightGrid grid, double size_x, double size_z, double base) {
  if (!(size_x > 0 && size_z > 0))
    throw Error("heightfield: the size must be positive, got [" + number(size_x) + ", " +
                number(size_z) + "]");
  check_grid(grid, "heightfield");
  if (!(*std::max_element(grid.heights.begin(), grid.heights.end()) > base))
    throw Error("heightfield: the surface lies nowhere above base = " + number(base) +
                " m: the solid is empty");
  return std::make_shared<Heightfield>(std::move(grid), size_x, size_z, base);
}

}  // namespace solvo::geometry
