#pragma once
// The remaining solid of each scene solid over time, as a small CSV in the output folder
// (dissolution.csv): one row per output time with, per solid, the particles still solid and
// their fraction of the start. Every solid particle stands for V / N of its solid, so the
// fraction is the remaining volume (the curves of Fig. 6 and docs/validation.md). The file is
// rewritten whole and atomically at each output: a run stopped early leaves a valid file.
#include <cstdint>
#include <string>
#include <vector>

#include "solvo/particle_set.hpp"
#include "solvo/state.hpp"

namespace solvo::dissolution {

class DissolutionLog {
 public:
  /// `path` empty: no log. `names` are the scene solids, in order of their origin column.
  DissolutionLog(std::string path, std::vector<std::string> names);
  /// Counts the solid particles of each solid and appends a row at `time`.
  void record(const ParticleSet& ps, double time);
  /// For checkpoints: the rows so far and the start counts; restore rewrites the file with
  /// the checkpoint's rows (a restart drops the rows of the run after it).
  void save(State& state) const;
  void restore(const State& state);

 private:
  std::vector<std::int64_t> count(const ParticleSet& ps) const;
  std::string path_;
  std::vector<std::string> names_;
  std::vector<std::int64_t> start_;
  std::string text_;
};

}  // namespace solvo::dissolution
