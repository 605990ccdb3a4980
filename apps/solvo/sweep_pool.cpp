#include "sweep_pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "solvo/atomic_file.hpp"
#include "solvo/error.hpp"
#include "sweep_member.hpp"

extern char** environ;

namespace solvo::app {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_pool_signal(int) {
  g_stop.store(true);
}

std::string duration_text(double s) {
  if (s < 60) return fmt::format("{:.0f}s", s);
  if (s < 3600) return fmt::format("{:.0f}m{:02.0f}s", std::floor(s / 60), std::fmod(s, 60));
  return fmt::format("{:.0f}h{:02.0f}m", std::floor(s / 3600), std::fmod(s, 3600) / 60);
}

pid_t spawn_member(const std::string& exe, const std::string& folder) {
  const std::string log = (fs::path(folder) / "log.txt").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // Its own process group (the pool forwards Ctrl-C to it), default signal handling.
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  std::string a0 = "solvo", a1 = "sweep", a2 = "member", a3 = folder;
  char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw Error("cannot start '" + exe + "' for " + folder + ": " + std::strerror(rc));
  return pid;
}

/// A child that ended without a result (killed, crashed): the pool records why.
void record_lost(const std::string& folder, int status) {
  if (!read_member_result(folder).is_null()) return;
  const std::string why =
      WIFSIGNALED(status)
          ? fmt::format("killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)))
          : fmt::format("exit code {} without a result", WEXITSTATUS(status));
  nlohmann::ordered_json r{{"status", "failed"},
                           {"exit_code", WIFEXITED(status) ? WEXITSTATUS(status) : -1},
                           {"error", why + "; see log.txt"}};
  write_file_atomically((fs::path(folder) / "result.json").string(), r.dump(2) + "\n");
}

}  // namespace

std::string self_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("cannot find the solvo binary (/proc/self/exe): " + ec.message());
  return p.string();
}

PoolStats run_pool(const std::vector<std::string>& folders, int jobs, const std::string& label,
                   const std::function<void(std::size_t)>& done) {
  const std::string exe = self_executable();
  PoolStats stats;
  g_stop = false;
  struct sigaction sa {
  }, old_int{}, old_term{};
  sa.sa_handler = on_pool_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  struct Restore {
    struct sigaction i, t;
    ~Restore() {
      sigaction(SIGINT, &i, nullptr);
      sigaction(SIGTERM, &t, nullptr);
    }
  } restore{old_int, old_term};

  const bool tty = isatty(STDERR_FILENO);
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  std::size_t next = 0, finished = 0;
  const auto start = Clock::now();
  std::string last_key;
  auto progress = [&](bool final) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    std::string eta = "?";
    if (finished > 0)
      eta = duration_text(elapsed / double(finished) * double(folders.size() - finished));
    const std::string line = fmt::format(
        "sweep {}: {}/{} done, {} running, {} failed, {} elapsed, ETA {}", label, finished,
        folders.size(), running.size(), stats.failed, duration_text(elapsed), final ? "0s" : eta);
    if (tty) {
      std::fprintf(stderr, "\r%s\033[K%s", line.c_str(), final ? "\n" : "");
    } else if (const std::string key = fmt::format("{} {}", finished, stats.failed);
               key != last_key) {
      // Not a terminal: a line when a member ends.
      std::fprintf(stderr, "%s\n", line.c_str());
      last_key = key;
    }
  };
  auto stop_all = [&] {
    for (const auto& [pid, m] : running) kill(-pid, SIGTERM);
  };
  bool stopping = false, changed = false;
  auto last_tick = Clock::now();
  while ((next < folders.size() && !stopping) || !running.empty()) {
    if (g_stop && !stopping) {
      stopping = stats.interrupted = true;
      spdlog::warn("stopping: {} running member(s) finish their step and stop", running.size());
      stop_all();
    }
    while (!stopping && running.size() < std::size_t(jobs) && next < folders.size()) {
      const pid_t pid = spawn_member(exe, folders[next]);
      running[pid] = {next, Clock::now()};
      ++next;
      changed = true;
    }
    if (changed) {
      progress(false);
      changed = false;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      auto it = running.find(pid);
      if (it == running.end()) continue;
      const auto [index, began] = it->second;
      running.erase(it);
      const double wall = std::chrono::duration<double>(Clock::now() - began).count();
      stats.process_wall.push_back(wall);
      stats.summed_process_wall += wall;
      record_lost(folders[index], status);
      const auto r = read_member_result(folders[index]);
      const bool ok = !r.is_null() && r.value("status", "") == "ok";
      ++finished;
      (ok ? stats.ok : stats.failed)++;
      if (done) done(index);
      changed = true;  // drawn once the next member has started
      continue;
    }
    if (pid < 0 && errno != EINTR && errno != ECHILD) throw Error("waitpid failed");
    if (stopping && Clock::now() - last_tick > std::chrono::seconds(20)) {
      // A member that did not stop within 20 s of SIGTERM: killed.
      for (const auto& [p, m] : running) kill(-p, SIGKILL);
      last_tick = Clock::now();
    }
    if (!stopping) last_tick = Clock::now();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    static auto last_draw = Clock::now();
    if (Clock::now() - last_draw > std::chrono::seconds(1)) {
      last_draw = Clock::now();
      progress(false);
    }
  }
  stats.wall = std::chrono::duration<double>(Clock::now() - start).count();
  progress(true);
  return stats;
}

}  // namespace solvo::app
