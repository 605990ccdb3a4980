#pragma once
// FNV-1a (64 bit) over bytes: stable across platforms and runs, for cache keys and content
// hashes (not a security hash). Written here as it is a few lines; the caches store the full
// key beside each entry, so a collision is a miss, never a wrong hit.
#include <cstddef>
#include <cstdint>

namespace solvo::geometry {

constexpr std::uint64_t fnv1a_seed = 1469598103934665603ull;

/// Continues the hash `h` over `bytes` bytes at `data`.
inline std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t h = fnv1a_seed) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

}  // namespace solvo::geometry
