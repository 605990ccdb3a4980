// The rigid_bodies plugin's step (load gathering, body update, particle move) at a fixed
// total particle count split over 1, 10 and 100 dynamic bodies: cubes of random points,
// falling under gravity, no fluid, no container. The loads are one pass over the particles
// keyed by body id, so the time per step should not grow with the body count.
// Contact between bodies and splitting are off: both are neighbour work per particle, the
// same for any number of bodies, and would time the neighbour grid instead.
// Prints a table and writes JSON stamped with the commit, date, machine and command.
//
// usage: bench_rigid_bodies [--backend B] [--threads T] [--particles N] [--steps S] [--out F]
// (--help: the options)
#include <sys/utsname.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "bench_support.hpp"
#include "solvo/builtin_plugins.hpp"
#include "solvo/geometry/shape_catalog.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/solids/solids.hpp"
#include "solvo/sph/phase_change.hpp"
#include "solvo/sph/rigid_contracts.hpp"

using namespace solvo;

namespace {

const double spacing = 0.01;  // m, the mean distance of the particles

/// `bodies` dynamic cubes of particles / bodies random points each (the random sampler
/// gives exactly the count asked for), side by side.
std::vector<solids::SolidSpec> cubes(int bodies, int particles) {
  const int per_body = particles / bodies;
  const double edge = std::cbrt(double(per_body)) * spacing;
  const int row = int(std::ceil(std::sqrt(double(bodies))));
  std::vector<solids::SolidSpec> specs;
  for (int k = 0; k < bodies; ++k) {
    solids::SolidSpec s;
    s.name = "cube" + std::to_string(k);
    s.location = "bench";
    const double pitch = edge + 2 * spacing;
    s.shape = geometry::make_transformed(
        geometry::make_box({edge, edge, edge}),
        {{(k % row) * pitch, 1, (k / row) * pitch}, geometry::Mat3d::identity(), 1});
    s.sampler_name = "random";
    auto sampler =
        bench::make_plugin(PluginKind::sampler, "random", {{"seed", std::to_string(k + 1)}});
    s.sampler.reset(dynamic_cast<geometry::Sampler*>(sampler.release()));
    s.count = per_body;
    s.cache = false;
    s.density = 500;
    s.motion = "dynamic";
    specs.push_back(std::move(s));
  }
  return specs;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_rigid_bodies: the rigid_bodies plugin's step for 1, 10 and 100 bodies"};
  std::string backend_name = "openmp", out = "bench_rigid_bodies.json";
  int threads = 0, particles = 100000, steps = 100;
  app.add_option("--backend", backend_name, "openmp or cuda")
      ->check(CLI::IsMember({"openmp", "cuda"}));
  app.add_option("--threads", threads, "OpenMP threads, 0 for all")->check(CLI::Range(0, 4096));
  app.add_option("--particles", particles, "particles in all, split over the bodies")
      ->check(CLI::Range(100, 100000000));
  app.add_option("--steps", steps, "steps timed (after 5 of warm-up)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--out", out, "JSON file to write");
  CLI11_PARSE(app, argc, argv);
  std::string command = "bench_rigid_bodies";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  register_builtin_plugins();
  auto backend = make_backend(backend_name, BackendOptions{threads, 0});
  Backend& b = *backend;
  nlohmann::json rows = nlohmann::json::array();
  std::printf("rigid_bodies step on %s, %d steps of each timed after 5\n", b.description().c_str(),
              steps);
  std::printf("%8s %10s %14s %11s %11s %12s\n", "bodies", "particles", "median ms/step", "min ms",
              "max ms", "ns/particle");
  // The three scenes side by side, their steps interleaved: a machine busy with other work
  // slows all three alike, and the median of each discards the steps it hit hardest.
  const int counts[3] = {1, 10, 100};
  std::vector<std::unique_ptr<Simulation>> sims;
  for (int bodies : counts) {
    TimeSettings t;
    t.end_time = 1e9;
    t.dt_max = 1e-4;
    auto sim = std::make_unique<Simulation>(b, t);
    sim->set_domain({-1, -1, -1}, {10, 3, 10}, "bench");
    sim->add_plugin("solids", std::make_unique<solids::Solids>(cubes(bodies, particles)));
    sim->add_plugin("rigid_bodies",
                    bench::make_plugin(PluginKind::rigid, "rigid_bodies",
                                       {{"split", "false"}, {"body_contact", "false"}}));
    sim->initialise();
    for (int k = 0; k < 5; ++k) sim->advance();  // warm-up: buffers sized, caches filled
    sims.push_back(std::move(sim));
  }
  std::vector<double> ms[3];
  for (int k = 0; k < steps; ++k)
    for (int s = 0; s < 3; ++s) {
      b.synchronize();
      const auto t0 = std::chrono::steady_clock::now();
      sims[s]->advance();
      b.synchronize();
      ms[s].push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
  for (int s = 0; s < 3; ++s) {
    std::sort(ms[s].begin(), ms[s].end());
    const double median = ms[s][ms[s].size() / 2];
    const Index n = sims[s]->particles().size();
    std::printf("%8d %10lld %14.3f %11.3f %11.3f %12.2f\n", counts[s], static_cast<long long>(n),
                median, ms[s].front(), ms[s].back(), 1e6 * median / double(n));
    rows.push_back({{"bodies", counts[s]},
                    {"particles", n},
                    {"steps", steps},
                    {"median_ms_per_step", median},
                    {"min_ms_per_step", ms[s].front()},
                    {"max_ms_per_step", ms[s].back()}});
  }
  std::string medians, bodies;
  for (const auto& r : rows) {
    char m[32];
    std::snprintf(m, sizeof m, "%.3g", r["median_ms_per_step"].get<double>());
    medians += (medians.empty() ? "" : "/") + std::string(m);
    bodies += (bodies.empty() ? "" : "/") + std::to_string(r["bodies"].get<int>());
  }
  const std::string summary = std::to_string(rows.front()["particles"].get<long long>()) +
                              " particles: median " + medians + " ms/step at " + bodies +
                              " bodies (" + b.description() + ")";
  const nlohmann::json doc{{"benchmark", "rigid_bodies"},
                           {"commit", git_revision()},
                           {"date", bench::utc("%Y-%m-%d")},
                           {"time", bench::utc("%H:%M:%SZ")},
                           {"machine", bench::machine()},
                           {"backend", b.description()},
                           {"command", command},
                           {"summary", summary},
                           {"results", rows}};
  std::ofstream(out) << doc.dump(2) << "\n";
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
