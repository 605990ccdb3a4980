#pragma once
// `solvo run`: load the scene, create the output folder, run with progress, stop cleanly on
// Ctrl-C, and report a divergence without writing the diverged state.
#include <map>
#include <string>
#include <vector>

namespace solvo::app {

/// Exit codes of the solvo command.
enum ExitCode : int {
  exit_ok = 0,
  exit_runtime_error = 1,  ///< an unusable backend, an I/O failure
  exit_bad_input = 2,      ///< scene errors, usage errors
  exit_diverged = 3,       ///< the simulation diverged; output up to the last good step is valid
  exit_interrupted = 130,  ///< stopped by Ctrl-C (SIGINT) or SIGTERM after a complete step
};

/// What a run did, for callers that record it (solvo sweep's members).
struct RunSummary {
  long long steps = 0;
  double time = 0;                         ///< simulated time reached (s)
  double wall = 0;                         ///< wall time of the time loop (s)
  std::map<std::string, double> measures;  ///< the plugins' (Simulation::measures)
  std::size_t particles = 0;               ///< all particles at the end
  std::size_t fluid_particles = 0;         ///< of them, fluid
  std::size_t peak_memory = 0;             ///< the backend's peak (Backend::memory_use), bytes
  long long grid_builds = 0;               ///< neighbour grid builds (Simulation::grid_builds)
  std::string device;                      ///< the backend's description (its card on CUDA)
};

struct RunOptions {
  std::string scene;
  std::string backend;  ///< empty: the scene's
  int threads = -1;     ///< -1: the scene's
  std::string out;      ///< empty: the scene's
  std::vector<std::string> overrides;
  std::vector<std::string> plugins;
  bool quiet = false;
  bool profile = false;  ///< time every plugin's work, synchronised (slower)
  /// Print the pipeline (stages, each plugin's work in order, the columns each reads and
  /// writes, extension points) after setting the plugins up, and run nothing; the writers'
  /// set-up goes to a temporary folder, removed after.
  bool explain = false;
  /// Simulated seconds between checkpoints; negative: the scene's `checkpoint.interval`.
  double checkpoint_every = -1;
  /// An output folder to continue from its newest complete checkpoint (docs/checkpoints.md).
  std::string resume;
  /// With `resume`: continue although the scene differs from the checkpoint's.
  bool force = false;
  RunSummary* summary = nullptr;  ///< filled at the end of the run when given
};

int run_scene(const RunOptions& options);

}  // namespace solvo::app
