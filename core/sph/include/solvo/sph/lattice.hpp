#pragma once
// Sums of a kernel over a perfect cubic lattice: the density a lattice of unit masses has,
// used to calibrate particle masses (and wall volumes) so that fluid at rest on the initial
// lattice is exactly at rest density.
#include <algorithm>
#include <cmath>

#include "solvo/sph/kernels.hpp"
#include "solvo/sph/settings.hpp"

namespace solvo::sph {

/// Cells of spacing d that fit in `extent` (at least 1), counting a cell that fits to within
/// a hundredth of d: extents and spacings given to four digits (2a = 0.1143 m at d = a / 16 =
/// 0.003572 m is 31.999 d) give the whole number of cells meant, not one fewer.
inline int lattice_cells(double extent, double d) {
  return std::max(1, int(std::floor(extent / d + 1e-2)));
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
