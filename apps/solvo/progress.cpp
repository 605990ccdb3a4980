#include "progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace solvo::app {

namespace {
std::string clock(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = long(s + 0.5);
  return t >= 3600 ? fmt::format("{}:{:02}:{:02}", t / 3600, t / 60 % 60, t % 60)
                   : fmt::format("{:02}:{:02}", t / 60, t % 60);
}
}  // namespace

Progress::Mode Progress::detect(bool quiet) {
  if (quiet) return Mode::quiet;
  return isatty(STDERR_FILENO) ? Mode::bar : Mode::lines;
}

Progress::Progress(Mode mode)
    : mode_(mode), start_(std::chrono::steady_clock::now()), last_(start_) {}

std::string Progress::status(const Simulation& sim, double wall) const {
  const double end = sim.settings().end_time;
  const double rate = wall > 0 ? double(sim.step()) / wall : 0;
  const double eta = sim.time() > 0 ? wall * (end - sim.time()) / sim.time() : NAN;
  return fmt::format("step {:>8}  t = {:.4g}/{:.4g} s  {:.0f} steps/s  ETA {}  {} particles",
                     sim.step(), sim.time(), end, rate, clock(eta), sim.particles().size());
}

void Progress::update(const Simulation& sim) {
  if (mode_ == Mode::quiet) return;
  const auto now = std::chrono::steady_clock::now();
  const auto every = mode_ == Mode::bar ? std::chrono::milliseconds(200) : std::chrono::seconds(5);
  if (now - last_ < every) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  if (mode_ == Mode::lines) {
    spdlog::info("{}", status(sim, wall));
    return;
  }
  const double end = sim.settings().end_time;
  const double fraction = end > 0 ? std::min(1.0, sim.time() / end) : 1.0;
  constexpr int width = 30;
  const int filled = int(fraction * width);
  std::fprintf(stderr, "\r[%s%s] %3.0f%%  %s\x1b[K", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), 100 * fraction, status(sim, wall).c_str());
  std::fflush(stderr);
}

void Progress::done(const Simulation& sim) {
  if (mode_ == Mode::bar) {
    last_ = {};
    update(sim);
    std::fprintf(stderr, "\n");
  }
}

}  // namespace solvo::app
