// poisson: Poisson-disk dart throwing in 3D, Bridson 2007, "Fast Poisson disk sampling in
// arbitrary dimensions": no two samples closer than r, grown from seeds by k tries in the
// shell [r, 2r] around active samples, with a background grid of cells r / sqrt(3) holding
// at most one sample. The shape is any SDF; disconnected parts get their own seeds.
//
// | key           | type    | default | unit | doc                                        |
// |---------------|---------|---------|------|--------------------------------------------|
// | seed          | integer | 1       |      | random seed                                |
// | attempts      | integer | 30      |      | tries around each active sample (Bridson k) |
// | radius_factor | real    | 0 (auto)| 1    | r in spacings; 0: chosen so N is near V/h^3 |
#include <algorithm>
#include <cmath>
#include <sstream>

#include "solvo/geometry/random.hpp"
#include "solvo/geometry/sampler.hpp"
#include "solvo/registry.hpp"

namespace solvo::sampler_poisson {

namespace {
constexpr double pi = 3.14159265358979323846;
}

class PoissonSampler final : public geometry::Sampler {
 public:
  static constexpr const char* doc =
      "Poisson-disk samples (Bridson 2007): random, no two closer than a radius r";
  static void declare(Schema& s) {
    s.integer("seed", 1, "random seed: the same seed gives the same samples").at_least(0);
    s.integer("attempts", 30, "candidates tried around each active sample (Bridson's k)")
        .range(1, 1000);
    s.real("radius_factor", 0.0, "1",
           "disk radius r in particle spacings; 0: calibrated so that the count is close to "
           "V / h^3 (one extra pass)")
        .range(0, 2);
  }
  explicit PoissonSampler(const Parameters& p)
      : seed_(std::uint64_t(p.integer("seed"))),
        attempts_(int(p.integer("attempts"))),
        radius_factor_(p.real("radius_factor")) {}

  std::vector<Vec3> sample(const geometry::SamplingTask& task) override {
    if (radius_factor_ > 0) return throw_darts(*task.sdf, radius_factor_ * task.spacing);
    // Bridson's samples fill space at about 0.6 / r^3; one trial pass measures it for
    // this shape, the second aims at the wanted count.
    const double r0 = 0.85 * task.spacing;
    const std::size_t n0 = throw_darts(*task.sdf, r0).size();
    const double r1 = r0 * std::cbrt(double(n0) / double(task.count));
    return throw_darts(*task.sdf, r1);
  }
  std::string key() const override {
    std::ostringstream s;
    s.precision(17);
    s << "poisson(" << seed_ << "," << attempts_ << "," << radius_factor_ << ")";
    return s.str();
  }

 private:
  std::vector<Vec3> throw_darts(const geometry::SdfGrid& sdf, double r) const {
    const geometry::SdfView view = sdf.host_view();
    geometry::Random rng(seed_);
    const double cell = r / std::sqrt(3.0);
    const geometry::Vec3d lo = sdf.origin();
    int n[3];
    for (int a = 0; a < 3; ++a)
      n[a] = std::max(1, int(std::ceil(sdf.cell() * (sdf.nodes(a) - 1) / cell)));
    std::vector<int> grid(static_cast<std::size_t>(n[0]) * n[1] * n[2], -1);
    auto cell_of = [&](const Vec3& p, int* c) {
      for (int a = 0; a < 3; ++a)
        c[a] = std::clamp(int((double(at(p, a)) - lo[a]) / cell), 0, n[a] - 1);
    };
    std::vector<Vec3> out;
    std::vector<int> active;
    const double r2 = r * r;
    auto fits = [&](const Vec3& p) {
      if (view.distance(p) >= 0) return false;
      int c[3];
      cell_of(p, c);
      for (int k = std::max(0, c[2] - 2); k <= std::min(n[2] - 1, c[2] + 2); ++k)
        for (int j = std::max(0, c[1] - 2); j <= std::min(n[1] - 1, c[1] + 2); ++j)
          for (int i = std::max(0, c[0] - 2); i <= std::min(n[0] - 1, c[0] + 2); ++i) {
            const int s = grid[(std::size_t(k) * n[1] + j) * n[0] + i];
            if (s >= 0 && double(norm2(out[std::size_t(s)] - p)) < r2) return false;
          }
      return true;
    };
    auto add = [&](const Vec3& p) {
      int c[3];
      cell_of(p, c);
      grid[(std::size_t(c[2]) * n[1] + c[1]) * n[0] + c[0]] = int(out.size());
      active.push_back(int(out.size()));
      out.push_back(p);
    };
    auto grow = [&] {
      while (!active.empty()) {
        const std::size_t pick = std::size_t(rng.below(active.size()));
        const Vec3 centre = out[std::size_t(active[pick])];
        bool placed = false;
        for (int t = 0; t < attempts_ && !placed; ++t) {
          // Uniform in the shell r <= |d| < 2r: radius by inverting the cubic CDF.
          const double u = rng.uniform(), z = 2 * rng.uniform() - 1, phi = 2 * pi * rng.uniform();
          const double rad = r * std::cbrt(1 + 7 * u), s = std::sqrt(1 - z * z);
          const Vec3 p = centre + Vec3{Real(rad * s * std::cos(phi)), Real(rad * s * std::sin(phi)),
                                       Real(rad * z)};
          if (fits(p)) {
            add(p);
            placed = true;
          }
        }
        if (!placed) {
          active[pick] = active.back();
          active.pop_back();
        }
      }
    };
    // Seeds: random points over the whole box, so that every part of a disconnected shape
    // is reached; each accepted seed grows until its region is full.
    const double box_volume = double(n[0]) * n[1] * n[2] * cell * cell * cell;
    const std::int64_t seeds = std::int64_t(std::min(4e7, 2 * box_volume / (r * r * r))) + 64;
    for (std::int64_t s = 0; s < seeds; ++s) {
      const Vec3 p{Real(lo.x + rng.uniform() * n[0] * cell),
                   Real(lo.y + rng.uniform() * n[1] * cell),
                   Real(lo.z + rng.uniform() * n[2] * cell)};
      if (fits(p)) {
        add(p);
        grow();
      }
    }
    return out;
  }

  std::uint64_t seed_;
  int attempts_;
  double radius_factor_;
};

}  // namespace solvo::sampler_poisson

SOLVO_REGISTER_PLUGIN(sampler, poisson, solvo::sampler_poisson::PoissonSampler)
