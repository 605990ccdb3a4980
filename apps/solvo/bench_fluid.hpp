#pragma once
// `solvo bench fluid`: the dam break at chosen sizes, run by each fluid solver on one backend,
// with simulated seconds per wall second, steps per second and the backend's memory per
// particle, printed and written as JSON (issue #29's throughput figures, on any machine).
#include <string>
#include <vector>

namespace solvo::app {

struct FluidBenchOptions {
  std::string backend = "openmp";
  int threads = 0;
  std::vector<long long> sizes;  ///< fluid particle counts; empty: 100 000
  std::vector<std::string> solvers{"wcsph", "dfsph"};
  double end = 0.3;                    ///< simulated seconds of each run
  long long max_steps = 0;             ///< 0: no limit before `end`
  std::vector<std::string> overrides;  ///< `--set KEY=VALUE` for every run, after the bench's own
  std::string out = "bench_fluid.json";
  std::string command;  ///< the command line, for the JSON's stamp
};

int run_fluid_bench(const FluidBenchOptions& options);

}  // namespace solvo::app
