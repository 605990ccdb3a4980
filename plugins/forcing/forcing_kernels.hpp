#pragma once
// Entry points of forcing.kernels.inl.
#include <cstdint>

#include "solvo/geometry/sdf_view.hpp"
#include "solvo/kernel.hpp"

namespace solvo::forcing {

struct Views {
  const Vec3* x;
  const Vec3* v;
  Vec3* a;
  const std::int32_t* phase;
  Index n;
};

/// Where the force acts: everywhere, or where the region's signed distance is negative.
struct Region {
  bool everywhere = true;
  geometry::SdfView sdf{};
  SOLVO_HD bool contains(Vec3 p) const { return everywhere || sdf.distance(p) < 0; }
};

}  // namespace solvo::forcing

/// a += acceleration for every fluid particle inside the region.
SOLVO_DECLARE_KERNEL(void, forcing_accelerate,
                     (Backend & b, forcing::Views v, forcing::Region region, Vec3 acceleration))
/// The sum of the velocities of the fluid particles inside the region, and their number (as
/// the fourth component's place: returned separately).
SOLVO_DECLARE_KERNEL(Vec3, forcing_velocity_sum,
                     (Backend & b, forcing::Views v, forcing::Region region))
SOLVO_DECLARE_KERNEL(Index, forcing_count, (Backend & b, forcing::Views v, forcing::Region region))
