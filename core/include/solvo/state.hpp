#pragma once
// The state of a run that a checkpoint holds and a restart restores: a flat table of named
// arrays (numbers of one type, or text). Keys are paths ("rigid_bodies/orientation"); the
// checkpoint file (apps/solvo/checkpoint.cpp) maps each entry to one HDF5 dataset, so a
// plugin saves its state with put() and reads it back with get() without knowing the file.
//
// A plugin whose run-time state is more than its particle columns (bodies, counters, random
// stream positions, series of files written) overrides Plugin::save_state/restore_state;
// its entries are kept under "plugins/<plugin name>/".
#include <cstdint>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "solvo/error.hpp"
#include "solvo/vec3.hpp"

namespace solvo {

enum class StateType { f32, f64, i32, i64, u8, text };
const char* to_string(StateType type);

template <class T>
constexpr StateType state_type_of() {
  if constexpr (std::is_same_v<T, float>)
    return StateType::f32;
  else if constexpr (std::is_same_v<T, double>)
    return StateType::f64;
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return StateType::i32;
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return StateType::i64;
  else if constexpr (std::is_same_v<T, std::uint8_t>)
    return StateType::u8;
  else
    static_assert(sizeof(T) == 0, "state entries hold float, double, int32, int64 or uint8");
}

struct StateEntry {
  StateType type = StateType::u8;
  std::uint64_t count = 0;  ///< elements (characters for text)
  int components = 1;       ///< 3 for arrays of Vec3 (written as (count, 3))
  std::vector<unsigned char> bytes;
};

class State {
 public:
  /// Stores an array of numbers (replaces an entry of the same key).
  template <class T>
  void put(const std::string& key, const std::vector<T>& values) {
    put_raw(key, state_type_of<T>(), values.size(), 1, values.data(), values.size() * sizeof(T));
  }
  /// Stores an array of Vec3 as Real triples.
  void put(const std::string& key, const std::vector<Vec3>& values) {
    put_raw(key, state_type_of<Real>(), values.size(), 3, values.data(),
            values.size() * sizeof(Vec3));
  }
  template <class T, class = std::enable_if_t<std::is_arithmetic_v<T>>>
  void put(const std::string& key, T value) {
    put(key, std::vector<T>{value});
  }
  void put_text(const std::string& key, const std::string& text);
  /// Stores `bytes` raw bytes of elements of `type` (a particle column).
  void put_raw(const std::string& key, StateType type, std::uint64_t count, int components,
               const void* data, std::size_t bytes);
  void put_entry(const std::string& key, StateEntry entry);

  bool has(const std::string& key) const { return entries_.count(key) > 0; }
  /// The entry `key`; an error names the key when it is missing.
  const StateEntry& entry(const std::string& key) const;
  /// The array `key`; an error names the key and both types when T does not match.
  template <class T>
  std::vector<T> get(const std::string& key) const {
    const StateEntry& e = typed(key, state_type_of<T>(), 1);
    std::vector<T> out(e.count);
    copy_out(e, out.data());
    return out;
  }
  std::vector<Vec3> get_vec3(const std::string& key) const;
  template <class T>
  T get_one(const std::string& key) const {
    const std::vector<T> v = get<T>(key);
    if (v.size() != 1)
      throw Error("state: '" + key + "' holds " + std::to_string(v.size()) +
                  " values, expected one");
    return v[0];
  }
  std::string get_text(const std::string& key) const;

  const std::map<std::string, StateEntry>& entries() const { return entries_; }
  /// The entries under "<prefix>/", with the prefix removed.
  State subtree(const std::string& prefix) const;
  /// Adds `other`'s entries under "<prefix>/".
  void graft(const std::string& prefix, const State& other);

 private:
  const StateEntry& typed(const std::string& key, StateType type, int components) const;
  static void copy_out(const StateEntry& e, void* dst);
  std::map<std::string, StateEntry> entries_;
};

}  // namespace solvo
