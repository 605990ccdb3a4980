// Compiled once per backend by solvo_add_kernels(); see sediment_kernels.hpp.
#include "sediment_kernels.hpp"
#include "solvo/atomic.hpp"
#include "solvo/phase.hpp"
#include "solvo/sph/phase_change_kernels.hpp"

SOLVO_KERNELS_BEGIN

void sediment_convert(Backend& b, sediment::Views v, sediment::Detached d) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (v.phase[i] != phase::fluid) return;
        bool detached = false;
        for (int c = 0; c < d.count; ++c) detached = detached || d.changed_at[c][i] >= Real(0);
        if (!detached) return;
        v.phase[i] = phase::sediment;
        v.deposited[i] = 0;
        v.suspended_for[i] = 0;
      });
}

void sediment_velocity(Backend& b, GridView grid, sediment::Views v, sediment::Model m, Real dt) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (v.phase[i] != phase::sediment) return;
        v.target[i] = -1;
        v.push[i] = Vec3{0, 0, 0};
        const int k = v.origin[i] - 1;
        if (k < 0 || k >= m.grain_count) return;  // no solid of the scene: no grain data
        const sediment::Views vv = v;
        const sediment::Model mm = m;
        const sediment::Grain g = mm.grains[k];
        const sph::Poly6 W(mm.h);
        const Vec3 xi = vv.x[i], vi = vv.v[i];
        const Real rc2 = g.contact * g.contact;
        Real shepard = 0;
        Vec3 sum{0, 0, 0}, normal{0, 0, 0};
        bool contact = false;
        Real nearest = rc2, nearest_any = rc2, nearest_fluid = mm.h * mm.h;
        std::int32_t nearest_body = -1;
        bool spot_taken = false;
        const std::int32_t own_id = vv.id[i];
        const Real spot2 = g.spot * g.spot;
        for_each_neighbour(grid, vv.x, xi, [&](Index j, Vec3 xij, Real r2) {
          const std::int32_t p = vv.phase[j];
          if (p == phase::fluid) {
            // m_j / rho_j; a particle not summed yet (rho 0) counts with rho0, as walls do.
            const Real rho = vv.density[j] > Real(0) ? vv.density[j] : mm.rest_density;
            const Real w = vv.mass[j] / rho * W.W(r2);
            shepard += w;
            sum += w * vv.v[j];
            nearest_fluid = r2 < nearest_fluid ? r2 : nearest_fluid;
          } else if (p == phase::sediment) {
            spot_taken = spot_taken || (r2 < spot2 && vv.id[j] < own_id);
          } else if ((p == phase::solid || p == phase::boundary) && r2 < rc2 && r2 > Real(0)) {
            const Real r = std::sqrt(r2);
            nearest_any = r2 < nearest_any ? r2 : nearest_any;
            normal += ((g.contact - r) / r) * xij;  // from j to the grain, nearer ones more
            contact = true;
            // The nearest solid particle (ties: the smaller body id, the same on every backend).
            const std::int32_t body = vv.body[j];
            if (p == phase::solid &&
                (r2 < nearest || (r2 == nearest && body >= 0 && body < nearest_body))) {
              nearest = r2;
              nearest_body = body;
            }
          }
        });
        Vec3 vn;
        if (shepard > mm.fluid_shepard) {
          const Vec3 u = (Real(1) / shepard) * sum;
          Real tau = g.tau;
          if (mm.law == sediment::DragLaw::schiller_naumann) {
            const Real reynolds = mm.rest_density * norm(u - vi) * g.diameter / mm.viscosity;
            tau = tau / sediment::drag_factor(mm.law, reynolds);
          }
          vn = sediment::relax(vi, u, tau, g.buoyancy * mm.gravity, dt);
        } else {
          vn = vi + dt * mm.gravity;  // out of the water: falls freely
        }
        bool supported = false;
        if (contact) {
          const Real length = norm(normal);
          if (length > Real(0)) {
            const Vec3 n = (Real(1) / length) * normal;
            const Real towards = dot(vn, n);
            if (towards < Real(0)) vn -= towards * n;  // the solid holds it: no way in
            supported = dot(n, mm.up) > Real(0);
            vv.push[i] = (g.contact - std::sqrt(nearest_any)) * n;  // out to r_c
          }
        }
        vv.v[i] = vn;
        if (supported && nearest_body >= 0 && nearest_body < mm.body_count &&
            mm.accepts[nearest_body] && norm(vn) < mm.deposit_speed &&
            nearest_fluid >= g.fluid_gap * g.fluid_gap && !spot_taken &&
            vv.suspended_for[i] >= mm.deposit_delay)
          vv.target[i] = nearest_body;
      });
}

void sediment_advance(Backend& b, sediment::Views v, sediment::Model m, sediment::Detached d,
                      Real dt, Index* solids_changed) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (v.phase[i] != phase::sediment) return;
        const std::int32_t target = v.target[i];
        if (target >= 0) {  // deposited: solid of that body again, at rest, to erode anew
          v.phase[i] = phase::solid;
          v.body[i] = target;
          v.v[i] = Vec3{0, 0, 0};
          v.mass[i] = m.grains[v.origin[i] - 1].psi;  // Psi until the boundary recomputes it
          v.deposited[i] = 1;
          v.suspended_for[i] = 0;
          for (int c = 0; c < d.count; ++c)
            if (d.energy[c]) d.energy[c][i] = 0;
          if (solids_changed) atomic_store(solids_changed, sph::ChangedSolids::all);
          return;
        }
        Vec3 x = v.x[i] + dt * v.v[i] + v.push[i], u = v.v[i];
        for (int a = 0; a < 3; ++a) {
          if (m.periodic & (1 << a)) continue;
          if (at(x, a) < at(m.lo, a)) {
            at(x, a) = at(m.lo, a);
            if (at(u, a) < Real(0)) at(u, a) = 0;
          } else if (at(x, a) > at(m.hi, a) && !(m.open_top && a == 1)) {
            at(x, a) = at(m.hi, a);
            if (at(u, a) > Real(0)) at(u, a) = 0;
          }
        }
        v.x[i] = x;
        v.v[i] = u;
        v.suspended_for[i] += dt;
      });
}

SOLVO_KERNELS_END
