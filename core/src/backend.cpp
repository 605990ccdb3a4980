#include "solvo/backend.hpp"

#include <algorithm>
#include <array>
#include <mutex>
#include <string>

#include "solvo/error.hpp"
#include "solvo/kernel.hpp"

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

Backend::MemoryUse Backend::memory_use() const {
  const std::lock_guard<std::mutex> lock(memory_mutex_);
  return memory_;
}

void Backend::note_allocated(void* ptr, std::size_t bytes) {
  if (!ptr) return;
  const std::lock_guard<std::mutex> lock(memory_mutex_);
  held_[ptr] = bytes;
  memory_.current += bytes;
  memory_.peak = std::max(memory_.peak, memory_.current);
}

void Backend::note_deallocated(void* ptr) noexcept {
  if (!ptr) return;
  const std::lock_guard<std::mutex> lock(memory_mutex_);
  if (const auto it = held_.find(ptr); it != held_.end()) {
    memory_.current -= it->second;
    held_.erase(it);
  }
}

namespace {

constexpr std::array<BackendKind, 2> all_kinds{BackendKind::openmp, BackendKind::cuda};

/// The backends registered so far, by kind (slots empty until a backend library registers).
struct BackendTable {
  std::mutex mutex;
  std::array<BackendEntry, all_kinds.size()> entries;
  std::array<bool, all_kinds.size()> present{};
};
BackendTable& table() {
  static BackendTable t;
  return t;
}

std::string not_compiled(BackendKind kind) {
  std::string text = std::string(to_string(kind)) + " backend: not compiled into this build";
  if (kind == BackendKind::cuda)
    text += " (configure with the cuda preset, or -DSOLVO_WITH_CUDA=ON)";
  return text;
}

const BackendEntry* find_entry(BackendKind kind) {
  auto& t = table();
  std::lock_guard<std::mutex> lock(t.mutex);
  return t.present[std::size_t(kind)] ? &t.entries[std::size_t(kind)] : nullptr;
}

}  // namespace

void register_backend(BackendEntry entry) {
  auto& t = table();
  std::lock_guard<std::mutex> lock(t.mutex);
  const auto k = std::size_t(entry.kind);
  if (t.present[k]) return;
  t.entries[k] = std::move(entry);
  t.present[k] = true;
}

std::unique_ptr<Backend> make_backend(const std::string& name, const BackendOptions& options) {
  for (BackendKind kind : all_kinds) {
    if (name != to_string(kind)) continue;
    const BackendEntry* entry = find_entry(kind);
    if (!entry) throw BackendUnavailable(not_compiled(kind));
    return entry->create(options);
  }
  throw Error("unknown backend '" + name + "'; backends are: openmp, cuda");
}

std::vector<BackendStatus> backend_status() {
  std::vector<BackendStatus> out;
  for (BackendKind kind : all_kinds) {
    const BackendEntry* entry = find_entry(kind);
    if (!entry) {
      out.push_back({to_string(kind), false, not_compiled(kind)});
      continue;
    }
    const std::string reason = entry->unavailable_reason ? entry->unavailable_reason() : "";
    if (reason.empty())
      out.push_back({to_string(kind), true, entry->create(BackendOptions{})->description()});
    else
      out.push_back({to_string(kind), false, "compiled in, but " + reason});
  }
  return out;
}

namespace detail {
void cuda_not_compiled(const char* kernel, const char* file, int line) {
  throw BackendUnavailable(std::string("kernel '") + kernel + "' called on the " +
                           not_compiled(BackendKind::cuda) + " (" + file + ":" +
                           std::to_string(line) + ")");
}
}  // namespace detail

}  // namespace solvo
