#pragma once
// A column ordered by particle id: the grid reorders rows every step, ids stay.
#include <cstdint>
#include <string>
#include <vector>

#include "solvo/particle_set.hpp"

namespace solvo::test {

template <class T>
std::vector<T> by_id(const ParticleSet& ps, const std::string& field) {
  const auto id = ps.download<std::int32_t>("id");
  const auto v = ps.download<T>(field);
  std::vector<T> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[std::size_t(id[i])] = v[i];
  return out;
}

}  // namespace solvo::test
