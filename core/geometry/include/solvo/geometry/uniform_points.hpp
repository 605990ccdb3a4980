#pragma once
#include <cstdint>
#include <vector>

#include "solvo/geometry/sdf_grid.hpp"
#include "solvo/vec3.hpp"

namespace solvo::geometry {

/// `count` points uniformly distributed where `sdf` < `below` (rejection sampling in the
/// grid's box with std::mt19937_64 seeded by `seed`): the same points for the same seed on
/// every machine. Throws when the region is too small to be hit.
std::vector<Vec3> uniform_points_inside(const SdfGrid& sdf, std::int64_t count, std::uint64_t seed,
                                        double below = 0);

/// `count` points where `sdf` < `below`, stratified: one uniform random point in each cell
/// of a cubic lattice with cells of the volume per point, the surplus dropped and any
/// shortfall made up with uniform points (all seeded). Random, but without the clumps and
/// holes of uniform sampling: a start that relaxes in fewer steps.
std::vector<Vec3> stratified_points_inside(const SdfGrid& sdf, std::int64_t count,
                                           std::uint64_t seed, double below = 0);

}  // namespace solvo::geometry
