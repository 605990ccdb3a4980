#pragma once
// Kernels are written once. A kernel file (name.kernels.inl) holds the entry points
// between SOLVO_KERNELS_BEGIN and SOLVO_KERNELS_END; solvo_add_kernels() compiles it once
// per backend, where SOLVO_BACKEND is `openmp` or `cuda` and parallel_for, transform_reduce,
// exclusive_scan, sort_by_key and gather come from that backend's exec header.
//
// Host code declares the entry points once with SOLVO_DECLARE_KERNEL(return type, name, (params))
// and calls them with SOLVO_RUN_KERNEL(backend, name, args...), which picks the backend's version
// at run time. A backend that is not compiled in has no definitions; calling into it throws
// BackendUnavailable naming the kernel, file and line.
#include <string>

#include "solvo/backend.hpp"
#include "solvo/error.hpp"

#define SOLVO_KERNELS_BEGIN \
  namespace solvo {         \
  namespace SOLVO_BACKEND {
#define SOLVO_KERNELS_END \
  }                       \
  }

namespace solvo::detail {
[[noreturn]] void cuda_not_compiled(const char* kernel, const char* file, int line);
}

#if defined(SOLVO_WITH_CUDA)
#define SOLVO_DECLARE_KERNEL(ret, name, params) \
  namespace solvo {                             \
  namespace openmp {                            \
  ret name params;                              \
  }                                             \
  namespace cuda {                              \
  ret name params;                              \
  }                                             \
  }
#define SOLVO_DETAIL_CUDA_CALL(name, ...) ::solvo::cuda::name(__VA_ARGS__)
#else
#define SOLVO_DECLARE_KERNEL(ret, name, params) \
  namespace solvo {                             \
  namespace openmp {                            \
  ret name params;                              \
  }                                             \
  }
#define SOLVO_DETAIL_CUDA_CALL(name, ...)                         \
  (::solvo::detail::cuda_not_compiled(#name, __FILE__, __LINE__), \
   ::solvo::openmp::name(__VA_ARGS__))
#endif

/// Runs kernel `name` on `backend` (a solvo::Backend&, passed on as the first argument)
/// and yields what the kernel returns.
#define SOLVO_RUN_KERNEL(backend, name, ...)                      \
  ([&](::solvo::Backend& solvo_b_) {                              \
    if (solvo_b_.kind() == ::solvo::BackendKind::cuda)            \
      return SOLVO_DETAIL_CUDA_CALL(name, solvo_b_, __VA_ARGS__); \
    return ::solvo::openmp::name(solvo_b_, __VA_ARGS__);          \
  }(backend))
