#pragma once
// `solvo sweep STUDY.yaml`: every member of a study (sweep_study.hpp) run on the local pool
// (sweep_pool.hpp) or submitted to Slurm (sweep_slurm.hpp), each in its own folder, with the
// results table (sweep_results.hpp) written as members finish; `solvo sweep collect DIR`
// rebuilds the table. docs/batch.md is the user guide.
#include <string>

namespace solvo::app {

/// Exit code of a sweep in which at least one member failed (the others' results stand).
inline constexpr int exit_members_failed = 4;

struct SweepOptions {
  std::string study;
  std::string out;       ///< the sweep folder; empty: the study's
  std::string launcher;  ///< empty: the study's
  int jobs = 0;          ///< 0: the study's
  int threads = -1;      ///< per member; -1: the study's
  bool resume = false;
  /// Slurm resources; empty or negative: the study's.
  std::string partition, time_limit;
  int cpus_per_task = -1, gpus = -1;
  bool dry_run = false;  ///< check and list the members, run nothing, write nothing
};

int sweep(const SweepOptions& options);
int sweep_collect(const std::string& dir);

}  // namespace solvo::app
