#pragma once
// Entry points of particle_set.kernels.inl, compiled once per backend.
#include <cstdint>

#include "solvo/kernel.hpp"
#include "solvo/view.hpp"

namespace solvo {
/// Up to `capacity` columns gathered by one kernel launch (passed by value: no upload).
struct ColumnGather {
  static constexpr int capacity = 16;
  const std::uint32_t* src[capacity];
  std::uint32_t* dst[capacity];
  int words[capacity];  ///< 32-bit words per element
  int count = 0;
};
}  // namespace solvo

/// dst[i] = src[order[i]] for `count` elements of `words` (1, 2, 3 or 6) 32-bit words each.
SOLVO_DECLARE_KERNEL(void, gather_words,
                     (Backend & b, const std::uint32_t* src, std::uint32_t* dst,
                      View<const Index> order, int words))
/// dst_c[i] = src_c[order[i]] for every column c of `columns` (words 1, 2, 3 or 6), in one
/// launch.
SOLVO_DECLARE_KERNEL(void, gather_columns,
                     (Backend & b, ColumnGather columns, View<const Index> order))
/// Writes the indices of particles whose flag is zero into `order` (in increasing order),
/// using `scan` (one entry per particle) as scratch; returns how many there are.
SOLVO_DECLARE_KERNEL(Index, compaction_order,
                     (Backend & b, View<const std::int32_t> remove_flags, Index* order,
                      Index* scan))
/// values[i] = first + i.
SOLVO_DECLARE_KERNEL(void, fill_sequence,
                     (Backend & b, View<std::int32_t> values, std::int32_t first))
/// values[i] = value.
SOLVO_DECLARE_KERNEL(void, fill_value, (Backend & b, View<std::int32_t> values, std::int32_t value))
/// The smallest i with a non-finite x[i], or x.size.
SOLVO_DECLARE_KERNEL(Index, first_non_finite_vec3, (Backend & b, View<const Vec3> x))
