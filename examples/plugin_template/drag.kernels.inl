// The physics, written once: compiled for OpenMP and, when solvo has CUDA, for CUDA.
#include "drag_kernels.hpp"

SOLVO_KERNELS_BEGIN

void drag_step(Backend& b, View<Vec3> velocity, View<Real> speed, Real factor) {
  Vec3* v = velocity.data;
  Real* s = speed.data;
  parallel_for(
      b, velocity.size, SOLVO_LAMBDA(Index i) {
        v[i] = factor * v[i];
        s[i] = norm(v[i]);
      });
}

SOLVO_KERNELS_END
