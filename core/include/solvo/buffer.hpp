#pragma once
// Owning arrays in a backend's memory. RawBuffer holds bytes; Buffer<T> a typed array
// with host transfer helpers.
#include <cstddef>
#include <utility>
#include <vector>

#include "solvo/backend.hpp"
#include "solvo/view.hpp"

namespace solvo {

class RawBuffer {
 public:
  RawBuffer() = default;
  RawBuffer(Backend& backend, std::size_t bytes)
      : backend_(&backend), data_(backend.allocate(bytes)), bytes_(bytes) {}
  ~RawBuffer() { release(); }
  RawBuffer(RawBuffer&& o) noexcept { swap(o); }
  RawBuffer& operator=(RawBuffer&& o) noexcept {
    RawBuffer(std::move(o)).swap(*this);
    return *this;
  }
  RawBuffer(const RawBuffer&) = delete;
  RawBuffer& operator=(const RawBuffer&) = delete;

  void swap(RawBuffer& o) noexcept {
    std::swap(backend_, o.backend_);
    std::swap(data_, o.data_);
    std::swap(bytes_, o.bytes_);
  }
  void* data() const { return data_; }
  std::size_t bytes() const { return bytes_; }
  /// Makes room for at least `bytes`; the old contents are lost when it grows.
  void ensure(Backend& backend, std::size_t bytes) {
    if (bytes > bytes_ || backend_ != &backend) RawBuffer(backend, bytes).swap(*this);
  }

 private:
  void release() noexcept {
    if (backend_ && data_) backend_->deallocate(data_);
    data_ = nullptr;
  }
  Backend* backend_ = nullptr;
  void* data_ = nullptr;
  std::size_t bytes_ = 0;
};

template <class T>
class Buffer {
 public:
  Buffer() = default;
  Buffer(Backend& backend, Index size) { resize(backend, size); }
  Buffer(Backend& backend, const std::vector<T>& host) { upload(backend, host); }

  /// Replaces the contents with `host`, reusing the allocation when it is large enough.
  void upload(Backend& backend, const std::vector<T>& host) {
    resize(backend, Index(host.size()));
    if (!host.empty()) backend.copy_from_host(raw_.data(), host.data(), host.size() * sizeof(T));
  }

  /// Sets the size; contents are undefined after a resize that grows.
  void resize(Backend& backend, Index size) {
    backend_ = &backend;
    raw_.ensure(backend, std::size_t(size) * sizeof(T));
    size_ = size;
  }
  Index size() const { return size_; }
  T* data() const { return static_cast<T*>(raw_.data()); }
  View<T> view() const { return {data(), size_}; }

  std::vector<T> to_host() const {
    std::vector<T> out(static_cast<std::size_t>(size_));
    if (size_) backend_->copy_to_host(out.data(), data(), out.size() * sizeof(T));
    return out;
  }
  /// Copies one element to the host.
  T at(Index i) const {
    T value{};
    backend_->copy_to_host(&value, data() + i, sizeof(T));
    return value;
  }

 private:
  Backend* backend_ = nullptr;
  RawBuffer raw_;
  Index size_ = 0;
};

}  // namespace solvo
