// grid: the points of a cubic lattice of spacing h that lie inside the shape ("simple grid
// sampling" in the paper's section 5.1). Regular, so it shows serrated surfaces and
// anisotropy; the reference the blue-noise samplers are compared with.
//
// | key    | type | default   | unit | doc                                              |
// |--------|------|-----------|------|--------------------------------------------------|
// | offset | vec3 | [0, 0, 0] | 1    | lattice shift, in spacings (each in [0, 1))       |
#include <cmath>

#include "solvo/geometry/sampler.hpp"
#include "solvo/registry.hpp"

namespace solvo::sampler_grid {

class GridSampler final : public geometry::Sampler {
 public:
  static constexpr const char* doc = "cubic lattice points inside the shape";
  static void declare(Schema& s) {
    s.vec3("offset", std::array<double, 3>{0, 0, 0}, "1",
           "shift of the lattice in spacings, each component in [0, 1)");
  }
  explicit GridSampler(const Parameters& p) : offset_(p.vec3("offset")) {
    for (int a = 0; a < 3; ++a)
      if (!(at(offset_, a) >= 0 && at(offset_, a) < 1))
        throw Error("grid: every component of offset must lie in [0, 1) (" + p.location("offset") +
                    ")");
  }

  std::vector<Vec3> sample(const geometry::SamplingTask& task) override {
    const geometry::SdfGrid& sdf = *task.sdf;
    const geometry::SdfView view = sdf.host_view();
    const double h = task.spacing;
    // The lattice is anchored at the grid's centre so that symmetric shapes sample
    // symmetrically.
    std::int64_t n[3];
    double start[3];
    for (int a = 0; a < 3; ++a) {
      const double extent = sdf.cell() * (sdf.nodes(a) - 1);
      const double centre = sdf.origin()[a] + 0.5 * extent;
      const std::int64_t half = std::int64_t(std::ceil(0.5 * extent / h)) + 1;
      n[a] = 2 * half + 1;
      start[a] = centre - double(half) * h + double(at(offset_, a)) * h;
    }
    std::vector<Vec3> out;
    for (std::int64_t k = 0; k < n[2]; ++k)
      for (std::int64_t j = 0; j < n[1]; ++j)
        for (std::int64_t i = 0; i < n[0]; ++i) {
          const Vec3 p{Real(start[0] + double(i) * h), Real(start[1] + double(j) * h),
                       Real(start[2] + double(k) * h)};
          if (view.distance(p) < 0) out.push_back(p);
        }
    return out;
  }
  std::string key() const override { return "grid(" + to_string(offset_) + ")"; }

 private:
  Vec3 offset_;
};

}  // namespace solvo::sampler_grid

SOLVO_REGISTER_PLUGIN(sampler, grid, solvo::sampler_grid::GridSampler)
