#include "solvo/backends/openmp/openmp_backend.hpp"

#include <omp.h>

#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include "solvo/error.hpp"

namespace solvo::openmp {

OpenMPBackend::OpenMPBackend(int threads)
    : threads_(threads > 0 ? threads : omp_get_max_threads()) {
  if (threads < 0)
    throw Error("openmp backend: threads must be >= 0, got " + std::to_string(threads));
}

std::string OpenMPBackend::description() const {
  return "openmp (" + std::to_string(threads_) + (threads_ == 1 ? " thread)" : " threads)");
}

void* OpenMPBackend::allocate(std::size_t bytes) {
  if (bytes == 0) return nullptr;
  // 64-byte alignment: cache lines and vector loads.
  void* p = std::aligned_alloc(64, (bytes + 63) / 64 * 64);
  if (!p)
    throw Error("openmp backend: out of memory allocating " + std::to_string(bytes) + " bytes");
  note_allocated(p, bytes);
  return p;
}

void OpenMPBackend::deallocate(void* ptr) noexcept {
  note_deallocated(ptr);
  std::free(ptr);
}

void OpenMPBackend::copy_to_host(void* host_dst, const void* src, std::size_t bytes) {
  if (bytes) std::memcpy(host_dst, src, bytes);
}
void OpenMPBackend::copy_from_host(void* dst, const void* host_src, std::size_t bytes) {
  if (bytes) std::memcpy(dst, host_src, bytes);
}
void OpenMPBackend::copy(void* dst, const void* src, std::size_t bytes) {
  if (bytes) std::memmove(dst, src, bytes);
}
void OpenMPBackend::fill_zero(void* dst, std::size_t bytes) {
  if (bytes) std::memset(dst, 0, bytes);
}

namespace {
/// Host memory is where the OpenMP backend computes: the copy is done when start() returns.
class HostCopy final : public ReadBack {
 public:
  explicit HostCopy(std::size_t bytes) : data_(bytes) {}
  void start(const void* src) override {
    if (!data_.empty()) std::memcpy(data_.data(), src, data_.size());
  }
  const void* wait() override { return data_.data(); }

 private:
  std::vector<unsigned char> data_;
};
}  // namespace

std::unique_ptr<ReadBack> OpenMPBackend::read_back(std::size_t bytes) {
  return std::make_unique<HostCopy>(bytes);
}

}  // namespace solvo::openmp

namespace {
solvo::BackendEntry openmp_entry() {
  return {solvo::BackendKind::openmp,
          [](const solvo::BackendOptions& o) -> std::unique_ptr<solvo::Backend> {
            return std::make_unique<solvo::openmp::OpenMPBackend>(o.threads);
          },
          {}};
}
}  // namespace

SOLVO_REGISTER_BACKEND(openmp, openmp_entry)
