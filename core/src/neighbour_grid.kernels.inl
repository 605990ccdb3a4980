// Compiled once per backend by solvo_add_kernels(); see neighbour_grid_kernels.hpp.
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

SOLVO_KERNELS_END
