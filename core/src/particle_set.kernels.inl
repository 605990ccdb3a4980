// Compiled once per backend by solvo_add_kernels(); see particle_set_kernels.hpp.
#include "particle_set_kernels.hpp"
#include "solvo/functional.hpp"

SOLVO_KERNELS_BEGIN

namespace {
template <int Words>
SOLVO_HD SOLVO_INLINE void copy_words(const std::uint32_t* s, std::uint32_t* d) {
  for (int k = 0; k < Words; ++k) d[k] = s[k];
}
template <int Words>
struct GatherWords {
  const std::uint32_t* src;
  std::uint32_t* dst;
  const Index* order;
  SOLVO_HD void operator()(Index i) const {
    copy_words<Words>(src + std::size_t(order[i]) * Words, dst + std::size_t(i) * Words);
  }
};
}  // namespace

void gather_words(Backend& b, const std::uint32_t* src, std::uint32_t* dst, View<const Index> order,
                  int words) {
  switch (words) {
    case 1:
      return parallel_for(b, order.size, GatherWords<1>{src, dst, order.data});
    case 2:
      return parallel_for(b, order.size, GatherWords<2>{src, dst, order.data});
    case 3:
      return parallel_for(b, order.size, GatherWords<3>{src, dst, order.data});
    case 6:
      return parallel_for(b, order.size, GatherWords<6>{src, dst, order.data});
    default:
      throw Error("gather_words: unsupported element size of " + std::to_string(words) + " words");
  }
}

void gather_columns(Backend& b, ColumnGather g, View<const Index> order) {
  const Index* o = order.data;
  const Index n = order.size;
  // One element of one column per index, column by column (coalesced on a GPU).
  parallel_for(
      b, g.count * n, SOLVO_LAMBDA(Index k) {
        const int c = int(k / n);
        const Index i = k - Index(c) * n;
        const int w = g.words[c];
        const std::uint32_t* s = g.src[c] + std::size_t(o[i]) * std::size_t(w);
        std::uint32_t* d = g.dst[c] + std::size_t(i) * std::size_t(w);
        switch (w) {
          case 1:
            copy_words<1>(s, d);
            break;
          case 2:
            copy_words<2>(s, d);
            break;
          case 3:
            copy_words<3>(s, d);
            break;
          default:
            copy_words<6>(s, d);
            break;
        }
      });
}

Index compaction_order(Backend& b, View<const std::int32_t> remove_flags, Index* order,
                       Index* scan) {
  const Index n = remove_flags.size;
  if (n == 0) return 0;
  const std::int32_t* flags = remove_flags.data;
  parallel_for(
      b, n, SOLVO_LAMBDA(Index i) { scan[i] = flags[i] == 0 ? 1 : 0; });
  const Index kept = transform_reduce(
      b, n, Index(0), SOLVO_LAMBDA(Index i) { return scan[i]; }, Plus{});
  exclusive_scan(b, scan, scan, n);
  parallel_for(
      b, n, SOLVO_LAMBDA(Index i) {
        if (flags[i] == 0) order[scan[i]] = i;
      });
  return kept;
}

void fill_sequence(Backend& b, View<std::int32_t> values, std::int32_t first) {
  std::int32_t* v = values.data;
  parallel_for(
      b, values.size, SOLVO_LAMBDA(Index i) { v[i] = first + i; });
}

void fill_value(Backend& b, View<std::int32_t> values, std::int32_t value) {
  std::int32_t* v = values.data;
  parallel_for(
      b, values.size, SOLVO_LAMBDA(Index i) { v[i] = value; });
}

Index first_non_finite_vec3(Backend& b, View<const Vec3> x) {
  const Vec3* p = x.data;
  const Index n = x.size;
  return transform_reduce(
      b, n, n, SOLVO_LAMBDA(Index i)->Index { return isfinite(p[i]) ? n : i; }, Min{});
}

SOLVO_KERNELS_END
