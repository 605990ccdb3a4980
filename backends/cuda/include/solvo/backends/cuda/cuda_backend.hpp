#pragma once
// The CUDA backend: device memory, kernels on the default stream, CUB for scans, sorts and
// reductions. Created only through make_backend("cuda"), which checks for a device.
#include <memory>
#include <string>

#include "solvo/backend.hpp"

namespace solvo::cuda {

class CudaBackend final : public Backend {
 public:
  explicit CudaBackend(int device);
  ~CudaBackend() override { release_scratch(); }
  BackendKind kind() const override { return BackendKind::cuda; }
  std::string description() const override { return description_; }
  void* allocate(std::size_t bytes) override;
  void deallocate(void* ptr) noexcept override;
  void copy_to_host(void* host_dst, const void* src, std::size_t bytes) override;
  void copy_from_host(void* dst, const void* host_src, std::size_t bytes) override;
  void copy(void* dst, const void* src, std::size_t bytes) override;
  void fill_zero(void* dst, std::size_t bytes) override;
  void synchronize() override;
  std::unique_ptr<ReadBack> read_back(std::size_t bytes) override;

 private:
  int device_;
  std::string description_;
};

/// Creates the backend, or throws BackendUnavailable with the reason (no driver, no device).
std::unique_ptr<Backend> make_cuda_backend(int device);
/// Empty when a device is usable, otherwise why not.
std::string cuda_unavailable_reason();

}  // namespace solvo::cuda
