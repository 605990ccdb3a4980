#pragma once
// The melt over time, as a small CSV in the output folder (melting.csv): one row per output
// time with the particles still solid, those melted so far, and the centroid of the places
// where they melted. A particle that melted since the previous output is counted at its
// position now (it has moved as fluid for less than one output interval). The file is
// rewritten whole and atomically at each output: a run stopped early leaves a valid file.
#include <cstdint>
#include <string>

#include "solvo/particle_set.hpp"
#include "solvo/state.hpp"

namespace solvo::melting {

class MeltingLog {
 public:
  /// `path` empty: no log (the counts are still kept).
  explicit MeltingLog(std::string path = "");
  /// Counts solid and melted particles (`melted_at` >= 0) and appends a row at `time`.
  void record(const ParticleSet& ps, double time);
  std::int64_t melted() const { return melted_; }
  /// For checkpoints: the rows and sums so far; restore rewrites the file with them.
  void save(State& state) const;
  void restore(const State& state);

 private:
  std::string path_;
  std::string text_;
  double last_time_ = -1;  ///< time of the previous row; -1: none yet
  std::int64_t melted_ = 0;
  double sum_[3] = {0, 0, 0};  ///< of the melting places
};

}  // namespace solvo::melting
