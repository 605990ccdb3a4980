#pragma once
// The atomic operations kernels may use, the same on every backend: a compare-and-swap, a
// minimum, an addition, a load and a store of an Index, and a maximum of a 64-bit key, relaxed
// (no ordering beyond the location itself). Under nvcc's device pass they are CUDA's atomics
// and volatile accesses; on the host GCC's __atomic builtins, so that concurrent OpenMP
// threads have no data race.
#include "solvo/config.hpp"

namespace solvo {

namespace detail {
/// Host: stores `value` while it comes before *address in the order `before` (a CAS loop);
/// returns the value found before.
template <class T, class Before>
inline T host_atomic_replace_while(T* address, T value, Before before) {
  T seen = __atomic_load_n(address, __ATOMIC_RELAXED);
  while (before(value, seen) && !__atomic_compare_exchange_n(address, &seen, value, true,
                                                             __ATOMIC_RELAXED, __ATOMIC_RELAXED)) {
  }
  return seen;
}
}  // namespace detail

/// If *address == expected, stores desired; returns the value found either way.
SOLVO_HD SOLVO_INLINE Index atomic_cas(Index* address, Index expected, Index desired) {
#if defined(__CUDA_ARCH__)
  return atomicCAS(address, expected, desired);
#else
  __atomic_compare_exchange_n(address, &expected, desired, false, __ATOMIC_RELAXED,
                              __ATOMIC_RELAXED);
  return expected;
#endif
}

/// *address = min(*address, value); returns the value found before.
SOLVO_HD SOLVO_INLINE Index atomic_min(Index* address, Index value) {
#if defined(__CUDA_ARCH__)
  return atomicMin(address, value);
#else
  return detail::host_atomic_replace_while(address, value, [](Index a, Index b) { return a < b; });
#endif
}

/// *address += value; returns the value found before.
SOLVO_HD SOLVO_INLINE Index atomic_add(Index* address, Index value) {
#if defined(__CUDA_ARCH__)
  return atomicAdd(address, value);
#else
  return __atomic_fetch_add(address, value, __ATOMIC_RELAXED);
#endif
}

/// *address += value for a Real (float, or double with SOLVO_DOUBLE); the order in which
/// concurrent additions round is not fixed.
SOLVO_HD SOLVO_INLINE void atomic_add(Real* address, Real value) {
#if defined(__CUDA_ARCH__)
  atomicAdd(address, value);
#else
  Real seen;
  __atomic_load(address, &seen, __ATOMIC_RELAXED);
  Real sum = seen + value;
  while (!__atomic_compare_exchange(address, &seen, &sum, true, __ATOMIC_RELAXED, __ATOMIC_RELAXED))
    sum = seen + value;
#endif
}

/// *address = max(*address, value) for a 64-bit key.
SOLVO_HD SOLVO_INLINE void atomic_max(unsigned long long* address, unsigned long long value) {
#if defined(__CUDA_ARCH__)
  atomicMax(address, value);
#else
  detail::host_atomic_replace_while(
      address, value, [](unsigned long long a, unsigned long long b) { return a > b; });
#endif
}

SOLVO_HD SOLVO_INLINE Index atomic_load(const Index* address) {
#if defined(__CUDA_ARCH__)
  return *static_cast<const volatile Index*>(address);
#else
  return __atomic_load_n(address, __ATOMIC_RELAXED);
#endif
}

SOLVO_HD SOLVO_INLINE void atomic_store(Index* address, Index value) {
#if defined(__CUDA_ARCH__)
  *static_cast<volatile Index*>(address) = value;
#else
  __atomic_store_n(address, value, __ATOMIC_RELAXED);
#endif
}

}  // namespace solvo
