#pragma once
#include <cstdint>
#include <random>

namespace solvo::geometry {

/// Seeded random numbers that are the same with every standard library:
/// std::mt19937_64 is specified exactly, std::uniform_real_distribution is not.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1), from 53 random bits.
  double uniform() { return double(engine_() >> 11) * (1.0 / 9007199254740992.0); }
  /// Uniform integer in [0, n).
  std::uint64_t below(std::uint64_t n) { return std::uint64_t(uniform() * double(n)); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace solvo::geometry
