#pragma once
// Progress of a run: a bar redrawn in place on a terminal, plain lines every few seconds
// otherwise (logs, CI), nothing with --quiet.
#include <chrono>
#include <string>

#include "solvo/simulation.hpp"

namespace solvo::app {

class Progress {
 public:
  enum class Mode { bar, lines, quiet };
  /// bar when stderr is a terminal, lines otherwise; quiet wins.
  static Mode detect(bool quiet);

  explicit Progress(Mode mode);
  void update(const Simulation& sim);
  /// Ends the bar's line.
  void done(const Simulation& sim);

 private:
  std::string status(const Simulation& sim, double wall) const;
  Mode mode_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace solvo::app
