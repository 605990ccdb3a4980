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

void dissolution_exposure_volumes(Backend& b, GridView grid, dissolution::Views v,
                                  dissolution::Settings s, Index* stale) {
  if (!s.solid_support) return;
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (v.phase[i] != phase::solid || (stale && *stale == 0)) return;
        const sph::Poly6 W(v.exposure_support[i]);
        const dissolution::Views vv = v;
        Real sum = 0;  // the particle itself included (r = 0)
        for_each_neighbour(grid, vv.x, vv.x[i], [&](Index k, Vec3, Real r2) {
          if (vv.phase[k] == phase::solid) sum += W.W(r2);
        });
        v.exposure_volume[i] = Real(1) / sum;
      });
  if (stale)  // on the device: no wait for the host
    parallel_for(
        b, 1, SOLVO_LAMBDA(Index) { *stale = 0; });
}

void dissolution_exposure(Backend& b, GridView grid, dissolution::Views v, dissolution::Settings s,
                          bool all) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (v.phase[i] != phase::solid || !(all || v.excitation[i] > v.activation[i])) return;
        const dissolution::Views vv = v;
        const Real inv_rho0 = Real(1) / s.rest_density;
        // With solid support the solid's own scale (the same share of its layers at any
        // sampling resolution) and its volumes V_e; else the fluid's h and Psi_b / rho0 = V_b
        // (Akinci 2012). Every solid (this body or another) and wall: the room left for fluid.
        const sph::Poly6 W(s.solid_support ? vv.exposure_support[i] : s.h);
        Real phi = 0;
        for_each_neighbour(grid, vv.x, vv.x[i], [&](Index f, Vec3, Real r2) {
          const std::int32_t p = vv.phase[f];
          if (p != phase::solid && p != phase::boundary) return;
          const Real V =
              s.solid_support && p == phase::solid ? vv.exposure_volume[f] : vv.mass[f] * inv_rho0;
          phi += V * W.W(r2);
        });
        v.solid_fraction[i] = phi;
      });
}

void dissolution_detach(Backend& b, dissolution::Views v, dissolution::Settings s, double time,
                        Index* solids_changed, Index* exposure_stale) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (v.phase[i] != phase::solid || !(v.excitation[i] > v.activation[i]) ||
            v.solid_fraction[i] > s.exposure)
          return;
        v.phase[i] = phase::fluid;
        v.body[i] = -1;
        v.mass[i] = v.solid_mass[i];  // mass is conserved; rho_s / rho0 sets the volume change
        v.dissolved_at[i] = Real(time);
        if (solids_changed) atomic_cas(solids_changed, 0, 1);
        if (exposure_stale) atomic_cas(exposure_stale, 0, 1);
      });
}

SOLVO_KERNELS_END
