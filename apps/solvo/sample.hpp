#pragma once
// `solvo sample SHAPE --sampler NAME (--spacing H | --count N) --out FILE`: samples a
// shape, writes the particles (FILE.h5 + FILE.xdmf, FILE.pvd + FILE_000000.vtp) and the
// quality metrics (FILE.json), and prints the metrics.
#include <cstdint>
#include <string>
#include <vector>

namespace solvo::app {

struct SampleOptions {
  std::string shape;  ///< mesh file, shape YAML file, inline YAML, or a shape type name
  std::string sampler = "sph";
  std::vector<std::string> params;  ///< sampler parameters, KEY=VALUE
  double spacing = 0;
  std::int64_t count = 0;
  double density = 1000;
  double support_factor = 2;
  std::string out;
  std::string backend = "openmp";
  int threads = 0;
  bool use_cache = true;
};

int sample_shape(const SampleOptions& options);

}  // namespace solvo::app
