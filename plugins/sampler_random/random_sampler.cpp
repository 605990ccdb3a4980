// random: N points uniformly distributed in the shape (rejection sampling, seeded). No
// guarantee on gaps or clumps: the paper's section 5.1 shows fluid leaking into such
// solids; here for comparison.
//
// | key  | type    | default | doc                         |
// |------|---------|---------|-----------------------------|
// | seed | integer | 1       | random seed: same seed, same samples |
#include "solvo/geometry/sampler.hpp"
#include "solvo/geometry/uniform_points.hpp"
#include "solvo/registry.hpp"

namespace solvo::sampler_random {

class RandomSampler final : public geometry::Sampler {
 public:
  static constexpr const char* doc = "uniform random points inside the shape (seeded)";
  static void declare(Schema& s) {
    s.integer("seed", 1, "random seed: the same seed gives the same samples").at_least(0);
  }
  explicit RandomSampler(const Parameters& p) : seed_(std::uint64_t(p.integer("seed"))) {}

  std::vector<Vec3> sample(const geometry::SamplingTask& task) override {
    return geometry::uniform_points_inside(*task.sdf, task.count, seed_);
  }
  std::string key() const override { return "random(" + std::to_string(seed_) + ")"; }

 private:
  std::uint64_t seed_;
};

}  // namespace solvo::sampler_random

SOLVO_REGISTER_PLUGIN(sampler, random, solvo::sampler_random::RandomSampler)
