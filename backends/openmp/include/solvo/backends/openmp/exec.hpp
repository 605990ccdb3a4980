#pragma once
// OpenMP implementations of the backend primitives. Included only by the generated
// OpenMP translation units of kernel files (see cmake/SolvoKernels.cmake); plugin code
// calls parallel_for & co. from its kernel file and never writes a pragma itself.
//
// Every primitive uses a static partition of [0, n) into one contiguous chunk per thread,
// so results are reproducible for a given thread count and exact with one thread.
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <parallel/algorithm>
#include <utility>
#include <vector>

#include "solvo/backends/openmp/openmp_backend.hpp"
#include "solvo/functional.hpp"
#include "solvo/kernel.hpp"
#include "solvo/vec3.hpp"
#include "solvo/view.hpp"

namespace solvo::openmp {

/// The [begin, end) chunk of thread t of `threads` over n items.
inline std::pair<Index, Index> chunk(Index n, int t, int threads) {
  const std::int64_t b = std::int64_t(n) * t / threads;
  const std::int64_t e = std::int64_t(n) * (t + 1) / threads;
  return {Index(b), Index(e)};
}

/// Calls f(i) for every i in [0, n).
template <class F>
void parallel_for(Backend& b, Index n, const F& f) {
  const int threads = threads_of(b);
  if (threads == 1 || n < 2048) {
    for (Index i = 0; i < n; ++i) f(i);
    return;
  }
#pragma omp parallel for schedule(static) num_threads(threads)
  for (Index i = 0; i < n; ++i) f(i);
}

/// combine(init, map(0), map(1), ...), in a fixed order per thread count.
template <class T, class Map, class Combine>
T transform_reduce(Backend& b, Index n, T init, const Map& map, const Combine& combine) {
  const int threads = n < 2048 ? 1 : threads_of(b);
  std::vector<T> partial(threads, init);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const auto [begin, end] = chunk(n, t, omp_get_num_threads());
    T acc = init;
    for (Index i = begin; i < end; ++i) acc = combine(acc, map(i));
    partial[t] = acc;
  }
  T result = init;
  for (const T& p : partial) result = combine(result, p);
  return result;
}

/// transform_reduce into `out` (memory of this backend), for a ReadBack to pick up later.
template <class T, class Map, class Combine>
void transform_reduce_to(Backend& b, Index n, T init, const Map& map, const Combine& combine,
                         T* out) {
  *out = transform_reduce(b, n, init, map, combine);
}

/// out[i] = in[0] + ... + in[i-1]; out[0] = 0. `in` and `out` may be the same array.
/// std::exclusive_scan per chunk plus a pass of chunk offsets: libstdc++'s parallel
/// policies need TBB, which solvo does not otherwise use.
template <class T>
void exclusive_scan(Backend& b, const T* in, T* out, Index n) {
  const int threads = n < 65536 ? 1 : threads_of(b);
  if (threads == 1) {
    std::exclusive_scan(in, in + n, out, T(0));
    return;
  }
  std::vector<T> chunk_sum(threads + 1, T(0));
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const auto [begin, end] = chunk(n, t, omp_get_num_threads());
    T last = end > begin ? in[end - 1] : T(0);
    std::exclusive_scan(in + begin, in + end, out + begin, T(0));
    chunk_sum[t + 1] = end > begin ? out[end - 1] + last : T(0);
#pragma omp barrier
#pragma omp single
    std::inclusive_scan(chunk_sum.begin(), chunk_sum.end(), chunk_sum.begin());
    const T offset = chunk_sum[t];
    for (Index i = begin; i < end; ++i) out[i] += offset;
  }
}

/// Sorts (keys, values) pairs by key, stably (libstdc++ parallel mode's stable_sort).
inline void sort_by_key(Backend& b, std::uint32_t* keys, Index* values, Index n) {
  std::vector<std::pair<std::uint32_t, Index>> pairs(n);
  parallel_for(b, n, [&](Index i) { pairs[i] = {keys[i], values[i]}; });
  const auto by_key = [](const auto& l, const auto& r) { return l.first < r.first; };
  if (threads_of(b) == 1) {
    std::stable_sort(pairs.begin(), pairs.end(), by_key);
  } else {
    __gnu_parallel::stable_sort(pairs.begin(), pairs.end(), by_key);
  }
  parallel_for(b, n, [&](Index i) {
    keys[i] = pairs[i].first;
    values[i] = pairs[i].second;
  });
}

/// Stable counting sort of the indices [0, n) by key (Hoetzlein 2014): `order` lists the
/// indices bin by bin, `bin_start` (bins + 1 entries) where each bin's run begins. Each
/// thread counts its own chunk into its own histogram, so the result is the same for every
/// thread count, and no atomics are needed.
inline void counting_sort(Backend& b, const std::uint32_t* keys, Index n, std::uint32_t bins,
                          Index* bin_start, Index* order) {
  // Per-thread histograms only pay off while they are small next to the particle count.
  int threads = threads_of(b);
  while (threads > 1 && std::int64_t(threads) * bins > 4 * std::int64_t(n)) --threads;
  if (n < 4096) threads = 1;
  // Each thread's histogram on cache lines of its own: with few bins (a key per rigid body)
  // the threads' counters would otherwise share a line and every increment bounce it.
  const std::size_t stride = (std::size_t(bins) + 15) / 16 * 16;
  const std::size_t hist_bytes = std::size_t(threads) * stride * sizeof(Index);
  Index* hist = static_cast<Index*>(b.scratch(hist_bytes));
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    Index* mine = hist + std::size_t(t) * stride;
    std::fill(mine, mine + bins, Index(0));
    const auto [begin, end] = chunk(n, t, omp_get_num_threads());
    for (Index i = begin; i < end; ++i) ++mine[keys[i]];
#pragma omp barrier
      // Per bin: the bin's total, and each thread's offset within the bin.
#pragma omp for schedule(static)
    for (std::int64_t c = 0; c < std::int64_t(bins); ++c) {
      Index running = 0;
      for (int u = 0; u < threads; ++u) {
        Index& h = hist[std::size_t(u) * stride + std::size_t(c)];
        const Index count = h;
        h = running;
        running += count;
      }
      bin_start[c] = running;
    }
  }
  bin_start[bins] = 0;
  exclusive_scan(b, bin_start, bin_start, Index(bins) + 1);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    Index* mine = hist + std::size_t(t) * stride;
    const auto [begin, end] = chunk(n, t, omp_get_num_threads());
    for (Index i = begin; i < end; ++i) {
      const std::uint32_t k = keys[i];
      order[bin_start[k] + mine[k]++] = i;
    }
  }
}

}  // namespace solvo::openmp
