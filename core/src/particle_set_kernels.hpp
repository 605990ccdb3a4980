#pragma once
// Entry points of particle_set.kernels.inl, compiled once per backend.
#include <cstdint>

#include "solvo/kernel.hpp"
#include "solvo/view.hpp"

/// dst[i] = src[order[i]] for `count` elements of `words` 32-bit words each.
SOLVO_DECLARE_KERNEL(void, gather_words,
                     (Backend & b, const std::uint32_t* src, std::uint32_t* dst,
                      View<const Index> order, int words))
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
