#pragma once
// Neighbour-search benchmark: grid build (cell index, counting sort, reorder of every
// column) and one neighbour pass (a poly6-shaped density sum) per backend and size.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solvo/backend.hpp"

namespace solvo::bench {

struct NeighbourBenchOptions {
  std::vector<long long> sizes{100000, 1000000};
  int repetitions = 20;
  double particles_per_cell = 8;  ///< SPH-like: spacing h/2
};

/// Runs the benchmark on `backend`, prints a table line per size and returns the figures.
nlohmann::json run_neighbour_bench(Backend& backend, const NeighbourBenchOptions& options);

}  // namespace solvo::bench
