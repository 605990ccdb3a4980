// Compiled once per backend by solvo_add_kernels(); see forcing_kernels.hpp.
#include "forcing_kernels.hpp"
#include "solvo/functional.hpp"
#include "solvo/phase.hpp"

SOLVO_KERNELS_BEGIN

void forcing_accelerate(Backend& b, forcing::Views v, forcing::Region region, Vec3 acceleration) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (v.phase[i] == phase::fluid && region.contains(v.x[i])) v.a[i] += acceleration;
      });
}

Vec3 forcing_velocity_sum(Backend& b, forcing::Views v, forcing::Region region) {
  return transform_reduce(
      b, v.n, Vec3{0, 0, 0},
      SOLVO_LAMBDA(Index i)->Vec3 {
        return v.phase[i] == phase::fluid && region.contains(v.x[i]) ? v.v[i] : Vec3{0, 0, 0};
      },
      Plus{});
}

Index forcing_count(Backend& b, forcing::Views v, forcing::Region region) {
  return transform_reduce(
      b, v.n, Index(0),
      SOLVO_LAMBDA(Index i)->Index {
        return v.phase[i] == phase::fluid && region.contains(v.x[i]) ? 1 : 0;
      },
      Plus{});
}

SOLVO_KERNELS_END
