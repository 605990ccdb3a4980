#include "solvo/backend.hpp"

#include <algorithm>
#include <string>

#include "solvo/backends/openmp/openmp_backend.hpp"
#include "solvo/error.hpp"
#include "solvo/kernel.hpp"
#if defined(SOLVO_WITH_CUDA)
#include "solvo/backends/cuda/cuda_backend.hpp"
#endif

namespace solvo {

const char* to_string(BackendKind kind) {
  switch (kind) {
    case BackendKind::openmp:
      return "openmp";
    case BackendKind::cuda:
      return "cuda";
  }
  return "?";
}

void* Backend::scratch(std::size_t bytes) {
  if (bytes > scratch_bytes_ || !scratch_) {
    const std::size_t grown = std::max(bytes, scratch_bytes_ + scratch_bytes_ / 2);
    scratch_.reset();
    scratch_bytes_ = 0;
    scratch_.reset(allocate(std::max<std::size_t>(grown, 256)));
    scratch_bytes_ = std::max<std::size_t>(grown, 256);
  }
  return scratch_.get();
}

namespace {
constexpr const char* cuda_not_compiled_reason =
    "not compiled into this build (configure with the cuda preset, or -DSOLVO_WITH_CUDA=ON)";
}

std::unique_ptr<Backend> make_backend(const std::string& name, const BackendOptions& options) {
  if (name == "openmp") return std::make_unique<openmp::OpenMPBackend>(options.threads);
  if (name == "cuda") {
#if defined(SOLVO_WITH_CUDA)
    return cuda::make_cuda_backend(options.device);
#else
    throw BackendUnavailable(std::string("cuda backend: ") + cuda_not_compiled_reason);
#endif
  }
  throw Error("unknown backend '" + name + "'; backends are: openmp, cuda");
}

std::vector<BackendStatus> backend_status() {
  std::vector<BackendStatus> out;
  out.push_back({"openmp", true, openmp::OpenMPBackend(0).description()});
#if defined(SOLVO_WITH_CUDA)
  const std::string reason = cuda::cuda_unavailable_reason();
  if (reason.empty()) {
    out.push_back({"cuda", true, cuda::make_cuda_backend(0)->description()});
  } else {
    out.push_back({"cuda", false, "compiled in, but " + reason});
  }
#else
  out.push_back({"cuda", false, cuda_not_compiled_reason});
#endif
  return out;
}

namespace detail {
void cuda_not_compiled(const char* kernel, const char* file, int line) {
  throw BackendUnavailable(std::string("kernel '") + kernel +
                           "' called on the cuda backend, which is " + cuda_not_compiled_reason +
                           " (" + file + ":" + std::to_string(line) + ")");
}
}  // namespace detail

}  // namespace solvo
