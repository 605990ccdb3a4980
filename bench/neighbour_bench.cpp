#include "neighbour_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

#include "neighbour_bench_kernels.hpp"
#include "solvo/buffer.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/particle_set.hpp"

namespace solvo::bench {

namespace {
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}
}  // namespace

nlohmann::json run_neighbour_bench(Backend& backend, const NeighbourBenchOptions& options) {
  nlohmann::json results = nlohmann::json::array();
  for (long long n : options.sizes) {
    // A jittered lattice in a cube, shuffled: particles_per_cell particles per cell of size h.
    const Real h = Real(0.02);
    const Real spacing = h / Real(std::cbrt(options.particles_per_cell));
    const int side = int(std::ceil(std::cbrt(double(n))));
    std::vector<Vec3> x;
    x.reserve(std::size_t(n));
    std::mt19937 rng(42);
    std::uniform_real_distribution<Real> jitter(Real(-0.1) * spacing, Real(0.1) * spacing);
    for (int k = 0; k < side && Index(x.size()) < n; ++k)
      for (int j = 0; j < side && Index(x.size()) < n; ++j)
        for (int i = 0; i < side && Index(x.size()) < n; ++i)
          x.push_back({(Real(i) + Real(0.5)) * spacing + jitter(rng),
                       (Real(j) + Real(0.5)) * spacing + jitter(rng),
                       (Real(k) + Real(0.5)) * spacing + jitter(rng)});
    std::shuffle(x.begin(), x.end(), rng);
    const Real extent = Real(side) * spacing;

    ParticleSet particles(backend);
    particles.append(Index(x.size()));
    particles.upload("position", x);
    NeighbourGrid grid(backend, {0, 0, 0}, {extent, extent, extent}, h);
    Buffer<Real> density(backend, particles.size());

    auto time = [&](auto&& f) {
      backend.synchronize();
      const auto t0 = Clock::now();
      f();
      backend.synchronize();
      return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    };
    const double first_build = time([&] { grid.build(particles); });
    std::vector<double> build, pass;
    for (int r = 0; r < options.repetitions; ++r) {
      build.push_back(time([&] { grid.build(particles); }));
      pass.push_back(time([&] {
        SOLVO_RUN_KERNEL(backend, bench_density_pass, grid.view(),
                         particles.field<Vec3>("position"), density.data());
      }));
    }
    // Mean neighbour count, as a check that the pass did SPH-sized work.
    std::vector<Real> d = density.to_host();
    const double h6 = std::pow(double(h), 6);
    double mean_weight = 0;
    for (Real v : d) mean_weight += double(v) / h6;
    mean_weight /= double(d.size());

    const double build_ms = median(build), pass_ms = median(pass);
    std::printf("%-34s n=%9lld  first build %8.3f ms  rebuild %8.3f ms  density pass %8.3f ms\n",
                backend.description().c_str(), n, first_build, build_ms, pass_ms);
    results.push_back({{"backend", backend.description()},
                       {"particles", n},
                       {"cells", grid.cell_count()},
                       {"first_build_ms", first_build},
                       {"rebuild_ms", build_ms},
                       {"density_pass_ms", pass_ms},
                       {"repetitions", options.repetitions},
                       {"mean_poly6_weight_sum", mean_weight}});
  }
  return results;
}

}  // namespace solvo::bench
