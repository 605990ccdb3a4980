#pragma once
// Test-only kernels that expose the backend primitives and a neighbour pass.
#include <cstdint>

#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/neighbour_list.hpp"

SOLVO_DECLARE_KERNEL(void, test_square, (Backend & b, View<Real> values))
SOLVO_DECLARE_KERNEL(double, test_sum, (Backend & b, View<const double> values))
/// The same sum, queued into `out` (backend memory).
SOLVO_DECLARE_KERNEL(void, test_sum_to, (Backend & b, View<const double> values, double* out))
SOLVO_DECLARE_KERNEL(std::int32_t, test_max, (Backend & b, View<const std::int32_t> values))
SOLVO_DECLARE_KERNEL(void, test_exclusive_scan, (Backend & b, View<std::int32_t> values))
SOLVO_DECLARE_KERNEL(void, test_sort_by_key,
                     (Backend & b, View<std::uint32_t> keys, View<Index> values))
SOLVO_DECLARE_KERNEL(void, test_counting_sort,
                     (Backend & b, View<const std::uint32_t> keys, std::uint32_t bins,
                      Index* bin_start, Index* order))
/// counts[i] = number of particles within h of particle i (itself included).
SOLVO_DECLARE_KERNEL(void, test_neighbour_counts,
                     (Backend & b, GridView grid, View<const Vec3> x, Index* counts))
/// Writes the neighbours of i into list[offsets[i] .. offsets[i+1]).
SOLVO_DECLARE_KERNEL(void, test_neighbour_lists,
                     (Backend & b, GridView grid, View<const Vec3> x, const Index* offsets,
                      Index* list))
/// sums[i] = sum over i's neighbours j of the separation r_ij the grid hands over (the nearest
/// image along periodic axes).
SOLVO_DECLARE_KERNEL(void, test_neighbour_separations,
                     (Backend & b, GridView grid, View<const Vec3> x, Vec3* sums))
/// found[i * slots + k] = the k-th neighbour of i (within h) as a fluid pass meets them with
/// the list `list` (recorded when `record`, else read; with_neighbours), count[i] how many;
/// with `only`, for the particles with only[i] != 0 alone (count 0 for the rest).
SOLVO_DECLARE_KERNEL(void, test_listed_neighbours,
                     (Backend & b, GridView grid, View<const Vec3> x, NeighbourListView list,
                      bool record, int slots, Index* found, Index* count, const std::int32_t* only))
