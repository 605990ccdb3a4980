#pragma once
// Sums of a kernel over a perfect cubic lattice: the density a lattice of unit masses has,
// used to calibrate particle masses (and wall volumes) so that fluid at rest on the initial
// lattice is exactly at rest density.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "solvo/sph/kernels.hpp"
#include "solvo/sph/settings.hpp"

namespace solvo::sph {

/// Cells of spacing d that fit in `extent` (at least 1), counting a cell that fits to within
/// a hundredth of d: extents and spacings given to four digits (2a = 0.1143 m at d = a / 16 =
/// 0.003572 m is 31.999 d) give the whole number of cells meant, not one fewer.
inline int lattice_cells(double extent, double d) {
  return std::max(1, int(std::floor(extent / d + 1e-2)));
}

/// How many points block_lattice(lo, hi, d) holds, without making them (a double: a check
/// against a particle limit must not overflow first).
inline double block_lattice_count(Vec3 lo, Vec3 hi, double d) {
  double count = 1;
  for (int a = 0; a < 3; ++a) count *= lattice_cells(double(at(hi, a)) - double(at(lo, a)), d);
  return count;
}

/// The points of a fluid block [lo, hi] at spacing d: cell centres, half a spacing in from lo,
/// lattice_cells() of them along each axis, x fastest.
inline std::vector<Vec3> block_lattice(Vec3 lo, Vec3 hi, double d) {
  std::int64_t n[3];
  for (int a = 0; a < 3; ++a) n[a] = lattice_cells(double(at(hi, a)) - double(at(lo, a)), d);
  std::vector<Vec3> x;
  x.reserve(std::size_t(n[0] * n[1] * n[2]));
  const Real half = Real(0.5 * d);
  for (std::int64_t k = 0; k < n[2]; ++k)
    for (std::int64_t j = 0; j < n[1]; ++j)
      for (std::int64_t i = 0; i < n[0]; ++i)
        x.push_back(lo + Vec3{half + Real(i * d), half + Real(j * d), half + Real(k * d)});
  return x;
}

/// sum_j W(x_j) over the points of a cubic lattice of spacing d around the origin.
template <class K>
double lattice_sum(const K& W, double d, double h) {
  const int reach = int(std::ceil(h / d));
  double sum = 0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j)
      for (int k = -reach; k <= reach; ++k)
        sum += double(W.W(Real(d * d * (i * i + j * j + k * k))));
  return sum;
}

/// The same for the kernel a fluid uses.
inline double lattice_sum(Kernel kernel, double d, double h) {
  return kernel == Kernel::muller ? lattice_sum(Poly6(Real(h)), d, h)
                                  : lattice_sum(CubicSpline(Real(h)), d, h);
}

}  // namespace solvo::sph
