#pragma once
// Samplers turn a shape into particles. A sampler is a plugin of kind `sampler`: it reads
// its own parameters (seed, iterations, ...) like any plugin and is handed a SamplingTask.
// Every sampler is deterministic for its parameters (seed included) on a given backend.
#include <cstdint>
#include <string>
#include <vector>

#include "solvo/backend.hpp"
#include "solvo/error.hpp"
#include "solvo/geometry/sdf_grid.hpp"
#include "solvo/plugin.hpp"
#include "solvo/vec3.hpp"

namespace solvo::geometry {

struct SamplingTask {
  Backend* backend = nullptr;  ///< where samplers with kernels run
  const SdfGrid* sdf = nullptr;
  double volume = 0;       ///< the shape's volume (m^3)
  double spacing = 0;      ///< target particle spacing h: each sample stands for h^3
  std::int64_t count = 0;  ///< the number of samples wanted: V / h^3 when set from spacing
};

class Sampler : public Plugin {
 public:
  void setup(Simulation&) final {
    throw Error("a sampler is not a simulation plugin: name it under a solid's `sampler`");
  }
  /// The sample positions, all inside the shape.
  virtual std::vector<Vec3> sample(const SamplingTask& task) = 0;
  /// The sampler's parameters as text, for the samples cache key.
  virtual std::string key() const = 0;
};

/// Checks that the task can be sampled (a spacing that fits in the shape, a count that
/// is positive and fits in memory); throws Error naming `what` (the shape) otherwise.
void check_sampling_task(const SamplingTask& task, const std::string& what);

}  // namespace solvo::geometry
