#include "solvo/state.hpp"

#include <cstring>

namespace solvo {

static_assert(sizeof(Vec3) == 3 * sizeof(Real), "Vec3 arrays are stored as Real triples");

const char* to_string(StateType type) {
  switch (type) {
    case StateType::f32:
      return "float32";
    case StateType::f64:
      return "float64";
    case StateType::i32:
      return "int32";
    case StateType::i64:
      return "int64";
    case StateType::u8:
      return "uint8";
    case StateType::text:
      return "text";
  }
  return "?";
}

void State::put_raw(const std::string& key, StateType type, std::uint64_t count, int components,
                    const void* data, std::size_t bytes) {
  StateEntry e;
  e.type = type;
  e.count = count;
  e.components = components;
  e.bytes.resize(bytes);
  if (bytes > 0) std::memcpy(e.bytes.data(), data, bytes);
  entries_[key] = std::move(e);
}

void State::put_entry(const std::string& key, StateEntry entry) {
  entries_[key] = std::move(entry);
}

void State::put_text(const std::string& key, const std::string& text) {
  put_raw(key, StateType::text, text.size(), 1, text.data(), text.size());
}

const StateEntry& State::entry(const std::string& key) const {
  auto it = entries_.find(key);
  if (it == entries_.end()) throw Error("state: no entry '" + key + "'");
  return it->second;
}

const StateEntry& State::typed(const std::string& key, StateType type, int components) const {
  const StateEntry& e = entry(key);
  if (e.type != type || e.components != components)
    throw Error("state: '" + key + "' holds " + to_string(e.type) +
                (e.components == 3 ? " triples" : "") + ", read as " + to_string(type) +
                (components == 3 ? " triples" : ""));
  return e;
}

void State::copy_out(const StateEntry& e, void* dst) {
  if (!e.bytes.empty()) std::memcpy(dst, e.bytes.data(), e.bytes.size());
}

std::vector<Vec3> State::get_vec3(const std::string& key) const {
  const StateEntry& e = typed(key, state_type_of<Real>(), 3);
  std::vector<Vec3> out(e.count);
  copy_out(e, out.data());
  return out;
}

std::string State::get_text(const std::string& key) const {
  const StateEntry& e = typed(key, StateType::text, 1);
  return std::string(e.bytes.begin(), e.bytes.end());
}

State State::subtree(const std::string& prefix) const {
  State out;
  const std::string p = prefix + "/";
  for (auto it = entries_.lower_bound(p); it != entries_.end() && it->first.rfind(p, 0) == 0; ++it)
    out.entries_[it->first.substr(p.size())] = it->second;
  return out;
}

void State::graft(const std::string& prefix, const State& other) {
  for (const auto& [k, e] : other.entries_) entries_[prefix + "/" + k] = e;
}

}  // namespace solvo
