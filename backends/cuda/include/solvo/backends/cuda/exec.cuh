#pragma once
// CUDA implementations of the backend primitives, with the same signatures as the OpenMP
// ones (backends/openmp/.../exec.hpp). Included only by generated .cu translation units
// of kernel files.
#include <cuda_runtime.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/iterator/transform_iterator.h>

#include <cstdint>
#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_reduce.cuh>
#include <cub/device/device_scan.cuh>

#include "solvo/backends/cuda/check.cuh"
#include "solvo/functional.hpp"
#include "solvo/kernel.hpp"
#include "solvo/vec3.hpp"
#include "solvo/view.hpp"

namespace solvo::cuda {

template <class F>
__global__ void parallel_for_kernel(Index n, F f) {
  const Index i = Index(blockIdx.x) * Index(blockDim.x) + Index(threadIdx.x);
  if (i < n) f(i);
}

/// Calls f(i) for every i in [0, n), one GPU thread each.
template <class F>
void parallel_for(Backend&, Index n, const F& f) {
  if (n <= 0) return;
  constexpr int block = 256;
  parallel_for_kernel<<<(n + block - 1) / block, block>>>(n, f);
  check(cudaGetLastError(), "parallel_for launch");
}

template <class Map, class T>
struct MapToValue {
  Map map;
  SOLVO_HD T operator()(Index i) const { return T(map(i)); }
};

namespace detail {
/// Queues combine(init, map(0), map(1), ...) with cub::DeviceReduce (n > 0) into `out`, or,
/// with `out` null, into scratch memory behind the reduction's temporaries; returns where the
/// result will be. Nothing waits.
template <class T, class Map, class Combine>
T* queue_reduce(Backend& b, Index n, T init, const Map& map, const Combine& combine, T* out) {
  auto values =
      thrust::make_transform_iterator(thrust::counting_iterator<Index>(0), MapToValue<Map, T>{map});
  std::size_t temp_bytes = 0;
  check(cub::DeviceReduce::Reduce(nullptr, temp_bytes, values, static_cast<T*>(nullptr), n, combine,
                                  init),
        "reduce (size query)");
  const std::size_t result_at = (temp_bytes + 15) / 16 * 16;
  auto* scratch = static_cast<unsigned char*>(b.scratch(out ? temp_bytes : result_at + sizeof(T)));
  if (!out) out = reinterpret_cast<T*>(scratch + result_at);
  check(cub::DeviceReduce::Reduce(scratch, temp_bytes, values, out, n, combine, init), "reduce");
  return out;
}
}  // namespace detail

/// combine(init, map(0), map(1), ...) with cub::DeviceReduce into `out` (device memory),
/// queued: nothing waits, a ReadBack picks the result up later.
template <class T, class Map, class Combine>
void transform_reduce_to(Backend& b, Index n, T init, const Map& map, const Combine& combine,
                         T* out) {
  if (n <= 0) {
    check(cudaMemcpyAsync(out, &init, sizeof(T), cudaMemcpyHostToDevice), "reduce of nothing");
    return;
  }
  detail::queue_reduce(b, n, init, map, combine, out);
}

/// combine(init, map(0), map(1), ...) with cub::DeviceReduce; returns to the host.
template <class T, class Map, class Combine>
T transform_reduce(Backend& b, Index n, T init, const Map& map, const Combine& combine) {
  if (n <= 0) return init;
  const T* result = detail::queue_reduce(b, n, init, map, combine, static_cast<T*>(nullptr));
  T host{};
  check(cudaMemcpy(&host, result, sizeof(T), cudaMemcpyDeviceToHost), "reduce result copy");
  return host;
}

/// out[i] = in[0] + ... + in[i-1], with cub::DeviceScan. `in` and `out` may alias.
template <class T>
void exclusive_scan(Backend& b, const T* in, T* out, Index n) {
  if (n <= 0) return;
  std::size_t temp_bytes = 0;
  check(cub::DeviceScan::ExclusiveSum(nullptr, temp_bytes, in, out, n), "scan (size query)");
  check(cub::DeviceScan::ExclusiveSum(b.scratch(temp_bytes), temp_bytes, in, out, n), "scan");
}

/// Stable sort of (keys, values) by key with cub::DeviceRadixSort.
inline void sort_by_key(Backend& b, std::uint32_t* keys, Index* values, Index n) {
  if (n <= 1) return;
  // CUB sorts out of place; the second half of each double buffer lives in scratch.
  const std::size_t key_bytes = std::size_t(n) * sizeof(std::uint32_t);
  const std::size_t value_bytes = std::size_t(n) * sizeof(Index);
  std::size_t temp_bytes = 0;
  cub::DoubleBuffer<std::uint32_t> k(keys, nullptr);
  cub::DoubleBuffer<Index> v(values, nullptr);
  check(cub::DeviceRadixSort::SortPairs(nullptr, temp_bytes, k, v, n), "sort (size query)");
  const std::size_t offset = (temp_bytes + 255) / 256 * 256;
  auto* scratch = static_cast<unsigned char*>(b.scratch(offset + key_bytes + value_bytes + 256));
  k = cub::DoubleBuffer<std::uint32_t>(keys, reinterpret_cast<std::uint32_t*>(scratch + offset));
  v = cub::DoubleBuffer<Index>(
      values, reinterpret_cast<Index*>(scratch + offset + (key_bytes + 255) / 256 * 256));
  check(cub::DeviceRadixSort::SortPairs(scratch, temp_bytes, k, v, n), "sort");
  if (k.Current() != keys) {
    check(cudaMemcpyAsync(keys, k.Current(), key_bytes, cudaMemcpyDeviceToDevice), "sort copy");
    check(cudaMemcpyAsync(values, v.Current(), value_bytes, cudaMemcpyDeviceToDevice), "sort copy");
  }
}

/// Counting sort of the indices [0, n) by key (Hoetzlein 2014): atomics count each bin
/// and hand out slots, a CUB scan turns counts into starts, a scatter places the indices.
/// The order within a bin depends on the atomics' order, so it may vary from run to run.
inline void counting_sort(Backend& b, const std::uint32_t* keys, Index n, std::uint32_t bins,
                          Index* bin_start, Index* order) {
  const Index size = Index(bins) + 1;
  std::size_t scan_bytes = 0;
  check(cub::DeviceScan::ExclusiveSum(nullptr, scan_bytes, bin_start, bin_start, size),
        "counting sort (size query)");
  const std::size_t slot_bytes = (std::size_t(n) * sizeof(Index) + 255) / 256 * 256;
  auto* scratch = static_cast<unsigned char*>(b.scratch(slot_bytes + scan_bytes));
  Index* slot = reinterpret_cast<Index*>(scratch);
  check(cudaMemsetAsync(bin_start, 0, std::size_t(size) * sizeof(Index)), "counting sort clear");
  parallel_for(b, n, [=] __device__(Index i) { slot[i] = atomicAdd(&bin_start[keys[i]], 1); });
  check(cub::DeviceScan::ExclusiveSum(scratch + slot_bytes, scan_bytes, bin_start, bin_start, size),
        "counting sort scan");
  parallel_for(b, n, [=] __device__(Index i) { order[bin_start[keys[i]] + slot[i]] = i; });
}

}  // namespace solvo::cuda
