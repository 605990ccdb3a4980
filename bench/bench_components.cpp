// Region growing (connected components) as in the paper's section 6.1 test: 2 bodies of
// 70 000 particles and 4 of 35 000, on a jittered lattice, linked within 1.5 spacings;
// the neighbour grid is built beforehand (the fluid has it), so only labelling is timed.
// Prints the figures and writes JSON.
// The link graph (found once, then reused) is timed too: its build and labelling on it.
// usage: bench_components [--backend B] [--out F] [--algorithm NAME] (NAME: one of
// label_propagation, union_find, link_graph_build, link_graph)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "solvo/connected_components.hpp"
#include "solvo/particle_set.hpp"

using namespace solvo;

int main(int argc, char** argv) {
  std::string backend_name = "openmp", out = "bench_components.json", only;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--backend")) backend_name = argv[i + 1];
    if (!std::strcmp(argv[i], "--out")) out = argv[i + 1];
    if (!std::strcmp(argv[i], "--algorithm")) only = argv[i + 1];
  }
  auto backend = make_backend(backend_name, BackendOptions{0, 0});
  Backend& b = *backend;
  nlohmann::json results = nlohmann::json::array();
  const float d = 0.01f;
  for (int bodies : {2, 4}) {
    const int per_body = 140000 / bodies;
    const double radius = std::cbrt(3.0 * per_body / (4 * 3.14159265358979)) * d;
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-0.1f, 0.1f);
    std::vector<Vec3> x;
    std::vector<std::int32_t> group;
    for (int body = 0; body < bodies; ++body) {
      const Vec3 centre{float(body) * float(2.5 * radius), 0, 0};
      const int n = int(radius / d) + 1;
      int made = 0;
      for (int i = -n; i <= n && made < per_body; ++i)
        for (int j = -n; j <= n && made < per_body; ++j)
          for (int k = -n; k <= n && made < per_body; ++k) {
            const Vec3 p{d * (float(i) + u(rng)), d * (float(j) + u(rng)), d * (float(k) + u(rng))};
            if (norm(p) > float(radius)) continue;
            x.push_back(centre + p);
            group.push_back(body);
            ++made;
          }
    }
    ParticleSet ps(b);
    ps.append(Index(x.size()));
    ps.upload("position", x);
    ps.upload("body", group);
    const float h = 2 * d;
    NeighbourGrid grid(b, {float(-radius) - h, float(-radius) - h, float(-radius) - h},
                       {float(2.5 * radius * bodies) + h, float(radius) + h, float(radius) + h}, h,
                       2);
    grid.build(ps);
    Buffer<Index> labels(b, ps.size());
    // Median of 10 timed runs after 2 warm-up runs; prints and records it.
    const auto timed = [&](const std::string& name, auto&& label) {
      if (!only.empty() && only != name) return;
      std::vector<double> ms;
      ComponentsResult r;
      for (int rep = 0; rep < 12; ++rep) {
        b.synchronize();
        const auto t0 = std::chrono::steady_clock::now();
        r = label();
        b.synchronize();
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
      }
      std::sort(ms.begin() + 2, ms.end());
      const double median = ms[2 + (ms.size() - 2) / 2];
      std::cout << bodies << " x " << per_body << " particles, " << name << ": " << median
                << " ms (" << r.components << " components, " << r.sweeps << " sweeps) on "
                << b.description() << "\n";
      results.push_back({{"bodies", bodies},
                         {"particles_per_body", per_body},
                         {"algorithm", name},
                         {"median_ms", median},
                         {"components", r.components},
                         {"sweeps", r.sweeps},
                         {"backend", b.description()}});
    };
    const auto pos = ps.field<Vec3>("position");
    const auto body = ps.field<std::int32_t>("body");
    const auto id = ps.field<std::int32_t>("id");
    for (auto algorithm : {ComponentAlgorithm::label_propagation, ComponentAlgorithm::union_find})
      timed(to_string(algorithm), [&] {
        return connected_components(b, grid.view(), pos, body, 1.5f * d, labels.view(), algorithm);
      });
    // The link graph: its one-off build, then labelling on it (what region growing costs
    // each step once the graph exists).
    std::unique_ptr<LinkGraph> graph;
    timed("link_graph_build", [&] {
      graph = std::make_unique<LinkGraph>(b, grid.view(), pos, body, id, 1.5f * d);
      return ComponentsResult{};
    });
    if (!graph) graph = std::make_unique<LinkGraph>(b, grid.view(), pos, body, id, 1.5f * d);
    timed("link_graph", [&] { return connected_components(b, *graph, body, id, labels.view()); });
  }
  std::ofstream(out) << results.dump(2) << "\n";
  std::cout << "wrote " << out << "\n";
  return 0;
}
