// Compiled once per backend by solvo_add_kernels(); see solvo/sph/phase_change_kernels.hpp.
#include "solvo/atomic.hpp"
#include "solvo/phase.hpp"
#include "solvo/sph/kernels.hpp"
#include "solvo/sph/phase_change_kernels.hpp"

SOLVO_KERNELS_BEGIN

void phase_change_exposure_volumes(Backend& b, GridView grid, sph::PhaseChangeViews v,
                                   sph::PhaseChangeRule r, Index* stale) {
  if (!r.solid_support) return;
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (v.phase[i] != phase::solid || (stale && *stale == 0)) return;
        const sph::Poly6 W(v.exposure_support[i]);
        const sph::PhaseChangeViews vv = v;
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

void phase_change_exposure(Backend& b, GridView grid, sph::PhaseChangeViews v,
                           sph::PhaseChangeRule r, bool all) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (v.phase[i] != phase::solid || !(all || v.energy[i] > v.threshold[i])) return;
        const sph::PhaseChangeViews vv = v;
        const Real inv_rho0 = Real(1) / r.rest_density;
        // With solid support the solid's own scale (the same share of its layers at any
        // sampling resolution) and its volumes V_e; else the fluid's h and Psi_b / rho0 = V_b
        // (Akinci 2012). Every solid (this body or another) and wall: the room left for fluid.
        const sph::Poly6 W(r.solid_support ? vv.exposure_support[i] : r.h);
        Real phi = 0;
        for_each_neighbour(grid, vv.x, vv.x[i], [&](Index f, Vec3, Real r2) {
          const std::int32_t p = vv.phase[f];
          if (p != phase::solid && p != phase::boundary) return;
          const Real V =
              r.solid_support && p == phase::solid ? vv.exposure_volume[f] : vv.mass[f] * inv_rho0;
          phi += V * W.W(r2);
        });
        v.solid_fraction[i] = phi;
      });
}

void phase_change_detach(Backend& b, GridView grid, sph::PhaseChangeViews v, sph::PhaseChangeRule r,
                         double time, sph::ChangedSolids changed, Index* exposure_stale) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (v.phase[i] != phase::solid || !(v.energy[i] > v.threshold[i]) ||
            v.solid_fraction[i] > r.exposure)
          return;
        v.phase[i] = phase::fluid;
        v.body[i] = -1;
        v.mass[i] = v.solid_mass[i];  // mass is conserved; rho_s / rho0 sets the volume change
        v.changed_at[i] = Real(time);
        if (changed.marks) {
          // Psi of the solids within its support lose this particle's term: only theirs is
          // due. Every particle there is marked (phases change in this pass; the boundary
          // looks at the phase when it recomputes).
          const sph::ChangedSolids c = changed;
          for_each_neighbour(grid, v.x, v.x[i], [&](Index k, Vec3, Real r2) {
            if (r2 < c.radius2) atomic_store(c.marks + k, 1);
          });
          atomic_cas(changed.flag, 0, sph::ChangedSolids::marked);  // unless something is due
        } else if (changed.flag) {
          atomic_store(changed.flag, sph::ChangedSolids::all);
        }
        if (exposure_stale) atomic_cas(exposure_stale, 0, 1);
      });
}

SOLVO_KERNELS_END
