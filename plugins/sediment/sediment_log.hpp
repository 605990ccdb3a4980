#pragma once
// The sediment's mass balance over time, as a small CSV in the output folder (sediment.csv):
// one row per output time with the mass still in the solids, suspended as sediment and
// deposited (re-attached as solid), their sum and the initial solid mass, and the particle
// counts. The masses are written with 17 significant digits, so the file holds the doubles
// exactly: solid + suspended + deposited = initial in every row. Rewritten whole and
// atomically at each output, like dissolution.csv.
#include <cstdint>
#include <string>

#include "solvo/state.hpp"

namespace solvo::sediment {

/// The balance at one time, in the plugin's mass quantum q (sediment.cpp): integers, so the
/// parts add up to the whole exactly.
struct Balance {
  std::int64_t solid = 0, suspended = 0, deposited = 0;  ///< masses in quanta
  std::int64_t solid_count = 0, suspended_count = 0, deposited_count = 0;
  std::int64_t total() const { return solid + suspended + deposited; }
};

class SedimentLog {
 public:
  /// `path` empty: no log.
  explicit SedimentLog(std::string path = "");
  /// Appends a row at `time`; masses are quanta x 2^quantum_exponent kg.
  void record(double time, const Balance& b, std::int64_t initial, int quantum_exponent);
  /// For checkpoints: the rows so far; restore rewrites the file with them.
  void save(State& state) const;
  void restore(const State& state);

 private:
  std::string path_;
  std::string text_;
};

}  // namespace solvo::sediment
