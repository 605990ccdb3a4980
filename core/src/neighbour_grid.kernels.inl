// Compiled once per backend by solvo_add_kernels(); see neighbour_grid_kernels.hpp.
#include "neighbour_grid_kernels.hpp"

SOLVO_KERNELS_BEGIN

Index compute_cells(Backend& b, GridView grid, View<const Vec3> x, std::uint32_t* cells) {
  const Vec3* pos = x.data;
  const Index n = x.size;
  // One fused pass: the map writes the cell and reports non-finite positions. Both
  // backends evaluate the map exactly once per index.
  return transform_reduce(
      b, n, n,
      SOLVO_LAMBDA(Index i) {
        const Vec3 p = pos[i];
        cells[i] = grid.cell_of(p);
        return isfinite(p) ? n : i;
      },
      Min{});
}

void sort_by_cell(Backend& b, View<const std::uint32_t> cells, std::uint32_t cell_count,
                  Index* cell_start, Index* order) {
  counting_sort(b, cells.data, cells.size, cell_count, cell_start, order);
}

SOLVO_KERNELS_END
