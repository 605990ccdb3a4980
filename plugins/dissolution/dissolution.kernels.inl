// Compiled once per backend by solvo_add_kernels(); see dissolution_kernels.hpp.
#include "dissolution_kernels.hpp"
#include "solvo/atomic.hpp"
#include "solvo/phase.hpp"
#include "solvo/sph/kernels.hpp"

SOLVO_KERNELS_BEGIN

void dissolution_fluid_cells(Backend& b, GridView grid, dissolution::Views v,
                             std::uint8_t* fluid_cells) {
  const std::int32_t* phase = v.phase;
  const Index* start = grid.cell_start;
  parallel_for(
      b, Index(grid.nx) * grid.ny * grid.nz, SOLVO_LAMBDA(Index c) {
        std::uint8_t any = 0;
        for (Index j = start[c]; j < start[c + 1] && !any; ++j) any = phase[j] == phase::fluid;
        fluid_cells[c] = any;
      });
}

void dissolution_excite(Backend& b, GridView grid, const std::uint8_t* fluid_cells,
                        dissolution::Views v, dissolution::Settings s,
                        dissolution::BodyMotion motion) {
  const sph::Excitation excitation{sph::Poly6(s.h), s.excitation};
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (v.phase[i] != phase::solid) return;
        const Vec3 xs = v.x[i], vs = v.v[i];
        const Real vw = motion.speed(v.body[i], xs);  // v_w = omega x r (Eq. 2)
        Real sum = 0;
        const dissolution::Views vv = v;
        // Only cells that hold fluid: a buried particle scans none.
        for_each_neighbour_in(grid, fluid_cells, vv.x, xs, [&](Index f, Vec3 r, Real r2) {
          if (vv.phase[f] != phase::fluid) return;
          sum += excitation.term(r, r2, vv.v[f] - vs, vw, vv.mass[f] / vv.density[f]);
        });
        v.excitation[i] += Real(0.5) * v.volume_mass[i] * sum;
      });
}

void dissolution_fold_sums(Backend& b, dissolution::Views v, Real* sums) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (v.phase[i] != phase::solid) return;
        v.excitation[i] += Real(0.5) * v.volume_mass[i] * sums[i];
        sums[i] = 0;
      });
}

SOLVO_KERNELS_END
