#include "neighbour_bench_kernels.hpp"

SOLVO_KERNELS_BEGIN

void bench_density_pass(Backend& b, GridView grid, View<const Vec3> x, Real* density) {
  const Vec3* pos = x.data;
  parallel_for(
      b, x.size, SOLVO_LAMBDA(Index i) {
        Real sum = 0;
        for_each_neighbour(grid, pos, pos[i], [&](Index, Vec3, Real r2) {
          const Real d = grid.radius2 - r2;
          sum += d * d * d;
        });
        density[i] = sum;
      });
}

SOLVO_KERNELS_END
