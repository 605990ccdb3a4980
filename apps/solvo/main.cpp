// The solvo command.
//   solvo run [--backend openmp|cuda] [--threads N]   run the default scene
//   solvo list                                        plugins by kind, backends here
//   solvo info PLUGIN                                 a plugin's parameters
//   solvo bench neighbours [--sizes ...] [--out F]    neighbour-search benchmark
// Exit codes: 0 success, 1 runtime error (including a diverged run), 2 bad input or usage.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>

#include "default_scene.hpp"
#include "neighbour_bench.hpp"
#include "solvo/builtin_plugins.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"

namespace {

using namespace solvo;

struct RunOptions {
  std::string backend = "openmp";
  int threads = 0;
  bool quiet = false;
};

void print_summary(const Simulation& sim, double wall_s) {
  const auto x = sim.particles().download<Vec3>("position");
  const auto v = sim.particles().download<Vec3>("velocity");
  double mean_height = 0, kinetic = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mean_height += x[i].y;
    kinetic += 0.5 * norm2(v[i]);
  }
  const double n = std::max<double>(1, double(x.size()));
  std::cout << "summary: " << sim.step() << " steps to t = " << sim.time() << " s in " << wall_s
            << " s wall (" << double(sim.step()) / std::max(wall_s, 1e-9) << " steps/s), "
            << x.size() << " particles, mean height " << mean_height / n
            << " m, kinetic energy per unit mass " << kinetic / n << " J/kg\n";
}

int run(const RunOptions& o) {
  register_builtin_plugins();
  auto backend = make_backend(o.backend, BackendOptions{o.threads, 0});
  const auto scene = app::default_scene();
  const PluginInfo& info = Registry::instance().get(PluginKind::phenomenon, scene.plugin);
  Diagnostics errors;
  const Parameters params =
      Parameters::bind("built-in scene: plugin '" + scene.plugin + "'", info.schema,
                       MapSource(scene.parameters, "built-in scene"), errors);
  errors.throw_if_any();
  Simulation sim(*backend, scene.time);
  sim.add_plugin(scene.plugin, info.create(params));
  spdlog::info("backend: {}", backend->description());
  spdlog::info("scene: built-in default ({}), t = 0 .. {} s", scene.plugin, scene.time.end_time);
  sim.initialise();
  spdlog::info("{} particles", sim.particles().size());
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  sim.run([&](const Simulation& s) {
    const auto now = std::chrono::steady_clock::now();
    if (o.quiet || now - last < std::chrono::seconds(1)) return;
    last = now;
    const double wall = std::chrono::duration<double>(now - start).count();
    const double rate = s.time() / wall;
    spdlog::info("step {:>7}  t = {:.4f} s  ({:.0f} steps/s, ETA {:.1f} s)", s.step(), s.time(),
                 double(s.step()) / wall,
                 (s.settings().end_time - s.time()) / std::max(rate, 1e-12));
  });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_summary(sim, wall);
  return 0;
}

int list() {
  register_builtin_plugins();
  for (PluginKind kind : plugin_kinds()) {
    const auto plugins = Registry::instance().list(kind);
    std::cout << to_string(kind) << " plugins:" << (plugins.empty() ? " (none)" : "") << '\n';
    for (const auto* p : plugins) std::cout << "  " << p->name << " - " << p->doc << '\n';
  }
  std::cout << "backends:\n";
  for (const auto& b : backend_status())
    std::cout << "  " << b.name << (b.usable ? " - usable: " : " - not usable: ") << b.detail
              << '\n';
  return 0;
}

int info(const std::string& name) {
  register_builtin_plugins();
  const PluginInfo* p = Registry::instance().find(name);
  if (!p) {
    std::vector<std::string> names;
    for (const auto* q : Registry::instance().list()) names.push_back(q->name);
    std::string msg = "unknown plugin '" + name + "'";
    if (auto n = nearest(name, names); !n.empty()) msg += " (did you mean '" + n + "'?)";
    throw InputError({}, msg);
  }
  std::cout << p->name << " (" << to_string(p->kind) << " plugin, " << p->origin << ")\n  "
            << p->doc << "\n\nparameters:\n";
  for (const auto& s : p->schema.specs()) {
    std::cout << "  " << s.key << " (" << to_string(s.type);
    if (!s.unit.empty()) std::cout << ", " << s.unit;
    std::cout << ")  " << (s.default_text ? "default " + *s.default_text : "required");
    if (auto r = s.range_text(); !r.empty()) std::cout << ", range " << r;
    if (!s.choices.empty()) {
      std::cout << ", one of:";
      for (const auto& c : s.choices) std::cout << ' ' << c;
    }
    std::cout << "\n      " << s.doc << '\n';
  }
  return 0;
}

int run_bench(const std::string& what, const std::string& backend_name, int threads,
              const std::vector<long long>& sizes, int repetitions, const std::string& out) {
  if (what != "neighbours")
    throw InputError({}, "unknown benchmark '" + what + "'; benchmarks: neighbours");
  auto backend = make_backend(backend_name, BackendOptions{threads, 0});
  bench::NeighbourBenchOptions options;
  if (!sizes.empty()) options.sizes = sizes;
  options.repetitions = repetitions;
  const auto results = bench::run_neighbour_bench(*backend, options);
  std::ofstream(out) << results.dump(2) << '\n';
  std::cout << "wrote " << out << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"solvo: particle-based simulation of solids that dissolve, erode and melt"};
  app.footer(
      "Exit codes: 0 success; 1 runtime error (a diverged run, an unusable backend); "
      "2 bad input or usage.");
  app.require_subcommand(1);
  spdlog::set_default_logger(spdlog::stderr_color_mt("solvo"));
  spdlog::set_pattern("[%H:%M:%S] %v");

  RunOptions run_options;
  auto* run_cmd = app.add_subcommand("run", "run the default scene (scene files: coming next)");
  run_cmd->add_option("--backend", run_options.backend, "backend: openmp or cuda")
      ->check(CLI::IsMember({"openmp", "cuda"}));
  run_cmd->add_option("--threads", run_options.threads, "OpenMP threads (0: all)")
      ->check(CLI::Range(0, 4096));
  run_cmd->add_flag("--quiet", run_options.quiet, "no progress lines");

  app.add_subcommand("list", "list plugins by kind and the backends usable here");

  std::string plugin_name;
  auto* info_cmd = app.add_subcommand("info", "show a plugin's parameters");
  info_cmd->add_option("plugin", plugin_name, "plugin name")->required();

  std::string bench_what = "neighbours", bench_backend = "openmp",
              bench_out = "bench_neighbours.json";
  int bench_threads = 0, bench_reps = 20;
  std::vector<long long> bench_sizes;
  auto* bench_cmd = app.add_subcommand("bench", "run a benchmark and write its figures as JSON");
  bench_cmd->add_option("benchmark", bench_what, "which benchmark: neighbours");
  bench_cmd->add_option("--backend", bench_backend, "backend: openmp or cuda");
  bench_cmd->add_option("--threads", bench_threads, "OpenMP threads (0: all)");
  bench_cmd->add_option("--sizes", bench_sizes, "particle counts")->delimiter(',');
  bench_cmd->add_option("--repetitions", bench_reps, "timed repetitions per size")
      ->check(CLI::PositiveNumber);
  bench_cmd->add_option("--out", bench_out, "JSON output file");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*run_cmd) return run(run_options);
    if (app.got_subcommand("list")) return list();
    if (*info_cmd) return info(plugin_name);
    if (*bench_cmd)
      return run_bench(bench_what, bench_backend, bench_threads, bench_sizes, bench_reps,
                       bench_out);
  } catch (const InputError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
