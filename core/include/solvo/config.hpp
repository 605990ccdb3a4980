#pragma once
// Basic types shared by host code and kernels on every backend.
#include <cstdint>

#if defined(__CUDACC__)
#define SOLVO_HD __host__ __device__
#define SOLVO_INLINE __forceinline__
#else
#define SOLVO_HD
#define SOLVO_INLINE inline __attribute__((always_inline))
#endif

namespace solvo {

/// Particle state precision: single by default (GPU speed), double with -DSOLVO_DOUBLE=ON.
/// Sums that accumulate over many steps use `double` explicitly, whatever this is.
#if defined(SOLVO_USE_DOUBLE)
using Real = double;
#else
using Real = float;
#endif

/// Particle index. 32 bits: counts above 2^31 - 1 are rejected with an error.
using Index = std::int32_t;

}  // namespace solvo

/// A lambda that runs on every backend: `parallel_for(b, n, SOLVO_LAMBDA(Index i) {...})`.
#if defined(__CUDACC__)
#define SOLVO_LAMBDA [=] __host__ __device__
#else
#define SOLVO_LAMBDA [=]
#endif
