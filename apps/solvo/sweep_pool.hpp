#pragma once
// The local pool of `solvo sweep`: members run as child processes of this same binary
// (`/proc/self/exe sweep member FOLDER`, started with posix_spawn, output to FOLDER/log.txt),
// at most `jobs` at once, with a progress line; Ctrl-C (SIGINT) or SIGTERM stops every child
// (each stops after a complete step, as `solvo run` does) and the pool returns.
#include <functional>
#include <string>
#include <vector>

namespace solvo::app {

struct PoolStats {
  int ok = 0, failed = 0;
  bool interrupted = false;
  double wall = 0;                   ///< the pool's wall time (s)
  double summed_process_wall = 0;    ///< the children's wall times, summed (s)
  std::vector<double> process_wall;  ///< per member run, in completion order
};

/// The path of the running solvo binary (/proc/self/exe resolved).
std::string self_executable();

/// Runs `solvo sweep member F` for each folder. `done(i)` is called after member i ends
/// (its result.json written by the child, or by the pool for a child that left none).
PoolStats run_pool(const std::vector<std::string>& folders, int jobs, const std::string& label,
                   const std::function<void(std::size_t)>& done);

}  // namespace solvo::app
