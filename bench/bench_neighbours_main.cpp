// bench_neighbours [--backend openmp|cuda] [--threads N] [--sizes 100000,1000000]
//                  [--repetitions R] [--out FILE.json]
// Standalone (no CLI11 or spdlog) so that it builds on a machine with only a compiler and
// the CUDA toolkit. `solvo bench neighbours` runs the same code.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "neighbour_bench.hpp"
#include "solvo/error.hpp"

int main(int argc, char** argv) {
  std::string backend_name = "openmp", out = "bench_neighbours.json";
  solvo::BackendOptions backend_options;
  solvo::bench::NeighbourBenchOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_neighbours: %s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--backend") {
      backend_name = value();
    } else if (arg == "--threads") {
      backend_options.threads = std::atoi(value().c_str());
    } else if (arg == "--repetitions") {
      options.repetitions = std::atoi(value().c_str());
    } else if (arg == "--out") {
      out = value();
    } else if (arg == "--sizes") {
      options.sizes.clear();
      std::stringstream s(value());
      std::string item;
      while (std::getline(s, item, ',')) options.sizes.push_back(std::atoll(item.c_str()));
    } else {
      std::fprintf(stderr, "bench_neighbours: unknown option '%s'\n", arg.c_str());
      return 2;
    }
  }
  try {
    auto backend = solvo::make_backend(backend_name, backend_options);
    const auto results = solvo::bench::run_neighbour_bench(*backend, options);
    std::ofstream(out) << results.dump(2) << '\n';
    std::printf("wrote %s\n", out.c_str());
  } catch (const solvo::Error& e) {
    std::fprintf(stderr, "bench_neighbours: %s\n", e.what());
    return 1;
  }
  return 0;
}
