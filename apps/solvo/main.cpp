// The solvo command; `solvo --help` and the README's "The `solvo` command" describe it.
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "bench_fluid.hpp"
#include "calibrate.hpp"
#include "neighbour_bench.hpp"
#include "reference.hpp"
#include "run.hpp"
#include "sample.hpp"
#include "scene.hpp"
#include "solvo/builtin_plugins.hpp"
#include "solvo/registry.hpp"
#include "sweep.hpp"
#include "sweep_member.hpp"

namespace {

using namespace solvo;
using namespace solvo::app;

void load_libraries(const std::vector<std::string>& libraries) {
  for (const auto& l : libraries) load_plugin_library(l);
}

int validate(const std::string& path, const std::vector<std::string>& overrides,
             const std::vector<std::string>& plugins) {
  const Scene scene = load_scene(path, overrides, plugins);
  std::cout << path << ": valid; " << scene.plugins.size() << " plugin(s):";
  for (const auto& p : scene.plugins) std::cout << ' ' << p.name;
  std::cout << "; t = 0 .. " << scene.time.end_time << " s; output to " << scene.output_folder
            << '\n';
  return exit_ok;
}

int list() {
  for (PluginKind kind : plugin_kinds()) {
    const auto plugins = Registry::instance().list(kind);
    std::cout << to_string(kind) << " plugins:" << (plugins.empty() ? " (none)" : "") << '\n';
    for (const auto* p : plugins)
      std::cout << "  " << p->name << " - " << p->doc
                << (p->origin == "built-in" ? "" : " [" + p->origin + "]") << '\n';
  }
  std::cout << "backends:\n";
  for (const auto& b : backend_status())
    std::cout << "  " << b.name << (b.usable ? " - usable: " : " - not usable: ") << b.detail
              << '\n';
  return exit_ok;
}

int info(const std::string& name, bool markdown) {
  if (markdown && name.empty()) {
    print_reference_markdown(std::cout);
    return exit_ok;
  }
  if (name.empty()) throw InputError({}, "info: name a plugin, or use --markdown");
  const PluginInfo* p = Registry::instance().find(name);
  if (!p) {
    std::vector<std::string> names;
    for (const auto* q : Registry::instance().list()) names.push_back(q->name);
    std::string msg = "unknown plugin '" + name + "'";
    if (auto n = nearest(name, names); !n.empty()) msg += " (did you mean '" + n + "'?)";
    msg += "; `solvo list` shows them all";
    throw InputError({}, msg);
  }
  print_plugin_text(std::cout, *p);
  return exit_ok;
}

int run_bench(const std::string& what, const std::string& backend_name, int threads,
              const std::vector<long long>& sizes, int repetitions, const std::string& out) {
  if (what != "neighbours")
    throw InputError({}, "unknown benchmark '" + what + "'; benchmarks: neighbours, fluid");
  auto backend = make_backend(backend_name, BackendOptions{threads, 0});
  bench::NeighbourBenchOptions options;
  if (!sizes.empty()) options.sizes = sizes;
  options.repetitions = repetitions;
  const auto results = bench::run_neighbour_bench(*backend, options);
  std::ofstream(out) << results.dump(2) << '\n';
  std::cout << "wrote " << out << '\n';
  return exit_ok;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"solvo: particle-based simulation of solids that dissolve, erode and melt"};
  app.footer(
      "Exit codes: 0 success; 1 runtime error (unusable backend, I/O failure); 2 bad input "
      "(scene errors, usage); 3 the simulation diverged (output up to the last good step is "
      "valid); 4 a sweep in which some members failed (their logs are in their folders); 130 "
      "stopped by "
      "Ctrl-C after a complete step (output valid).");
  app.require_subcommand(1);
  auto console = spdlog::stderr_color_mt("solvo");
  spdlog::set_default_logger(console);
  spdlog::set_pattern("[%H:%M:%S] %^%l%$: %v");

  RunOptions ro;
  std::string log_file;
  auto* run_cmd = app.add_subcommand("run", "run a scene");
  run_cmd->add_option("scene", ro.scene,
                      "scene file (YAML); with --resume, default: the checkpoint's");
  run_cmd->add_option("--backend", ro.backend, "openmp or cuda (default: the scene's)")
      ->check(CLI::IsMember({"openmp", "cuda"}));
  run_cmd->add_option("--threads", ro.threads, "OpenMP threads, 0 for all (default: the scene's)")
      ->check(CLI::Range(0, 4096));
  run_cmd->add_option("--out", ro.out, "output folder (default: the scene's)");
  run_cmd->add_option("--set", ro.overrides, "override a scene key: --set time.end=0.5")
      ->type_name("KEY=VALUE");
  run_cmd->add_option("--plugin", ro.plugins, "load an out-of-tree plugin library");
  run_cmd->add_flag("--quiet", ro.quiet, "no progress output");
  run_cmd->add_flag("--explain", ro.explain,
                    "print the pipeline (stages, each plugin's work in order, the columns each "
                    "reads and writes) and run nothing");
  run_cmd->add_flag("--profile", ro.profile,
                    "time every plugin's work and time-step limit, waiting for the device "
                    "after each (slower); printed at the end");
  run_cmd->add_option("--log", log_file, "also write the log to this file");
  run_cmd
      ->add_option("--checkpoint-every", ro.checkpoint_every,
                   "simulated seconds between checkpoints (default: the scene's "
                   "checkpoint.interval; 0: none)")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_option("--resume", ro.resume,
                      "continue the run in this output folder from its newest checkpoint");
  run_cmd->add_flag("--force", ro.force,
                    "with --resume: continue although the scene differs from the checkpoint's");

  std::string validate_scene;
  std::vector<std::string> validate_set, validate_plugins;
  auto* validate_cmd = app.add_subcommand("validate", "check a scene without running it");
  validate_cmd->add_option("scene", validate_scene, "scene file (YAML)")->required();
  validate_cmd->add_option("--set", validate_set, "override a scene key")->type_name("KEY=VALUE");
  validate_cmd->add_option("--plugin", validate_plugins, "load an out-of-tree plugin library");

  std::vector<std::string> list_plugins;
  auto* list_cmd = app.add_subcommand("list", "plugins by kind, and the backends usable here");
  list_cmd->add_option("--plugin", list_plugins, "load an out-of-tree plugin library first");

  std::string plugin_name;
  bool markdown = false;
  std::vector<std::string> info_plugins;
  auto* info_cmd = app.add_subcommand("info", "a plugin's parameters: type, default, unit, range");
  info_cmd->add_option("plugin", plugin_name, "plugin name");
  info_cmd->add_flag("--markdown", markdown, "print the whole scene reference as Markdown");
  bool study_markdown = false;
  info_cmd->add_flag("--study-markdown", study_markdown,
                     "print the study file reference (solvo sweep) as Markdown");
  info_cmd->add_option("--plugin", info_plugins, "load an out-of-tree plugin library first");

  std::string bench_what = "neighbours", bench_backend = "openmp", bench_out;
  int bench_threads = 0, bench_reps = 20;
  std::vector<long long> bench_sizes;
  FluidBenchOptions fluid_bench;
  auto* bench_cmd = app.add_subcommand("bench", "run a benchmark, print figures, write JSON");
  bench_cmd->add_option("benchmark", bench_what,
                        "neighbours (the grid search) or fluid (the dam break per solver)");
  bench_cmd->add_option("--backend", bench_backend, "openmp or cuda")
      ->check(CLI::IsMember({"openmp", "cuda"}));
  bench_cmd->add_option("--threads", bench_threads, "OpenMP threads (0: all)")
      ->check(CLI::Range(0, 4096));
  bench_cmd->add_option("--sizes", bench_sizes, "particle counts, e.g. 100000,1000000")
      ->delimiter(',');
  bench_cmd->add_option("--repetitions", bench_reps, "timed repetitions per size")
      ->check(CLI::Range(1, 100000));
  bench_cmd->add_option("--out", bench_out,
                        "JSON output file (default: bench_neighbours.json, bench_fluid.json)");
  bench_cmd
      ->add_option("--solvers", fluid_bench.solvers, "fluid: the solvers to run, e.g. wcsph,dfsph")
      ->delimiter(',');
  bench_cmd->add_option("--end", fluid_bench.end, "fluid: simulated seconds of each run")
      ->check(CLI::PositiveNumber);
  bench_cmd->add_option("--set", fluid_bench.overrides,
                        "fluid: KEY=VALUE for every run, as `solvo run --set` (e.g. "
                        "fluid.neighbour_list=0)");
  bench_cmd->add_option("--steps", fluid_bench.max_steps, "fluid: at most this many steps a run")
      ->check(CLI::Range(0LL, 1LL << 40));

  SampleOptions so;
  auto* sample_cmd = app.add_subcommand(
      "sample", "sample a shape or mesh with particles; write them and their quality metrics");
  sample_cmd
      ->add_option("shape", so.shape,
                   "a mesh file (OBJ, STL, PLY, OFF, glTF), a shape YAML file, inline YAML "
                   "('{type: sphere, radius: 0.05}') or a shape type with its defaults")
      ->required();
  sample_cmd->add_option("--sampler", so.sampler, "grid, random, poisson or sph (default)");
  sample_cmd->add_option("--param", so.params, "a sampler parameter: --param seed=3")
      ->type_name("KEY=VALUE");
  sample_cmd->add_option("--spacing", so.spacing, "particle spacing h in m (N = V / h^3)")
      ->check(CLI::PositiveNumber);
  sample_cmd->add_option("--count", so.count, "number of particles instead of a spacing")
      ->check(CLI::PositiveNumber);
  sample_cmd->add_option("--density", so.density, "solid density in kg/m^3 for the volume mass")
      ->check(CLI::PositiveNumber);
  sample_cmd
      ->add_option("--support-factor", so.support_factor,
                   "SPH support in spacings, for the volume mass and the metrics")
      ->check(CLI::Range(1.0, 4.0));
  sample_cmd->add_option("--out", so.out, "output path without extension")->required();
  sample_cmd->add_option("--backend", so.backend, "openmp or cuda")
      ->check(CLI::IsMember({"openmp", "cuda"}));
  sample_cmd->add_option("--threads", so.threads, "OpenMP threads (0: all)")
      ->check(CLI::Range(0, 4096));
  CalibrateOptions co;
  auto* calibrate_cmd = app.add_subcommand(
      "calibrate",
      "fit Eq. 5, T = exp(alpha E0) / (theta S^beta), to a results table (columns "
      "activation_energy, surface_area, dissolution_time), or predict with a fit");
  calibrate_cmd->add_option("table", co.table, "results table (CSV) to fit");
  calibrate_cmd->add_option("--out", co.out, "fit JSON to write (default: TABLE.fit.json)");
  calibrate_cmd->add_option("--fit", co.fit, "a fit written before: predict instead of fitting");
  calibrate_cmd->add_option("--time", co.time, "with --fit: the E0 that dissolves in T s");
  calibrate_cmd->add_option("--e0", co.e0, "with --fit: the dissolution time of this E0 (J)");
  calibrate_cmd->add_option("--area", co.area, "with --fit: the solid's surface area (m^2)");
  calibrate_cmd->add_flag("--fixed-beta", co.fixed_beta, "with --fit: use the beta = 1 fit");
  SweepOptions wo;
  auto* sweep_cmd = app.add_subcommand(
      "sweep",
      "run every member of a study (a base scene and parameter axes) on a local pool or on "
      "Slurm, each in its own folder, and write results.csv and results.json");
  sweep_cmd->add_option("study", wo.study, "study file (YAML; docs/batch.md)");
  sweep_cmd->add_option("-j,--jobs", wo.jobs, "members run at once (default: the study's)")
      ->check(CLI::Range(1, 4096));
  sweep_cmd
      ->add_option("--threads", wo.threads,
                   "OpenMP threads per member (default: the study's, else cores / jobs)")
      ->check(CLI::Range(1, 4096));
  sweep_cmd->add_option("--out", wo.out, "the sweep folder (default: the study's)");
  sweep_cmd->add_option("--launcher", wo.launcher, "local (a pool here) or slurm (sbatch)")
      ->check(CLI::IsMember({"local", "slurm"}));
  sweep_cmd->add_flag("--resume", wo.resume,
                      "continue a sweep: skip members whose result is complete, rerun the rest");
  sweep_cmd->add_option("--partition", wo.partition, "Slurm partition (default: the study's)");
  sweep_cmd->add_option("--time-limit", wo.time_limit,
                        "Slurm time limit per member, e.g. 02:00:00");
  sweep_cmd->add_option("--cpus-per-task", wo.cpus_per_task, "Slurm CPUs per member")
      ->check(CLI::Range(1, 4096));
  sweep_cmd->add_option("--gpus", wo.gpus, "Slurm GPUs per member")->check(CLI::Range(0, 64));
  sweep_cmd->add_flag("--dry-run", wo.dry_run, "check the study, list its members, run nothing");
  std::string collect_dir, member_dir;
  auto* collect_cmd = sweep_cmd->add_subcommand(
      "collect", "rebuild a sweep folder's results table from the members finished so far");
  collect_cmd->add_option("folder", collect_dir, "the sweep folder")->required();
  auto* member_cmd = sweep_cmd->add_subcommand("member", "run one member (used by the launchers)");
  member_cmd->add_option("folder", member_dir, "the member's folder")->required();
  member_cmd->group("");
  bool no_cache = false;
  sample_cmd->add_flag("--no-cache", no_cache, "neither read nor write cached samples");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_bad_input;
  }
  try {
    if (!log_file.empty()) {
      auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_file, true);
      console->sinks().push_back(file);
    }
    register_builtin_plugins();
    if (*run_cmd) return run_scene(ro);
    if (*validate_cmd) return validate(validate_scene, validate_set, validate_plugins);
    if (*list_cmd) {
      load_libraries(list_plugins);
      return list();
    }
    if (*info_cmd) {
      load_libraries(info_plugins);
      if (study_markdown) {
        print_study_reference_markdown(std::cout);
        return exit_ok;
      }
      return info(plugin_name, markdown);
    }
    if (*sample_cmd) {
      so.use_cache = !no_cache;
      return sample_shape(so);
    }
    if (*calibrate_cmd) {
      if (co.fit.empty() && co.table.empty())
        throw InputError({{"calibrate", "give a results table to fit, or --fit FIT.json"}},
                         "calibrate: nothing to do");
      return calibrate(co);
    }
    if (*sweep_cmd) {
      if (*collect_cmd) return sweep_collect(collect_dir);
      if (*member_cmd) return run_member(member_dir);
      if (wo.study.empty())
        throw InputError({{"sweep", "give a study file, or `sweep collect FOLDER`"}},
                         "sweep: nothing to do");
      return sweep(wo);
    }
    if (*bench_cmd && bench_what == "fluid") {
      fluid_bench.backend = bench_backend;
      fluid_bench.threads = bench_threads;
      fluid_bench.sizes = bench_sizes;
      if (!bench_out.empty()) fluid_bench.out = bench_out;
      for (int i = 0; i < argc; ++i) fluid_bench.command += (i ? " " : "") + std::string(argv[i]);
      return run_fluid_bench(fluid_bench);
    }
    if (*bench_cmd)
      return run_bench(bench_what, bench_backend, bench_threads, bench_sizes, bench_reps,
                       bench_out.empty() ? "bench_neighbours.json" : bench_out);
  } catch (const InputError& e) {
    for (const auto& line : e.items()) spdlog::error("{}: {}", line.location, line.message);
    if (e.items().empty()) spdlog::error("{}", e.what());
    if (e.items().size() > 1) spdlog::error("{} errors", e.items().size());
    return exit_bad_input;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return exit_runtime_error;
  }
  return exit_ok;
}
