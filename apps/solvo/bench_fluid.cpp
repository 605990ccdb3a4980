#include "bench_fluid.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "bench_support.hpp"
#include "run.hpp"
#include "solvo/atomic_file.hpp"
#include "solvo/error.hpp"
#include "solvo/simulation.hpp"
#include "temporary_folder.hpp"

namespace solvo::app {
namespace {

// data/scenes/dam_break.yaml's column and tank with the lid off (as bench/dam_break.sh runs
// it; the runs end before the front climbs the far wall) and no writers: the column of
// 0.4 x 0.8 x 0.4 m holds n x 2n x n fluid particles at spacing 0.4 / n.
constexpr const char* dam_break_scene = R"(time:
  end: 0.3
  dt_max: 1.0e-3
  output_interval: 1.0
fluid:
  plugin: wcsph
  spacing: 0.02
  block_min: [0, 0, 0]
  block_max: [0.4, 0.8, 0.4]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [1.6, 1.0, 0.4]
  open_top: true
writers: []
)";
constexpr double column_width = 0.4;

/// The spacing whose n x 2n x n column is nearest `particles` (100 000: 37 x 74 x 37 =
/// 101 306 at 10.8 mm, as bench/dam_break.sh runs it).
double spacing_for(long long particles) {
  const double n = std::max(1.0, std::round(std::cbrt(double(particles) / 2)));
  return column_width / n;
}

/// dfsph's steps are bound by its CFL number, not by the scene's 1 ms cap (docs/dfsph.md).
std::vector<std::string> solver_overrides(const std::string& solver) {
  if (solver == "wcsph") return {"fluid.plugin=wcsph"};
  if (solver == "dfsph") return {"fluid.plugin=dfsph", "time.dt_max=0.005"};
  throw InputError({}, "bench fluid: unknown solver '" + solver + "' (solvers: wcsph, dfsph)");
}

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

}  // namespace

int run_fluid_bench(const FluidBenchOptions& o) {
  namespace fs = std::filesystem;
  const std::vector<long long> sizes = o.sizes.empty() ? std::vector<long long>{100000} : o.sizes;
  for (const long long n : sizes)
    if (n < 1000) throw InputError({}, fmt::format("bench fluid: --sizes {}: at least 1000", n));
  if (!(o.end > 0)) throw InputError({}, "bench fluid: --end must be above 0");
  for (const auto& s : o.solvers) solver_overrides(s);  // unknown solvers before any run

  const TemporaryFolder temporary("solvo-bench-fluid", "bench fluid");
  const fs::path& work = temporary.path();
  const fs::path scene = work / "dam_break.yaml";
  write_file_atomically(scene.string(), dam_break_scene);

  nlohmann::json runs = nlohmann::json::array();
  std::string summary;
  int failed = 0;
  for (const long long n : sizes) {
    const double spacing = spacing_for(n);
    for (const auto& solver : o.solvers) {
      RunOptions ro;
      ro.scene = scene.string();
      ro.backend = o.backend;
      ro.threads = o.threads;
      ro.out = (work / "out").string();
      ro.quiet = false;  // progress lines on long runs
      ro.overrides = solver_overrides(solver);
      ro.overrides.push_back(fmt::format("fluid.spacing={:.17g}", spacing));
      ro.overrides.push_back(fmt::format("time.end={}", o.end));
      if (o.max_steps > 0) ro.overrides.push_back(fmt::format("time.max_steps={}", o.max_steps));
      ro.overrides.insert(ro.overrides.end(), o.overrides.begin(), o.overrides.end());
      RunSummary s;
      ro.summary = &s;
      spdlog::info("bench fluid: {} on {}, about {} fluid particles (spacing {:.4g} m)", solver,
                   o.backend, n, spacing);
      if (const int rc = run_scene(ro); rc != 0) {
        // The others still run and are written; the run's record says how it ended.
        spdlog::error("bench fluid: the {} run at {} particles failed (exit {})", solver, n, rc);
        failed = rc;
        runs.push_back({{"solver", solver},
                        {"backend", o.backend},
                        {"spacing_m", spacing},
                        {"fluid_particles", s.fluid_particles},
                        {"failed", rc == 3 ? "diverged" : "exit " + std::to_string(rc)},
                        {"steps", s.steps},
                        {"simulated_s", s.time}});
        continue;
      }
      const double wall = std::max(s.wall, 1e-9);
      nlohmann::json r = {
          {"solver", solver},
          {"backend", o.backend},
          {"device", s.device},
          {"spacing_m", spacing},
          {"fluid_particles", s.fluid_particles},
          {"particles", s.particles},
          {"steps", s.steps},
          {"simulated_s", s.time},
          {"wall_s", s.wall},
          {"steps_per_s", double(s.steps) / wall},
          {"ms_per_step", 1e3 * wall / double(std::max<long long>(s.steps, 1))},
          {"simulated_s_per_wall_s", s.time / wall},
          {"mean_dt_s", s.time / double(std::max<long long>(s.steps, 1))},
          {"peak_memory_bytes", s.peak_memory},
          {"grid_builds", s.grid_builds},
          {"bytes_per_particle",
           double(s.peak_memory) / double(std::max<std::size_t>(s.particles, 1))},
          {"bytes_per_fluid_particle",
           double(s.peak_memory) / double(std::max<std::size_t>(s.fluid_particles, 1))}};
      // With a neighbour skin the grid is built less often than every step.
      const std::string builds =
          s.grid_builds <= s.steps ? fmt::format(", grid built {} times", s.grid_builds) : "";
      fmt::print(
          "{:6} {:>9} fluid: {:9.1f} steps/s {:9.3f} ms/step, {:.4g} simulated s per wall s, "
          "{:.0f} bytes per particle{}\n",
          solver, s.fluid_particles, r["steps_per_s"].get<double>(), r["ms_per_step"].get<double>(),
          r["simulated_s_per_wall_s"].get<double>(), r["bytes_per_particle"].get<double>(), builds);
      summary += fmt::format(
          "{}{} {} fluid: {:.1f} steps/s, {:.4g} sim s per wall s, {:.0f} B/particle",
          summary.empty() ? "" : "; ", solver, s.fluid_particles, r["steps_per_s"].get<double>(),
          r["simulated_s_per_wall_s"].get<double>(), r["bytes_per_particle"].get<double>());
      runs.push_back(r);
    }
  }
  // Each size's solvers against its first: the ratio the issue's goal is stated in.
  nlohmann::json ratios = nlohmann::json::object();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    const auto& base = runs[i - i % o.solvers.size()];
    if (&r == &base || r.contains("failed") || base.contains("failed")) continue;
    const std::string key =
        fmt::format("{}/{} at {} fluid", r["solver"].get<std::string>(),
                    base["solver"].get<std::string>(), r["fluid_particles"].get<std::size_t>());
    const double ratio = r["simulated_s_per_wall_s"].get<double>() /
                         std::max(base["simulated_s_per_wall_s"].get<double>(), 1e-300);
    ratios[key] = ratio;
    fmt::print("{}: {:.2f} times the simulated seconds per wall second\n", key, ratio);
    summary += fmt::format("; {}: {:.2f}x", key, ratio);
  }
  const nlohmann::json stamped = {{"benchmark", "fluid"},
                                  {"machine", env_or("SOLVO_MACHINE", bench::machine())},
                                  {"date", bench::utc("%Y-%m-%d")},
                                  {"commit", env_or("SOLVO_COMMIT", git_revision())},
                                  {"command", o.command},
                                  {"overrides", o.overrides},
                                  {"summary", summary},
                                  {"ratios", ratios},
                                  {"runs", runs}};
  write_file_atomically(o.out, stamped.dump(1) + "\n");  // whole or nothing
  fmt::print("wrote {}\n", o.out);
  return failed;
}

}  // namespace solvo::app
