// Compiled once per backend by solvo_add_kernels(); see neighbour_grid_kernels.hpp.
#include <limits>

#include "neighbour_grid_kernels.hpp"

SOLVO_KERNELS_BEGIN

void compute_cells(Backend& b, GridView grid, View<Vec3> x, std::uint32_t invalid,
                   std::uint32_t* cells) {
  Vec3* pos = x.data;
  if (grid.periodic) {
    parallel_for(
        b, x.size, SOLVO_LAMBDA(Index i) {
          const Vec3 p = pos[i];
          if (!isfinite(p)) {
            cells[i] = invalid;
            return;
          }
          pos[i] = grid.wrap(p);
          cells[i] = grid.cell_of(pos[i]);
        });
    return;
  }
  parallel_for(
      b, x.size, SOLVO_LAMBDA(Index i) {
        const Vec3 p = pos[i];
        cells[i] = isfinite(p) ? grid.cell_of(p) : invalid;
      });
}

void sort_by_cell(Backend& b, View<const std::uint32_t> cells, std::uint32_t cell_count,
                  Index* cell_start, Index* order) {
  counting_sort(b, cells.data, cells.size, cell_count, cell_start, order);
}

namespace {
struct Displacement {
  const Vec3* x;
  const Vec3* built;
  SOLVO_HD Real operator()(Index i) const {
    const Vec3 p = x[i];
    return isfinite(p) ? norm2(p - built[i]) : std::numeric_limits<Real>::infinity();
  }
};
struct Larger {
  SOLVO_HD Real operator()(Real a, Real b) const { return a > b ? a : b; }
};
}  // namespace

void largest_displacement_to(Backend& b, View<const Vec3> x, View<const Vec3> built, Real* out) {
  transform_reduce_to(b, x.size, Real(0), Displacement{x.data, built.data}, Larger{}, out);
}

SOLVO_KERNELS_END
