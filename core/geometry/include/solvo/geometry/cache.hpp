#pragma once
// A small on-disk cache for costly preprocessing (mesh SDF grids, samples). An entry is a
// file named by the hash of its key that stores the key itself, so a hash collision or a
// stale file is a miss, never a wrong hit. Writes are atomic; a cache that cannot be
// written costs time on the next run and nothing else.
#include <optional>
#include <string>

namespace solvo::geometry {

class Cache {
 public:
  /// `dir` empty: $SOLVO_CACHE_DIR, else $XDG_CACHE_HOME/solvo, else ~/.cache/solvo.
  explicit Cache(std::string dir = "");
  const std::string& dir() const { return dir_; }
  /// The payload stored under `key` in `kind` ("sdf", "samples"), if any.
  std::optional<std::string> read(const std::string& kind, const std::string& key) const;
  /// Stores `payload` under `key`; returns false when the cache cannot be written.
  bool write(const std::string& kind, const std::string& key, const std::string& payload) const;

 private:
  std::string path(const std::string& kind, const std::string& key) const;
  std::string dir_;
};

}  // namespace solvo::geometry
