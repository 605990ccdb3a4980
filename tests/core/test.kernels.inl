#include "test_kernels.hpp"

SOLVO_KERNELS_BEGIN

void test_square(Backend& b, View<Real> values) {
  Real* v = values.data;
  parallel_for(
      b, values.size, SOLVO_LAMBDA(Index i) { v[i] = v[i] * v[i]; });
}

double test_sum(Backend& b, View<const double> values) {
  const double* v = values.data;
  return transform_reduce(
      b, values.size, 0.0, SOLVO_LAMBDA(Index i) { return v[i]; }, Plus{});
}

void test_sum_to(Backend& b, View<const double> values, double* out) {
  const double* v = values.data;
  transform_reduce_to(
      b, values.size, 0.0, SOLVO_LAMBDA(Index i) { return v[i]; }, Plus{}, out);
}

std::int32_t test_max(Backend& b, View<const std::int32_t> values) {
  const std::int32_t* v = values.data;
  return transform_reduce(
      b, values.size, std::int32_t(-2147483647 - 1), SOLVO_LAMBDA(Index i) { return v[i]; }, Max{});
}

void test_exclusive_scan(Backend& b, View<std::int32_t> values) {
  exclusive_scan(b, values.data, values.data, values.size);
}

void test_sort_by_key(Backend& b, View<std::uint32_t> keys, View<Index> values) {
  sort_by_key(b, keys.data, values.data, keys.size);
}

void test_counting_sort(Backend& b, View<const std::uint32_t> keys, std::uint32_t bins,
                        Index* bin_start, Index* order) {
  counting_sort(b, keys.data, keys.size, bins, bin_start, order);
}

void test_neighbour_counts(Backend& b, GridView grid, View<const Vec3> x, Index* counts) {
  const Vec3* pos = x.data;
  parallel_for(
      b, x.size, SOLVO_LAMBDA(Index i) {
        Index c = 0;
        for_each_neighbour(grid, pos, pos[i], [&](Index, Vec3, Real) { ++c; });
        counts[i] = c;
      });
}

void test_neighbour_lists(Backend& b, GridView grid, View<const Vec3> x, const Index* offsets,
                          Index* list) {
  const Vec3* pos = x.data;
  parallel_for(
      b, x.size, SOLVO_LAMBDA(Index i) {
        Index k = offsets[i];
        for_each_neighbour(grid, pos, pos[i], [&](Index j, Vec3, Real) { list[k++] = j; });
      });
}

void test_neighbour_separations(Backend& b, GridView grid, View<const Vec3> x, Vec3* sums) {
  const Vec3* pos = x.data;
  parallel_for(
      b, x.size, SOLVO_LAMBDA(Index i) {
        Vec3 s{0, 0, 0};
        for_each_neighbour(grid, pos, pos[i], [&](Index, Vec3 r, Real) { s += r; });
        sums[i] = s;
      });
}

namespace {
template <class Neighbours>
struct Listed {
  Neighbours nb;
  const Vec3* x;
  int slots;
  Index* found;
  Index* count;
  const std::int32_t* only;  ///< non-null: only where only[i] != 0 (as the fluids record theirs)
  SOLVO_HD void operator()(Index i) const {
    if (only && !only[i]) {
      count[i] = 0;
      return;
    }
    Index c = 0;
    Index* out = found + i * Index(slots);
    const int cap = slots;
    nb(x, i, x[i], [&](Index j, Vec3, Real) {
      if (c < cap) out[c] = j;
      ++c;
    });
    count[i] = c;
  }
};
}  // namespace

void test_listed_neighbours(Backend& b, GridView grid, View<const Vec3> x, NeighbourListView list,
                            bool record, int slots, Index* found, Index* count,
                            const std::int32_t* only) {
  with_neighbours<true>(
      grid, list,
      [&](auto nb) {
        parallel_for(b, x.size, Listed<decltype(nb)>{nb, x.data, slots, found, count, only});
      },
      record);
}

SOLVO_KERNELS_END
