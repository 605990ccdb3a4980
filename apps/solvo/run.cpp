#include "run.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <optional>

#include <stdlib.h>

#include "checkpoint.hpp"
#include "progress.hpp"
#include "scene.hpp"
#include "scene_diff.hpp"
#include "solvo/columns.hpp"
#include "solvo/phase.hpp"
#include "temporary_folder.hpp"

namespace solvo::app {

namespace {
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");
extern "C" void on_signal(int) {
  g_stop.store(true);
}
/// The particles of each phase, by phase value.
std::array<Index, 5> count_phases(const ParticleSet& ps) {
  std::array<Index, 5> count{};
  for (const std::int32_t p : ps.download(columns::phase))
    if (p >= 0 && p < 5) ++count[p];
  return count;
}
/// "103968 fluid, 64540 boundary, 8538 solid": what the scene is made of.
std::string phase_counts(const ParticleSet& ps) {
  const std::array<Index, 5> count = count_phases(ps);
  static_assert(phase::fluid == 0 && phase::boundary == 1 && phase::solid == 2 &&
                phase::bubble == 3 && phase::sediment == 4);
  const char* names[5] = {"fluid", "boundary", "solid", "bubble", "sediment"};
  std::string s;
  for (int p = 0; p < 5; ++p)
    if (count[p] > 0) s += fmt::format("{}{} {}", s.empty() ? "" : ", ", count[p], names[p]);
  return s.empty() ? "empty" : s;
}
/// --profile: each work's device-synchronised time per step, largest first.
void print_profile(const Simulation& sim, double wall) {
  auto rows = sim.profile();
  std::sort(rows.begin(), rows.end(), [](auto& a, auto& b) { return a.seconds > b.seconds; });
  double total = 0;
  for (const auto& r : rows) total += r.seconds;
  const double steps = double(std::max<std::int64_t>(sim.step(), 1));
  spdlog::info("profile (synchronised after each; {:.3f} ms/step of {:.3f} ms/step wall):",
               1e3 * total / steps, 1e3 * wall / steps);
  for (const auto& r : rows)
    spdlog::info("  {:>9.4f} ms/step {:5.1f} %  {} ({} calls)", 1e3 * r.seconds / steps,
                 100 * r.seconds / std::max(total, 1e-12), r.what, r.calls);
}
/// --explain: the plugins set up on the scene, the pipeline printed, nothing run or kept.
int explain_scene(Scene& scene, const RunOptions& o, Backend& backend) {
  namespace fs = std::filesystem;
  const TemporaryFolder temporary("solvo-explain", "--explain");
  const fs::path& folder = temporary.path();
  Simulation sim(backend, scene.time);
  sim.set_warning_sink([](const std::string& m) { spdlog::warn("{}", m); });
  sim.set_run_info({folder.string(), fs::absolute(o.scene).string(), scene.text});
  std::string plugins;
  for (auto& p : scene.plugins) {
    plugins += fmt::format("  {} ({}, {})\n", p.name, p.section, p.location);
    sim.add_plugin(p.name, std::move(p.plugin));
  }
  try {
    sim.prepare();
  } catch (const Error& e) {
    throw InputError({{o.scene, e.what()}}, e.what());
  }
  fmt::print("scene {} on {}\nplugins, in set-up order:\n{}{}", o.scene, backend.description(),
             plugins, sim.explain());
  return exit_ok;
}
}  // namespace

namespace {
/// Scene keys that a restart may change: extending the run, checkpointing differently.
const std::vector<std::string> restart_may_change{
    "time.end", "time.max_steps", "checkpoint.interval", "checkpoint.keep", "output.folder"};

std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : sep) + i;
  return out;
}
std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    out.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

/// --resume: the newest complete checkpoint of the folder, read.
State newest_state(const std::string& folder, std::string& path) {
  auto newest = newest_checkpoint(folder);
  if (!newest)
    throw InputError({{folder, "no complete checkpoint in " + folder +
                                   "/checkpoints (checkpoints are written when the scene sets "
                                   "checkpoint.interval or with --checkpoint-every)"}},
                     "nothing to resume");
  path = *newest;
  return read_checkpoint(path);
}

/// Writes checkpoints every `interval` of simulated time and when asked.
class Checkpoints {
 public:
  Checkpoints(std::string folder, double interval, int keep, State run)
      : folder_(std::move(folder)), interval_(interval), keep_(keep), run_(std::move(run)) {}
  bool enabled() const { return interval_ > 0; }
  /// The first checkpoint time after `time`.
  void start_after(double time) {
    next_ = interval_ * (std::floor(time / interval_ * (1 + 1e-12)) + 1);
  }
  void after_step(const Simulation& sim) {
    if (!enabled() || sim.time() < next_ * (1 - 1e-12)) return;
    write(sim);
    while (next_ <= sim.time() * (1 + 1e-12)) next_ += interval_;
  }
  void write(const Simulation& sim) {
    if (!enabled() || sim.step() == written_step_) return;
    State state = sim.save_state();
    for (const auto& [key, entry] : run_.entries()) state.put_entry(key, entry);
    const std::string path = write_checkpoint(folder_, state, keep_);
    written_step_ = sim.step();
    spdlog::debug("checkpoint at t = {} s (step {}): {}", sim.time(), sim.step(), path);
  }

 private:
  std::string folder_;
  double interval_;
  int keep_;
  State run_;
  double next_ = 0;
  std::int64_t written_step_ = -1;
};
}  // namespace

int run_scene(const RunOptions& options) {
  RunOptions o = options;
  std::optional<State> resumed;
  std::string checkpoint_path;
  if (!o.resume.empty()) {
    resumed = newest_state(o.resume, checkpoint_path);
    if (!o.out.empty() && std::filesystem::path(o.out).lexically_normal() !=
                              std::filesystem::path(o.resume).lexically_normal())
      throw InputError({{"--out", "a resumed run continues in its own folder, " + o.resume}},
                       "--out with --resume");
    o.out = o.resume;
    if (o.scene.empty()) o.scene = resumed->get_text("run/scene_path");
    // The checkpointed run's --set overrides first, so that new ones (time.end) add to them.
    std::vector<std::string> overrides = split_lines(resumed->get_text("run/overrides"));
    overrides.insert(overrides.end(), options.overrides.begin(), options.overrides.end());
    o.overrides = overrides;
  }
  if (o.scene.empty())
    throw InputError({{"solvo run", "give a scene file, or --resume OUTDIR"}}, "no scene");
  Scene scene = load_scene(o.scene, o.overrides, o.plugins);  // throws InputError
  if (resumed) {
    const auto keys =
        differing_keys(resumed->get_text("run/resolved"), scene.resolved, restart_may_change);
    if (!keys.empty() && !o.force)
      throw InputError(
          {{o.scene, "the scene differs from the one of checkpoint " + checkpoint_path + " in " +
                         join(keys, ", ") + " (--force continues anyway)"}},
          "scene changed since the checkpoint");
    if (!keys.empty())
      spdlog::warn("--force: the scene differs from the checkpoint's in {}", join(keys, ", "));
  }
  const std::string backend_name = o.backend.empty() ? scene.backend : o.backend;
  const int threads = o.threads >= 0 ? o.threads : scene.threads;
  auto backend = make_backend(backend_name, BackendOptions{threads, 0});
  if (o.explain) return explain_scene(scene, o, *backend);
  const std::string folder = o.out.empty() ? scene.output_folder : o.out;
  const bool folder_existed = std::filesystem::exists(folder);
  std::filesystem::create_directories(folder);

  Simulation sim(*backend, scene.time);
  sim.set_warning_sink([](const std::string& m) { spdlog::warn("{}", m); });
  sim.set_run_info({folder, std::filesystem::absolute(o.scene).string(), scene.text});
  bool writes = false;
  for (auto& p : scene.plugins) {
    writes = writes || p.section == "writers";
    sim.add_plugin(p.name, std::move(p.plugin));
  }
  spdlog::info("scene {} on {}", o.scene, backend->description());
  if (!writes) spdlog::warn("the scene has no writers: nothing will be written");
  try {
    if (resumed)
      sim.resume(*resumed);
    else
      sim.initialise();
  } catch (const Error& e) {
    // Set-up checks that need the whole scene (a fluid block outside its container, say):
    // bad input, and no half-written output is left behind.
    if (!folder_existed) std::filesystem::remove_all(folder);
    if (resumed) throw InputError({{checkpoint_path, e.what()}}, e.what());
    throw InputError({{o.scene, e.what()}}, e.what());
  }
  if (resumed)
    spdlog::info("resumed from {} at t = {} s (step {})", checkpoint_path, sim.time(), sim.step());
  spdlog::info("{} particles ({}), t = {} .. {} s, output to {}", sim.particles().size(),
               phase_counts(sim.particles()), sim.time(), scene.time.end_time, folder);

  State run;
  run.put_text("run/scene", scene.text);
  run.put_text("run/resolved", scene.resolved);
  run.put_text("run/scene_path", std::filesystem::absolute(o.scene).string());
  run.put_text("run/overrides", join(o.overrides, "\n"));
  run.put_text("run/solvo_version", version());
  // --checkpoint-every, else the scene's interval, else (resuming) the checkpointed run's.
  double interval = o.checkpoint_every >= 0 ? o.checkpoint_every : scene.checkpoint.interval;
  if (o.checkpoint_every < 0 && interval == 0 && resumed && resumed->has("run/checkpoint_interval"))
    interval = resumed->get_one<double>("run/checkpoint_interval");
  run.put("run/checkpoint_interval", interval);
  Checkpoints checkpoints(folder, interval, scene.checkpoint.keep, std::move(run));
  checkpoints.start_after(sim.time());

  g_stop = false;
  auto old_int = std::signal(SIGINT, on_signal);
  auto old_term = std::signal(SIGTERM, on_signal);
  struct Restore {
    void (*i)(int);
    void (*t)(int);
    ~Restore() {
      std::signal(SIGINT, i);
      std::signal(SIGTERM, t);
    }
  } restore{old_int, old_term};

  sim.set_profiling(o.profile);
  Progress progress(Progress::detect(o.quiet));
  const auto start = std::chrono::steady_clock::now();
  auto summarise = [&] {
    if (o.summary)
      *o.summary = {sim.step(),
                    sim.time(),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                    sim.measures(),
                    std::size_t(sim.particles().size()),
                    std::size_t(count_phases(sim.particles())[phase::fluid]),
                    sim.backend().memory_use().peak,
                    sim.grid_builds(),
                    sim.backend().description()};
  };
  try {
    sim.run(
        [&](const Simulation& s) {
          checkpoints.after_step(s);
          progress.update(s);
        },
        &g_stop);
    checkpoints.write(sim);  // the end, or where Ctrl-C stopped the run: --resume goes on
  } catch (const DivergenceError& e) {
    progress.done(sim);
    summarise();
    sim.finish(false);
    spdlog::error("the simulation diverged: {}", e.what());
    spdlog::error("output up to t = {} s ({} outputs) in {} stays valid", sim.time(),
                  sim.outputs_written(), folder);
    return exit_diverged;
  } catch (const Error& e) {
    // An I/O failure (a full disk): what was written before stays valid.
    progress.done(sim);
    summarise();
    spdlog::error("{}", e.what());
    spdlog::error("stopped at step {} (t = {} s); the {} outputs before in {} stay valid",
                  sim.step(), sim.time(), sim.outputs_written(), folder);
    return exit_runtime_error;
  }
  progress.done(sim);
  summarise();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (g_stop) {
    spdlog::warn("stopped at step {} (t = {} s); {} outputs in {} are complete", sim.step(),
                 sim.time(), sim.outputs_written(), folder);
    return exit_interrupted;
  }
  spdlog::info(
      "summary: {} steps to t = {} s in {:.3f} s wall ({:.0f} steps/s), {} particles, "
      "{} outputs in {}",
      sim.step(), sim.time(), wall, double(sim.step()) / std::max(wall, 1e-9),
      sim.particles().size(), sim.outputs_written(), folder);
  std::string split;
  for (int st = 0; st < stage_count; ++st)
    split +=
        fmt::format("{}{} {:.3f} s ({:.1f} %)", st ? ", " : "", to_string(Stage(st)),
                    sim.stage_seconds()[st], 100 * sim.stage_seconds()[st] / std::max(wall, 1e-12));
  spdlog::info("time by stage: {}", split);
  // With a neighbour skin the grid is reused over steps (the initial build counts too).
  if (const NeighbourGrid* grid = sim.neighbour_grid(); grid && grid->skin() > 0)
    spdlog::info("neighbour grid: built {} times in {} steps (skin {:.4g} m)", sim.grid_builds(),
                 sim.step(), double(grid->skin()));
  // Everything held through the backend (columns, grid, neighbour lists, scratch); host-side
  // copies of the writers and the scene are not in it.
  const Backend::MemoryUse memory = sim.backend().memory_use();
  spdlog::info("memory: peak {:.1f} MB on the {} backend, {:.0f} bytes per particle",
               double(memory.peak) / 1e6, to_string(sim.backend().kind()),
               double(memory.peak) / double(std::max<std::size_t>(sim.particles().size(), 1)));
  if (o.profile) print_profile(sim, wall);
  return exit_ok;
}

}  // namespace solvo::app
