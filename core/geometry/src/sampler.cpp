#include "solvo/geometry/sampler.hpp"

#include <cmath>

namespace solvo::geometry {

void check_sampling_task(const SamplingTask& t, const std::string& what) {
  if (!t.sdf || !t.backend) throw Error(what + ": sampling task without a shape or backend");
  if (!(t.volume > 0)) throw Error(what + ": the shape encloses no volume");
  if (!(t.spacing > 0) || !std::isfinite(t.spacing))
    throw Error(what + ": the particle spacing must be positive");
  const double thickest = -t.sdf->min_value();  // radius of the largest inscribed ball
  if (t.spacing > 2 * thickest)
    throw Error(what + ": the spacing " + std::to_string(t.spacing) +
                " m is larger than the shape (its thickest part is " +
                std::to_string(2 * thickest) + " m across)");
  constexpr std::int64_t max_count = 100'000'000;
  if (t.count < 1 || t.count > max_count)
    throw Error(what + ": " + std::to_string(t.count) + " samples cannot be made (1 to " +
                std::to_string(max_count) + ")");
}

}  // namespace solvo::geometry
