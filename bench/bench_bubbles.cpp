// The bubbles plugin's step (gathering the fluid into its own grid, interpolating the fluid's
// velocity at every bubble, the rise and the Brownian step, removal, spawning) for 1 000 000
// bubbles in a still fluid lattice of about 100 000 particles, and the whole step (with the
// neighbour grid that sorts every particle, bubbles included). The fluid never moves (no
// fluid solver: only the bubbles are timed); the bubbles fill its lower half, rise at the
// Stokes speed and diffuse, so that few reach the surface during the run.
// Prints the figures and writes JSON stamped with the commit, date, machine and command.
//
// Both interpolations are timed: sph (the sum over each bubble's neighbours) and nodes (the
// sums at a lattice of h / 2, trilinear to the bubbles).
//
// usage: bench_bubbles [--backend B] [--threads T] [--bubbles N] [--fluid N] [--steps S]
//                      [--interpolation sph|nodes|both] [--out F]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "bench_support.hpp"
#include "solvo/builtin_plugins.hpp"
#include "solvo/phase.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"
#include "solvo/sph/settings.hpp"

using namespace solvo;

namespace {

constexpr double dx = 0.005, rho0 = 1000;

/// A cube of side n dx of fluid at rest, published as a fluid solver would.
class StillFluid final : public Plugin {
 public:
  explicit StillFluid(int n) : n_(n) {}
  void setup(Simulation& sim) override {
    ParticleSet& ps = sim.particles();
    ps.add_field(sph::columns::mass, "kg");
    ps.add_field(sph::columns::density, "kg/m^3");
    std::vector<Vec3> x;
    for (int k = 0; k < n_; ++k)
      for (int j = 0; j < n_; ++j)
        for (int i = 0; i < n_; ++i)
          x.push_back(Vec3{Real((i + 0.5) * dx), Real((j + 0.5) * dx), Real((k + 0.5) * dx)});
    const Index first = ps.append(std::int64_t(x.size()));
    ps.upload(columns::position, x, first);
    ps.upload(columns::phase, std::vector<std::int32_t>(x.size(), phase::fluid), first);
    ps.upload(sph::columns::mass, std::vector<Real>(x.size(), Real(rho0 * dx * dx * dx)), first);
    ps.upload(sph::columns::density, std::vector<Real>(x.size(), Real(rho0)), first);
    const double side = n_ * dx;
    sim.set_domain({0, 0, 0}, {Real(side), Real(side), Real(side * 1.2)}, "bench");
    sim.request_neighbours(Real(2 * dx));
    sim.share(sph::Settings{Real(2 * dx), Real(rho0), 20, sph::Kernel::muller});
    sim.share(sph::HydrostaticState{{0, 0, 1}, side, rho0, 9.81, 1e5, 7});
  }

 private:
  int n_;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_bubbles: the bubbles plugin's step for many bubbles in a still fluid"};
  std::string backend_name = "openmp", out = "bench_bubbles.json", interpolation = "both";
  int threads = 0, steps = 20;
  long long bubbles = 1000000, fluid = 100000;
  app.add_option("--backend", backend_name, "openmp or cuda")
      ->check(CLI::IsMember({"openmp", "cuda"}));
  app.add_option("--threads", threads, "OpenMP threads, 0 for all")->check(CLI::Range(0, 4096));
  app.add_option("--bubbles", bubbles, "bubbles")->check(CLI::Range(1LL, 100000000LL));
  app.add_option("--fluid", fluid, "fluid particles (a cube of them)")
      ->check(CLI::Range(1000LL, 100000000LL));
  app.add_option("--steps", steps, "steps timed (after 3 of warm-up)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--interpolation", interpolation, "the bubbles' interpolation: sph, nodes or both")
      ->check(CLI::IsMember({"sph", "nodes", "both"}));
  app.add_option("--out", out, "JSON file to write");
  CLI11_PARSE(app, argc, argv);
  std::string command = "bench_bubbles";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];

  register_builtin_plugins();
  auto backend = make_backend(backend_name, BackendOptions{threads, 0});
  const int n = int(std::lround(std::cbrt(double(fluid))));
  const double fluid_particles = double(n) * n * n;
  std::printf("bubbles on %s: %lld bubbles in %.0f fluid particles, %d steps timed\n",
              backend->description().c_str(), bubbles, fluid_particles, steps);
  nlohmann::json runs = nlohmann::json::array();
  std::string summary = std::to_string(bubbles) + " bubbles in " +
                        std::to_string((long long)fluid_particles) + " fluid, median ms/step:";
  for (const std::string mode : {"sph", "nodes"}) {
    if (interpolation != "both" && interpolation != mode) continue;
    TimeSettings t;
    t.end_time = 1e9;
    t.dt_max = 1e-3;
    Simulation sim(*backend, t);
    sim.add_plugin("fluid", std::make_unique<StillFluid>(n));
    sim.add_plugin("bubbles",
                   bench::make_plugin(
                       PluginKind::phenomenon, "bubbles",
                       {{"diffusion", "1e-6"}, {"drag_law", "stokes"}, {"interpolation", mode}}));
    sim.set_profiling(true);  // the bubbles' own work timed apart (the device waited for)
    sim.initialise();
    {  // bubbles uniform in the lower half of the fluid, radius 100 um (rise 2.2 cm/s)
      std::mt19937 rng(1);
      const double side = n * dx;
      std::uniform_real_distribution<double> u(0.1 * side, 0.9 * side), z(0.1 * side, 0.5 * side);
      std::vector<Vec3> x(static_cast<std::size_t>(bubbles));
      for (Vec3& p : x) p = Vec3{Real(u(rng)), Real(u(rng)), Real(z(rng))};
      ParticleSet& ps = sim.particles();
      const Index first = ps.append(bubbles);
      ps.upload(columns::position, x, first);
      ps.upload(columns::phase, std::vector<std::int32_t>(x.size(), phase::bubble), first);
      ps.upload("radius", std::vector<Real>(x.size(), Real(1e-4)), first);
      ps.upload("bubble_seen", std::vector<std::int32_t>(x.size(), 1), first);
    }
    for (int k = 0; k < 3; ++k) sim.advance();
    const auto bubble_seconds = [&] {
      for (const auto& w : sim.profile())
        if (w.what == "neighbours/bubbles") return w.seconds;
      return 0.0;
    };
    std::vector<double> bubble_ms, step_ms;
    for (int s = 0; s < steps; ++s) {
      const double before = bubble_seconds();
      const auto t0 = std::chrono::steady_clock::now();
      sim.advance();
      backend->synchronize();
      step_ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      bubble_ms.push_back(1e3 * (bubble_seconds() - before));
    }
    std::int64_t left = 0;
    for (const std::int32_t p : sim.particles().download(columns::phase))
      left += p == phase::bubble;
    const double b_med = median(bubble_ms), s_med = median(step_ms);
    std::printf(
        "  %-5s bubbles' step: median %.1f ms (min %.1f, max %.1f); whole step (with the "
        "neighbour grid of every particle) %.1f ms; %lld bubbles left\n",
        mode.c_str(), b_med, *std::min_element(bubble_ms.begin(), bubble_ms.end()),
        *std::max_element(bubble_ms.begin(), bubble_ms.end()), s_med, (long long)left);
    char line[160];
    std::snprintf(line, sizeof line, " %s %.1f (whole step %.1f)", mode.c_str(), b_med, s_med);
    summary += line;
    runs.push_back({{"backend", backend->description()},
                    {"interpolation", mode},
                    {"bubbles", bubbles},
                    {"bubbles_left", left},
                    {"fluid_particles", fluid_particles},
                    {"steps", steps},
                    {"bubbles_step_ms", bubble_ms},
                    {"whole_step_ms", step_ms},
                    {"bubbles_step_median_ms", b_med},
                    {"whole_step_median_ms", s_med}});
  }
  nlohmann::json j = {{"benchmark", "bubbles"},
                      {"machine", bench::machine() + ", " + backend->description()},
                      {"date", bench::utc("%Y-%m-%d")},
                      {"commit", git_revision()},
                      {"command", command},
                      {"summary", summary},
                      {"runs", runs}};
  std::ofstream(out) << j.dump(2) << "\n";
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
