#include "sweep.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "run.hpp"
#include "solvo/atomic_file.hpp"
#include "solvo/simulation.hpp"
#include "sweep_member.hpp"
#include "sweep_pool.hpp"
#include "sweep_results.hpp"
#include "sweep_slurm.hpp"
#include "sweep_study.hpp"

namespace solvo::app {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

json member_entry(const StudyMember& m) {
  json parameters = json::object();
  for (const auto& [column, label] : m.parameters) parameters[column] = label;
  return json{
      {"index", m.index}, {"folder", m.folder}, {"sets", m.sets}, {"parameters", parameters}};
}

json measures_entry(const StudyMeasures& m) {
  return json{{"fraction", m.fraction},
              {"log", m.log},
              {"remaining_at", m.remaining_at},
              {"surface_area", m.surface_area}};
}

/// Members equal in folder and overrides: the same study, so --resume may continue it.
bool same_members(const json& a, const json& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].value("folder", "") != b[i].value("folder", "") ||
        a[i].value("sets", json()) != b[i].value("sets", json()))
      return false;
  return true;
}

}  // namespace

int sweep(const SweepOptions& o) {
  Study study = read_study(o.study);  // throws InputError; nothing written yet
  if (!o.partition.empty()) study.resources.partition = o.partition;
  if (!o.time_limit.empty()) study.resources.time_limit = o.time_limit;
  if (o.cpus_per_task >= 0) study.resources.cpus_per_task = o.cpus_per_task;
  if (o.gpus >= 0) study.resources.gpus = o.gpus;
  const std::string launcher = o.launcher.empty() ? study.resources.launcher : o.launcher;
  std::string sbatch;
  if (launcher == "slurm") {
    sbatch = find_in_path("sbatch");
    if (sbatch.empty())
      throw InputError({{"--launcher slurm",
                         "sbatch is not in PATH: Slurm's client commands are needed to submit "
                         "(Debian: slurm-client); nothing was written"}},
                       "sbatch not found");
  }
  const fs::path dir = fs::absolute(o.out.empty() ? study.folder : o.out).lexically_normal();
  const int jobs = launcher == "local" ? (o.jobs > 0 ? o.jobs : study.resources.jobs) : 1;
  const int cores = study.resources.cores > 0
                        ? study.resources.cores
                        : std::max(1, int(std::thread::hardware_concurrency()));
  int threads = o.threads >= 0 ? o.threads : study.resources.threads;
  if (threads == 0)
    threads = launcher == "slurm" ? std::max(1, study.resources.cpus_per_task)
                                  : std::max(1, cores / jobs);

  json record;
  record["study"] = study.name;
  record["study_file"] = fs::absolute(study.path).lexically_normal().string();
  record["scene"] = study.scene;
  record["solvo_version"] = fmt::format("{} ({})", version(), git_revision());
  json columns = json::array();
  for (const auto& axis : study.axes) columns.push_back(axis.name);
  record["columns"] = columns;
  record["measures"] = measures_entry(study.measures);
  record["launcher"] = launcher;
  record["threads_per_member"] = threads;
  json members = json::array();
  for (const auto& m : study.members) members.push_back(member_entry(m));
  record["members"] = members;

  std::error_code ec;
  const fs::path sweep_json = dir / "sweep.json";
  if (fs::exists(sweep_json, ec)) {
    if (!o.resume)
      throw InputError({{dir.string(),
                         "holds a sweep already (sweep.json): --resume continues "
                         "it; remove the folder to start again; nothing was "
                         "overwritten"}},
                       "sweep folder exists");
    std::ifstream in(sweep_json);
    json old;
    try {
      old = json::parse(in);
    } catch (const json::exception& e) {
      throw InputError({{sweep_json.string(), std::string("not valid JSON: ") + e.what()}},
                       "bad sweep.json");
    }
    if (!same_members(old.value("members", json::array()), members))
      throw InputError({{sweep_json.string(),
                         "the study's members differ from those of the sweep in this folder "
                         "(axes or member_folder changed): --resume continues the same study "
                         "only; nothing was overwritten"}},
                       "different study");
  } else if (fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
    throw InputError({{dir.string(),
                       "exists and is not a sweep folder (no sweep.json); choose "
                       "another with --out; nothing was overwritten"}},
                     "folder exists");
  }
  if (o.dry_run) {
    fmt::print("study {}: {} member(s) of {}, output to {}\n", study.name, study.members.size(),
               study.scene, dir.string());
    for (const auto& m : study.members) {
      std::string sets;
      for (const auto& s : m.sets) sets += " --set " + s;
      fmt::print("  {}:{}\n", m.folder, sets);
    }
    return exit_ok;
  }

  fs::create_directories(dir / "members");
  write_file_atomically(sweep_json.string(), record.dump(2) + "\n");
  write_file_atomically((dir / "study.yaml").string(), study.text);
  std::vector<std::string> to_run;
  int skipped = 0;
  for (const auto& m : study.members) {
    const fs::path folder = dir / "members" / m.folder;
    if (o.resume) {
      const json r = read_member_result(folder.string());
      if (!r.is_null() && r.value("status", "") == "ok") {
        ++skipped;
        continue;
      }
    }
    fs::create_directories(folder);
    fs::remove(folder / "result.json", ec);
    json job = member_entry(m);
    job["scene"] = study.scene;
    job["threads"] = threads;
    job["measures"] = record["measures"];
    write_file_atomically((folder / "member.json").string(), job.dump(2) + "\n");
    to_run.push_back(folder.string());
  }
  if (skipped > 0)
    spdlog::info("--resume: {} member(s) complete, {} to run", skipped, to_run.size());
  if (to_run.empty()) {
    const ResultCounts c = collect_results(dir.string());
    spdlog::info("nothing to run; results in {}", (dir / "results.csv").string());
    return c.failed > 0 ? exit_members_failed : exit_ok;
  }

  if (launcher == "slurm") {
    const std::string script = (dir / "sweep.sbatch").string();
    write_file_atomically(script, slurm_script(study.name, dir.string(), to_run, study.resources,
                                               threads, self_executable()));
    const std::string job = submit_slurm(sbatch, script);
    write_file_atomically((dir / "slurm_job").string(), job + "\n");
    collect_results(dir.string());
    spdlog::info(
        "submitted job {}: {} member(s) as array tasks ({}); `solvo sweep collect {}` "
        "gathers the results",
        job, to_run.size(), script, dir.string());
    return exit_ok;
  }

  spdlog::info("study {}: {} member(s), {} at once, {} thread(s) each, in {}", study.name,
               to_run.size(), jobs, threads, dir.string());
  double collect_seconds = 0;
  int collections = 0;
  auto collect = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    collect_results(dir.string());
    collect_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++collections;
  };
  const PoolStats stats = run_pool(to_run, jobs, study.name, [&](std::size_t) { collect(); });
  // The sweep's own cost: the children's process time beyond their members' run time, and
  // the table's collection (bench/sweep_overhead reads these).
  double member_wall = 0;
  for (const auto& f : to_run) {
    const json r = read_member_result(f);
    if (!r.is_null()) member_wall += r.value("wall_s", 0.0);
  }
  json extra{{"launcher", "local"},
             {"jobs", jobs},
             {"threads_per_member", threads},
             {"members_run", to_run.size()},
             {"pool_wall_s", stats.wall},
             {"summed_process_wall_s", stats.summed_process_wall},
             {"summed_member_wall_s", member_wall},
             {"collect_s_mean", collections ? collect_seconds / collections : 0.0},
             {"interrupted", stats.interrupted}};
  const ResultCounts c = collect_results(dir.string(), extra);
  spdlog::info("{} member(s): {} ok, {} failed{}; results in {}", c.members, c.ok, c.failed,
               c.pending ? fmt::format(", {} not run", c.pending) : "",
               (dir / "results.csv").string());
  if (stats.interrupted) {
    spdlog::warn("stopped by a signal: `solvo sweep {} --resume` continues", o.study);
    return exit_interrupted;
  }
  return c.failed > 0 ? exit_members_failed : exit_ok;
}

int sweep_collect(const std::string& dir) {
  const ResultCounts c = collect_results(dir);
  spdlog::info("{} member(s): {} ok, {} failed, {} pending; results in {}", c.members, c.ok,
               c.failed, c.pending, (fs::path(dir) / "results.csv").string());
  return c.failed > 0 ? exit_members_failed : exit_ok;
}

}  // namespace solvo::app
