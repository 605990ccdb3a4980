#include "solvo/geometry/cache.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "solvo/atomic_file.hpp"
#include "solvo/error.hpp"
#include "solvo/geometry/hash.hpp"

namespace solvo::geometry {

namespace {

constexpr char magic[8] = {'S', 'O', 'L', 'V', 'O', 'C', 'A', '1'};

std::string default_dir() {
  if (const char* d = std::getenv("SOLVO_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/solvo";
  if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.cache/solvo";
  return ".solvo-cache";
}

}  // namespace

Cache::Cache(std::string dir) : dir_(dir.empty() ? default_dir() : std::move(dir)) {}

std::string Cache::path(const std::string& kind, const std::string& key) const {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx",
                static_cast<unsigned long long>(fnv1a(key.data(), key.size())));
  return dir_ + "/" + kind + "/" + name + ".bin";
}

std::optional<std::string> Cache::read(const std::string& kind, const std::string& key) const {
  std::ifstream in(path(kind, key), std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string all = buffer.str();
  std::uint64_t key_size = 0;
  if (all.size() < 16 || std::memcmp(all.data(), magic, 8) != 0) return std::nullopt;
  std::memcpy(&key_size, all.data() + 8, 8);
  if (all.size() < 16 + key_size || all.compare(16, key_size, key) != 0) return std::nullopt;
  return all.substr(16 + key_size);
}

bool Cache::write(const std::string& kind, const std::string& key,
                  const std::string& payload) const {
  std::error_code ec;
  std::filesystem::create_directories(dir_ + "/" + kind, ec);
  if (ec) return false;
  std::string out(magic, 8);
  const std::uint64_t key_size = key.size();
  out.append(reinterpret_cast<const char*>(&key_size), 8);
  out += key;
  out += payload;
  try {
    write_file_atomically(path(kind, key), out);
  } catch (const Error&) {
    return false;
  }
  return true;
}

}  // namespace solvo::geometry
