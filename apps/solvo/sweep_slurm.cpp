#include "sweep_slurm.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "solvo/error.hpp"

extern char** environ;

namespace solvo::app {

namespace fs = std::filesystem;

std::string find_in_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  for (std::string dir; std::getline(ss, dir, ':');) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / program;
    if (access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate))
      return candidate.string();
  }
  return {};
}

namespace {
/// A word for bash, in single quotes.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

std::string slurm_script(const std::string& name, const std::string& dir,
                         const std::vector<std::string>& folders, const StudyResources& r,
                         int threads, const std::string& exe) {
  const int cpus = r.cpus_per_task > 0 ? r.cpus_per_task : std::max(threads, 1);
  std::string s =
      "#!/bin/bash\n# Written by solvo sweep: one member of study '" + name + "' per array task.\n";
  s += "#SBATCH --job-name=" + name + "\n";
  s += fmt::format("#SBATCH --array=0-{}\n", folders.size() - 1);
  s += fmt::format("#SBATCH --cpus-per-task={}\n", cpus);
  s += "#SBATCH --ntasks=1\n";
  s += "#SBATCH --time=" + r.time_limit + "\n";
  if (!r.partition.empty()) s += "#SBATCH --partition=" + r.partition + "\n";
  if (r.gpus > 0) s += fmt::format("#SBATCH --gres=gpu:{}\n", r.gpus);
  s += "#SBATCH --output=" + (fs::path(dir) / "slurm-%A_%a.out").string() + "\n";
  s += "set -u\nfolders=(\n";
  for (const auto& f : folders) s += "  " + quoted(f) + "\n";
  s += ")\nfolder=${folders[$SLURM_ARRAY_TASK_ID]}\n";
  s += "exec " + quoted(exe) + " sweep member \"$folder\" >\"$folder/log.txt\" 2>&1\n";
  return s;
}

std::string submit_slurm(const std::string& sbatch, const std::string& script) {
  int out[2];
  if (pipe(out) != 0) throw Error("cannot start sbatch: pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, out[1], 2);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  std::string a0 = sbatch, a1 = "--parsable", a2 = script;
  char* argv[] = {a0.data(), a1.data(), a2.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, sbatch.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out[1]);
  if (rc != 0) {
    close(out[0]);
    throw Error("cannot start '" + sbatch + "': " + std::strerror(rc));
  }
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = read(out[0], buffer, sizeof buffer)) > 0;) text.append(buffer, size_t(n));
  close(out[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error("sbatch failed: " + (text.empty() ? std::string("no message") : text));
  // --parsable: "JOBID" or "JOBID;CLUSTER" (warnings may come on lines before it).
  const auto line = text.substr(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
  return line.substr(0, line.find(';'));
}

}  // namespace solvo::app
