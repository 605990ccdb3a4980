// The melting plugin's cost per step: each scene (by default the reduced hot-pan bunny, Eq. 6,
// and the reduced ice block, heat_model conduction) runs twice side by side, with its melting
// block and without it (phenomena: []), their steps interleaved so that a machine busy with
// other work slows both alike; the medians compare. The run with melting is profiled too
// (Simulation::set_profiling), which charges the melting work its own time: its share is the
// pass itself, the A/B difference adds what its heater particles cost the other stages
// (neighbour search, the fluid's sums).
// Prints a table and writes JSON stamped with the commit, date, machine and command.
//
// usage: bench_melting [--backend B] [--threads T] [--steps S] [--warmup W] [--machine M]
//                      [--out FILE] [SCENE...]
#include <sys/utsname.h>

#include <unistd.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "bench_support.hpp"
#include "scene.hpp"
#include "solvo/builtin_backends.hpp"
#include "solvo/builtin_plugins.hpp"
#include "solvo/simulation.hpp"

using namespace solvo;
namespace fs = std::filesystem;

namespace {

std::unique_ptr<Simulation> make(Backend& b, const std::string& path, bool melting,
                                 const fs::path& folder) {
  std::vector<std::string> set{"writers=[]", "time.end=1000", "time.output_interval=0"};
  if (!melting) set.push_back("phenomena=[]");
  app::Scene scene = app::load_scene(path, set);
  auto sim = std::make_unique<Simulation>(b, scene.time);
  fs::create_directories(folder);
  sim->set_run_info({folder.string(), fs::absolute(path).string(), scene.text});
  for (auto& p : scene.plugins) sim->add_plugin(p.name, std::move(p.plugin));
  // Both profiled, so that the A/B compares like with like.
  sim->set_profiling(true);
  sim->initialise();
  return sim;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_melting: the melting plugin's cost per step"};
  std::string backend_name = "openmp", out, label;
  int threads = 0, steps = 300, warmup = 20;
  std::vector<std::string> scenes{"data/scenes/bunny_melting_hot_ci.yaml",
                                  "data/scenes/ice_block_hot_plate_ci.yaml"};
  app.add_option("--backend", backend_name, "openmp or cuda");
  app.add_option("--threads", threads, "OpenMP threads; 0: all");
  app.add_option("--steps", steps, "timed steps of each run")->check(CLI::Range(1, 1000000));
  app.add_option("--warmup", warmup, "untimed steps first")->check(CLI::Range(0, 1000000));
  app.add_option("--machine", label, "machine label of the file name; default: <N>cpu");
  app.add_option("--out", out, "JSON file; default: bench/results/melting-MACHINE-DATE.json");
  app.add_option("scenes", scenes, "scenes with a melting block (run from the repository root)");
  CLI11_PARSE(app, argc, argv);
  std::string command = argv[0];
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  if (label.empty()) label = std::to_string(std::thread::hardware_concurrency()) + "cpu";
  if (out.empty()) out = "bench/results/melting-" + label + "-" + bench::utc("%Y-%m-%d") + ".json";

  register_builtin_backends();
  register_builtin_plugins();
  auto backend = make_backend(backend_name, BackendOptions{threads, 0});
  Backend& b = *backend;
  const fs::path work = fs::temp_directory_path() / ("bench_melting-" + std::to_string(getpid()));
  nlohmann::json rows = nlohmann::json::array();
  std::printf("melting on %s: %d steps of each run timed after %d\n", b.description().c_str(),
              steps, warmup);
  std::printf("%-28s %9s %12s %12s %9s %12s %9s\n", "scene", "particles", "with ms/step",
              "without ms", "A/B", "melting ms", "share");
  std::string summary;
  for (const std::string& path : scenes) {
    auto with = make(b, path, true, work / "with");
    auto without = make(b, path, false, work / "without");
    for (int k = 0; k < warmup; ++k) with->advance(), without->advance();
    auto melting_seconds = [&] {
      double s = 0;
      for (const auto& w : with->profile())
        if (w.what == "phenomena/melting" || w.what == "time step/melting conduction")
          s += w.seconds;
      return s;
    };
    // Per step of the run with melting: its wall time and its melting work's (profile
    // deltas), so that the share compares medians of the same steps.
    std::vector<double> a, c, melt, rest;
    for (int k = 0; k < steps; ++k) {
      for (int s = 0; s < 2; ++s) {
        Simulation& sim = s == 0 ? *with : *without;
        const double m0 = s == 0 ? melting_seconds() : 0;
        b.synchronize();
        const auto t0 = std::chrono::steady_clock::now();
        sim.advance();
        b.synchronize();
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        (s == 0 ? a : c).push_back(ms);
        if (s == 0) {
          const double m = 1e3 * (melting_seconds() - m0);
          melt.push_back(m);
          rest.push_back(ms - m);
        }
      }
    }
    if (getenv("BENCH_MELTING_PROFILE"))  // mean ms per call of every work, both runs
      for (const Simulation* sim : {with.get(), without.get()})
        for (const auto& w : sim->profile())
          std::printf("  %-8s %-36s %10.3f ms/call %8lld calls\n",
                      sim == with.get() ? "with" : "without", w.what.c_str(),
                      1e3 * w.seconds / double(std::max<std::int64_t>(w.calls, 1)),
                      static_cast<long long>(w.calls));
    const double mw = median(a), mo = median(c), melt_ms = median(melt), rest_ms = median(rest);
    const double share = melt_ms / rest_ms;
    const std::string name = fs::path(path).filename().string();
    std::printf("%-28s %9lld %12.3f %12.3f %+8.1f%% %12.3f %+8.1f%%\n", name.c_str(),
                static_cast<long long>(with->particles().size()), mw, mo, 100 * (mw / mo - 1),
                melt_ms, 100 * share);
    char part[160];
    std::snprintf(part, sizeof part,
                  "%s%s: melting pass %.0f %% of the rest of the step (A/B %+.0f %%)",
                  summary.empty() ? "" : "; ", name.c_str(), 100 * share, 100 * (mw / mo - 1));
    summary += part;
    rows.push_back({{"scene", path},
                    {"particles_with", with->particles().size()},
                    {"particles_without", without->particles().size()},
                    {"steps", steps},
                    {"warmup", warmup},
                    {"median_ms_per_step_with", mw},
                    {"median_ms_per_step_without", mo},
                    {"ab_overhead", mw / mo - 1},
                    {"melting_work_median_ms_per_step", melt_ms},
                    {"rest_of_step_median_ms", rest_ms},
                    {"melting_work_over_rest_of_step", share}});
  }
  std::error_code ec;
  fs::remove_all(work, ec);
  std::string commit = git_revision();
  const bool modified = commit.find("-modified") != std::string::npos;
  commit = commit.substr(0, 7) + (modified ? " (modified)" : "");
  const nlohmann::json doc{
      {"benchmark", "melting"},
      {"commit", commit},
      {"date", bench::utc("%Y-%m-%d")},
      {"time", bench::utc("%H:%M:%SZ")},
      {"machine",
       std::to_string(std::thread::hardware_concurrency()) + " CPU cores, " + b.description()},
      {"machine_detail", bench::machine()},
      {"summary", summary},
      {"backend", b.description()},
      {"command", command},
      {"note",
       "A/B: median step with the melting block over the same scene without it (interleaved "
       "steps; includes what the heater particles and the melt cost the other stages); share: "
       "median over the steps of the melting work's own profiled time over the median of the "
       "rest of the same steps"},
      {"results", rows}};
  std::ofstream(out) << doc.dump(2) << "\n";
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
