#include "solvo/geometry/uniform_points.hpp"

#include <algorithm>
#include <cmath>

#include "solvo/error.hpp"
#include "solvo/geometry/random.hpp"

namespace solvo::geometry {

std::vector<Vec3> uniform_points_inside(const SdfGrid& sdf, std::int64_t count, std::uint64_t seed,
                                        double below) {
  Random rng(seed);
  auto uniform = [&rng] { return rng.uniform(); };
  const SdfView view = sdf.host_view();
  const Vec3d lo = sdf.origin();
  const Vec3d size{sdf.cell() * (sdf.nodes(0) - 1), sdf.cell() * (sdf.nodes(1) - 1),
                   sdf.cell() * (sdf.nodes(2) - 1)};
  std::vector<Vec3> out;
  out.reserve(std::size_t(count));
  std::int64_t tries = 0;
  const std::int64_t max_tries = 1000 * count + 1000000;
  while (std::int64_t(out.size()) < count) {
    if (++tries > max_tries)
      throw Error("random sampling: the shape fills too little of its box to be sampled");
    const Vec3 p{Real(lo.x + uniform() * size.x), Real(lo.y + uniform() * size.y),
                 Real(lo.z + uniform() * size.z)};
    if (double(view.distance(p)) < below) out.push_back(p);
  }
  return out;
}

std::vector<Vec3> stratified_points_inside(const SdfGrid& sdf, std::int64_t count,
                                           std::uint64_t seed, double below) {
  Random rng(seed);
  const SdfView view = sdf.host_view();
  const Vec3d lo = sdf.origin();
  double extent[3];
  for (int a = 0; a < 3; ++a) extent[a] = sdf.cell() * (sdf.nodes(a) - 1);
  // Cells of the volume per point of the region (estimated from the grid's volume).
  const double volume = std::max(sdf.volume(), 1e-300);
  const double cell = std::cbrt(volume / double(count));
  std::int64_t n[3];
  for (int a = 0; a < 3; ++a) n[a] = std::max<std::int64_t>(1, std::int64_t(extent[a] / cell) + 1);
  std::vector<Vec3> out;
  if (double(n[0]) * double(n[1]) * double(n[2]) < 4.0 * double(count) + 1e6) {
    for (std::int64_t k = 0; k < n[2]; ++k)
      for (std::int64_t j = 0; j < n[1]; ++j)
        for (std::int64_t i = 0; i < n[0]; ++i) {
          const Vec3 p{Real(lo.x + (double(i) + rng.uniform()) * cell),
                       Real(lo.y + (double(j) + rng.uniform()) * cell),
                       Real(lo.z + (double(k) + rng.uniform()) * cell)};
          if (double(view.distance(p)) < below) out.push_back(p);
        }
  }
  // Too many: drop a seeded random selection (partial Fisher-Yates); too few: top up.
  if (std::int64_t(out.size()) > count) {
    for (std::size_t i = 0; i < std::size_t(count); ++i)
      std::swap(out[i], out[i + std::size_t(rng.below(out.size() - i))]);
    out.resize(std::size_t(count));
  } else if (std::int64_t(out.size()) < count) {
    const auto extra =
        uniform_points_inside(sdf, count - std::int64_t(out.size()), rng.below(1ull << 62), below);
    out.insert(out.end(), extra.begin(), extra.end());
  }
  return out;
}

}  // namespace solvo::geometry
