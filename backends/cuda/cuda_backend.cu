#include <cuda_runtime.h>

#include <string>

#include "solvo/backends/cuda/check.cuh"
#include "solvo/backends/cuda/cuda_backend.hpp"

namespace solvo::cuda {

std::string cuda_unavailable_reason() {
  int count = 0;
  const cudaError_t status = cudaGetDeviceCount(&count);
  if (status != cudaSuccess) {
    cudaGetLastError();  // clear the sticky error so later calls are not poisoned
    return std::string("no usable CUDA device: ") + cudaGetErrorString(status);
  }
  if (count == 0) return "no CUDA device found";
  return {};
}

std::unique_ptr<Backend> make_cuda_backend(int device) {
  if (const std::string reason = cuda_unavailable_reason(); !reason.empty())
    throw BackendUnavailable("cuda backend: " + reason);
  return std::make_unique<CudaBackend>(device);
}

CudaBackend::CudaBackend(int device) : device_(device) {
  int count = 0;
  check(cudaGetDeviceCount(&count), "device count");
  if (device < 0 || device >= count)
    throw BackendUnavailable("cuda backend: device " + std::to_string(device) +
                             " does not exist (" + std::to_string(count) + " device(s) found)");
  check(cudaSetDevice(device), "set device");
  cudaDeviceProp prop{};
  check(cudaGetDeviceProperties(&prop, device), "device properties");
  description_ = std::string("cuda (") + prop.name + ", sm_" + std::to_string(prop.major) +
                 std::to_string(prop.minor) + ")";
}

void* CudaBackend::allocate(std::size_t bytes) {
  if (bytes == 0) return nullptr;
  void* p = nullptr;
  check(cudaMalloc(&p, bytes), ("allocating " + std::to_string(bytes) + " bytes").c_str());
  note_allocated(p, bytes);
  return p;
}

void CudaBackend::deallocate(void* ptr) noexcept {
  note_deallocated(ptr);
  if (ptr) cudaFree(ptr);
}

void CudaBackend::copy_to_host(void* host_dst, const void* src, std::size_t bytes) {
  if (bytes) check(cudaMemcpy(host_dst, src, bytes, cudaMemcpyDeviceToHost), "copy to host");
}
void CudaBackend::copy_from_host(void* dst, const void* host_src, std::size_t bytes) {
  if (bytes) check(cudaMemcpy(dst, host_src, bytes, cudaMemcpyHostToDevice), "copy from host");
}
void CudaBackend::copy(void* dst, const void* src, std::size_t bytes) {
  if (bytes) check(cudaMemcpyAsync(dst, src, bytes, cudaMemcpyDeviceToDevice), "device copy");
}
void CudaBackend::fill_zero(void* dst, std::size_t bytes) {
  if (bytes) check(cudaMemsetAsync(dst, 0, bytes), "fill");
}
void CudaBackend::synchronize() {
  check(cudaDeviceSynchronize(), "synchronize");
}

namespace {
/// Pinned host memory, an asynchronous copy on the default stream (behind the work queued so
/// far, ahead of the work queued later) and an event to wait for that copy alone.
class PinnedCopy final : public ReadBack {
 public:
  explicit PinnedCopy(std::size_t bytes) : bytes_(bytes) {
    check(cudaMallocHost(&host_, bytes_ ? bytes_ : 1), "pinned read-back memory");
    if (const cudaError_t e = cudaEventCreateWithFlags(&done_, cudaEventDisableTiming);
        e != cudaSuccess) {
      cudaFreeHost(host_);
      check(e, "read-back event");
    }
  }
  ~PinnedCopy() override {
    cudaEventDestroy(done_);
    cudaFreeHost(host_);
  }
  PinnedCopy(const PinnedCopy&) = delete;
  PinnedCopy& operator=(const PinnedCopy&) = delete;
  void start(const void* src) override {
    if (bytes_) check(cudaMemcpyAsync(host_, src, bytes_, cudaMemcpyDeviceToHost), "read-back");
    check(cudaEventRecord(done_), "read-back event record");
  }
  const void* wait() override {
    check(cudaEventSynchronize(done_), "read-back wait");
    return host_;
  }

 private:
  std::size_t bytes_;
  void* host_ = nullptr;
  cudaEvent_t done_{};
};
}  // namespace

std::unique_ptr<ReadBack> CudaBackend::read_back(std::size_t bytes) {
  return std::make_unique<PinnedCopy>(bytes);
}

}  // namespace solvo::cuda

namespace {
solvo::BackendEntry cuda_entry() {
  return {solvo::BackendKind::cuda,
          [](const solvo::BackendOptions& o) { return solvo::cuda::make_cuda_backend(o.device); },
          [] { return solvo::cuda::cuda_unavailable_reason(); }};
}
}  // namespace

SOLVO_REGISTER_BACKEND(cuda, cuda_entry)
