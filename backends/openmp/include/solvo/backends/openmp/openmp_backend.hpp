#pragma once
// The reference backend: host memory, OpenMP threads. With one thread it is the oracle
// that every other backend is tested against.
#include "solvo/backend.hpp"

namespace solvo::openmp {

class OpenMPBackend final : public Backend {
 public:
  explicit OpenMPBackend(int threads);
  ~OpenMPBackend() override { release_scratch(); }
  BackendKind kind() const override { return BackendKind::openmp; }
  std::string description() const override;
  void* allocate(std::size_t bytes) override;
  void deallocate(void* ptr) noexcept override;
  void copy_to_host(void* host_dst, const void* src, std::size_t bytes) override;
  void copy_from_host(void* dst, const void* host_src, std::size_t bytes) override;
  void copy(void* dst, const void* src, std::size_t bytes) override;
  void fill_zero(void* dst, std::size_t bytes) override;
  void synchronize() override {}
  std::unique_ptr<ReadBack> read_back(std::size_t bytes) override;

  int threads() const { return threads_; }

 private:
  int threads_;
};

inline int threads_of(Backend& b) {
  return static_cast<OpenMPBackend&>(b).threads();
}

}  // namespace solvo::openmp
