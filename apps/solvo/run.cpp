#include "run.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>

#include <stdlib.h>

#include "progress.hpp"
#include "scene.hpp"
#include "solvo/columns.hpp"
#include "solvo/phase.hpp"

namespace solvo::app {

namespace {
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");
extern "C" void on_signal(int) {
  g_stop.store(true);
}
/// "103968 fluid, 64540 boundary, 8538 solid": what the scene is made of.
std::string phase_counts(const ParticleSet& ps) {
  Index count[4] = {0, 0, 0, 0};
  for (const std::int32_t p : ps.download(columns::phase))
    if (p >= 0 && p < 4) ++count[p];
  static_assert(phase::fluid == 0 && phase::boundary == 1 && phase::solid == 2 &&
                phase::bubble == 3);
  const char* names[4] = {"fluid", "boundary", "solid", "bubble"};
  std::string s;
  for (int p = 0; p < 4; ++p)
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
  std::string pattern = (fs::temp_directory_path() / "solvo-explain-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw Error("--explain: cannot create a temporary folder");
  const fs::path folder(pattern);
  struct Remove {
    fs::path p;
    ~Remove() {
      std::error_code ec;
      fs::remove_all(p, ec);
    }
  } remove{folder};
  Simulation sim(backend, scene.time);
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

int run_scene(const RunOptions& o) {
  Scene scene = load_scene(o.scene, o.overrides, o.plugins);  // throws InputError
  const std::string backend_name = o.backend.empty() ? scene.backend : o.backend;
  const int threads = o.threads >= 0 ? o.threads : scene.threads;
  auto backend = make_backend(backend_name, BackendOptions{threads, 0});
  if (o.explain) return explain_scene(scene, o, *backend);
  const std::string folder = o.out.empty() ? scene.output_folder : o.out;
  const bool folder_existed = std::filesystem::exists(folder);
  std::filesystem::create_directories(folder);

  Simulation sim(*backend, scene.time);
  sim.set_run_info({folder, std::filesystem::absolute(o.scene).string(), scene.text});
  bool writes = false;
  for (auto& p : scene.plugins) {
    writes = writes || p.section == "writers";
    sim.add_plugin(p.name, std::move(p.plugin));
  }
  spdlog::info("scene {} on {}", o.scene, backend->description());
  if (!writes) spdlog::warn("the scene has no writers: nothing will be written");
  try {
    sim.initialise();
  } catch (const Error& e) {
    // Set-up checks that need the whole scene (a fluid block outside its container, say):
    // bad input, and no half-written output is left behind.
    if (!folder_existed) std::filesystem::remove_all(folder);
    throw InputError({{o.scene, e.what()}}, e.what());
  }
  spdlog::info("{} particles ({}), t = 0 .. {} s, output to {}", sim.particles().size(),
               phase_counts(sim.particles()), scene.time.end_time, folder);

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
      *o.summary = {
          sim.step(), sim.time(),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
  };
  try {
    sim.run([&](const Simulation& s) { progress.update(s); }, &g_stop);
  } catch (const DivergenceError& e) {
    progress.done(sim);
    summarise();
    sim.finish(false);
    spdlog::error("the simulation diverged: {}", e.what());
    spdlog::error("output up to t = {} s ({} outputs) in {} stays valid", sim.time(),
                  sim.outputs_written(), folder);
    return exit_diverged;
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
  if (o.profile) print_profile(sim, wall);
  return exit_ok;
}

}  // namespace solvo::app
