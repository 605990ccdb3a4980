#pragma once
// The atomic operations kernels may use, the same on every backend: a compare-and-swap, a
// minimum and a load of an Index, relaxed (no ordering beyond the location itself). Under nvcc's
// device pass they are CUDA's atomicCAS and a volatile load; on the host GCC's __atomic
// builtins, so that concurrent OpenMP threads have no data race.
#include "solvo/config.hpp"

namespace solvo {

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
  Index seen = __atomic_load_n(address, __ATOMIC_RELAXED);
  while (value < seen && !__atomic_compare_exchange_n(address, &seen, value, true, __ATOMIC_RELAXED,
                                                      __ATOMIC_RELAXED)) {
  }
  return seen;
#endif
}

SOLVO_HD SOLVO_INLINE Index atomic_load(const Index* address) {
#if defined(__CUDA_ARCH__)
  return *static_cast<const volatile Index*>(address);
#else
  return __atomic_load_n(address, __ATOMIC_RELAXED);
#endif
}

}  // namespace solvo
