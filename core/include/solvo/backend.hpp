#pragma once
// The backend contract. A Backend owns memory and runs kernels; the core and the plugins
// only see this interface plus the kernel entry points of kernel.hpp. Memory returned by
// allocate() lives where the backend computes: host memory for OpenMP, device memory
// for CUDA.
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace solvo {

enum class BackendKind { openmp, cuda };

/// A copy to host memory that waits only for the work queued before it. start() queues the
/// copy behind the work queued so far and returns at once; wait() blocks until that copy is
/// done (not the work queued after start()) and returns the bytes, valid until the next
/// start(). The host can so read a result one step late without draining the GPU's queue.
class ReadBack {
 public:
  virtual ~ReadBack() = default;
  virtual void start(const void* src) = 0;
  virtual const void* wait() = 0;
};

const char* to_string(BackendKind kind);

class Backend {
 public:
  virtual ~Backend() = default;
  Backend() = default;
  Backend(const Backend&) = delete;
  Backend& operator=(const Backend&) = delete;

  virtual BackendKind kind() const = 0;
  /// A human-readable description, e.g. "openmp (2 threads)" or "cuda (NVIDIA H100, sm_90)".
  virtual std::string description() const = 0;

  virtual void* allocate(std::size_t bytes) = 0;
  virtual void deallocate(void* ptr) noexcept = 0;
  virtual void copy_to_host(void* host_dst, const void* src, std::size_t bytes) = 0;
  virtual void copy_from_host(void* dst, const void* host_src, std::size_t bytes) = 0;
  virtual void copy(void* dst, const void* src, std::size_t bytes) = 0;
  virtual void fill_zero(void* dst, std::size_t bytes) = 0;
  /// Waits until all queued work is done (a no-op on OpenMP).
  virtual void synchronize() = 0;
  /// A read-back of `bytes` (CUDA: pinned memory, an asynchronous copy and an event; OpenMP:
  /// a plain copy).
  virtual std::unique_ptr<ReadBack> read_back(std::size_t bytes) = 0;

  /// Scratch memory for library primitives (CUB temporaries); grows, never shrinks.
  /// Valid only within one primitive call.
  void* scratch(std::size_t bytes);

  /// Memory held through allocate() (particle columns, grids, scratch), in bytes: now and
  /// the most at any time so far. What `solvo run` reports as bytes per particle.
  struct MemoryUse {
    std::size_t current = 0;
    std::size_t peak = 0;
  };
  MemoryUse memory_use() const;

 protected:
  /// Backends call these from allocate() and deallocate() (the accounting of memory_use()).
  void note_allocated(void* ptr, std::size_t bytes);
  void note_deallocated(void* ptr) noexcept;

  /// Derived destructors call this: the scratch is freed through their deallocate().
  void release_scratch() noexcept {
    scratch_.reset();
    scratch_bytes_ = 0;
  }

 private:
  struct ScratchDeleter {
    Backend* owner;
    void operator()(void* p) const noexcept { owner->deallocate(p); }
  };
  std::unique_ptr<void, ScratchDeleter> scratch_{nullptr, ScratchDeleter{this}};
  std::size_t scratch_bytes_ = 0;
  mutable std::mutex memory_mutex_;
  std::unordered_map<void*, std::size_t> held_;
  MemoryUse memory_;
};

struct BackendOptions {
  /// OpenMP threads; 0 means all available (OMP_NUM_THREADS or the core count).
  int threads = 0;
  /// CUDA device ordinal.
  int device = 0;
};

/// Creates a backend by name ("openmp" or "cuda"). Throws BackendUnavailable with the
/// reason when the backend is not compiled in or has no usable device; never falls back.
std::unique_ptr<Backend> make_backend(const std::string& name, const BackendOptions& options = {});

struct BackendStatus {
  std::string name;
  bool usable = false;
  std::string detail;  ///< description when usable, the reason when not
};

/// Every backend kind solvo can dispatch kernels to (BackendKind), whether compiled in and
/// usable here, with the reason when not.
std::vector<BackendStatus> backend_status();

/// What a backend library registers (SOLVO_REGISTER_BACKEND): the core knows the kinds of
/// backend that kernels are compiled for, never their implementations.
struct BackendEntry {
  BackendKind kind = BackendKind::openmp;
  /// Creates the backend, or throws BackendUnavailable with the reason.
  std::function<std::unique_ptr<Backend>(const BackendOptions&)> create;
  /// Empty when the backend can be created here, otherwise why not (no device, no driver).
  std::function<std::string()> unavailable_reason;
};
/// Adds a backend; registering the same kind again replaces nothing and is harmless.
void register_backend(BackendEntry entry);

}  // namespace solvo

/// Registers backend KIND (openmp or cuda) with a function returning its BackendEntry. Used
/// once per backend library, at file scope; the library's load runs it, and the generated
/// register_builtin_backends() (solvo/builtin_backends.hpp) calls it too, so that a static
/// link cannot drop it.
#define SOLVO_REGISTER_BACKEND(KIND, ENTRY)                            \
  void solvo_register_backend_##KIND() {                               \
    ::solvo::register_backend(ENTRY());                                \
  }                                                                    \
  [[maybe_unused]] static const bool solvo_backend_registered_##KIND = \
      (solvo_register_backend_##KIND(), true);
