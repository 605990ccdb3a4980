#pragma once
// Terrain: a grid of heights as a solid (the shape catalog's `heightfield`). The grid is read
// from a grayscale PNG (8 or 16 bit, libpng), a 2-D NumPy .npy file (xtensor) or made from
// fractal Perlin noise (libnoise). Node (row r, column c) of a rows x cols grid lies at
//   x = -sx/2 + c sx / (cols - 1),  z = -sz/2 + r sz / (rows - 1)
// (an image's top row at -z), and the surface between nodes is bilinear; the solid is the
// part of the footprint [-sx/2, sx/2] x [-sz/2, sz/2] between y = base and the surface,
// closed underneath and on the four sides. Errors: solvo::Error naming the file and what
// is wrong with it.
#include <cstdint>
#include <string>
#include <vector>

#include "solvo/geometry/shape.hpp"

namespace solvo::geometry {

struct HeightGrid {
  int rows = 0, cols = 0;
  std::vector<double> heights;  ///< rows x cols, row-major (m)
  std::string key;              ///< identifies the data, for Shape::key (a hash, the source)
};

/// A grayscale PNG, 8 or 16 bit (1, 2 and 4 bit expanded): height = gray / max gray *
/// height_scale. Colour, palette and alpha images are errors.
HeightGrid read_height_png(const std::string& path, double height_scale);
/// A 2-D .npy array of floats or integers (little endian, C or Fortran order): height =
/// value * height_scale. Another rank, a type other than these, non-finite values, a
/// truncated file are errors.
HeightGrid read_height_npy(const std::string& path, double height_scale);

struct NoiseSettings {
  int seed = 0;
  int octaves = 6;
  double frequency = 4;  ///< cycles across the footprint's size (of the first octave)
  double persistence = 0.5;
  double lacunarity = 2;
  int resolution = 65;  ///< nodes along x and along z
  bool tile_x = false;  ///< the heights at x = -sx/2 equal those at +sx/2 (periodic channels)
  bool tile_z = false;  ///< likewise along z
};
/// Fractal Perlin noise (libnoise's noise::module::Perlin) sampled on the grid, at
/// (frequency c / (cols - 1), frequency r / (rows - 1)): height = (v + 1) / 2 *
/// height_scale, v clamped to [-1, 1]. Tiled along an axis, the noise is blended with itself
/// one footprint away, (1 - u) n(u) + u n(u - 1): both ends of the axis match.
HeightGrid noise_heights(const NoiseSettings& settings, double height_scale);

/// The solid under the grid's surface over a footprint sx x sz (m), from y = base.
ShapePtr make_heightfield(HeightGrid grid, double size_x, double size_z, double base);

}  // namespace solvo::geometry
