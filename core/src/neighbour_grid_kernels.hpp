#pragma once
// Entry points of neighbour_grid.kernels.inl, compiled once per backend.
#include <cstdint>

#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"

/// cells[i] = grid cell of x[i], or `invalid` (one past the last cell) when x[i] is not
/// finite, so that such particles sort to the end where build() finds them without a
/// separate pass. Along periodic axes x[i] is wrapped into the domain first.
SOLVO_DECLARE_KERNEL(void, compute_cells,
                     (Backend & b, GridView grid, View<Vec3> x, std::uint32_t invalid,
                      std::uint32_t* cells))
/// Stable counting sort of indices by cell: order lists particle indices cell by cell,
/// cell_start (cells + 1 entries) where each cell's run begins.
SOLVO_DECLARE_KERNEL(void, sort_by_cell,
                     (Backend & b, View<const std::uint32_t> cells, std::uint32_t cell_count,
                      Index* cell_start, Index* order))
/// *out = max_i |x[i] - built[i]|^2 (infinity where x[i] is not finite), queued: nothing waits.
SOLVO_DECLARE_KERNEL(void, largest_displacement_to,
                     (Backend & b, View<const Vec3> x, View<const Vec3> built, Real* out))
