// Compiled once per backend by solvo_add_kernels(); see dissolution_kernels.hpp.
#include "dissolution_kernels.hpp"
#include "solvo/atomic.hpp"
#include "solvo/phase.hpp"
#include "solvo/sph/kernels.hpp"

SOLVO_KERNELS_BEGIN

namespace {
/// What one solid particle gathers from its neighbours: the sum of Eq. 2 and phi_s.
struct Gathered {
  Real sum, phi;
};
struct AddGathered {
  SOLVO_HD Gathered operator()(Gathered a, Gathered b) const {
    return {a.sum + b.sum, a.phi + b.phi};
  }
};
/// Threads per solid particle: its rows of neighbour cells are split among them. Solids
/// are few (8 538 of 177 000 particles in the sphere pour) and, sampled finer than the
/// fluid, have some 200 neighbours each: one thread each leaves most of a GPU idle.
constexpr int parts = 8;
}  // namespace

void dissolution_excite(Backend& b, GridView grid, dissolution::Views v, dissolution::Settings s,
                        dissolution::BodyMotion motion) {
  split_reduce<parts>(
      b, v.n, Gathered{0, 0},
      SOLVO_LAMBDA(Index i, int part)->Gathered {
        if (v.phase[i] != phase::solid) return {0, 0};
        const sph::Poly6 W(s.h);
        const Vec3 xs = v.x[i], vs = v.v[i];
        // v_w = omega x r, r from the body's centre to the particle (Eq. 2).
        Real vw = 0;
        const std::int32_t body = v.body[i];
        if (body >= 0 && body < motion.bodies) {
          const Vec3 w = cross(motion.omega[body], xs - motion.centre[body]);
          vw = sqrt(dot(w, w));
        }
        Real sum = 0, phi = 0;
        const dissolution::Views vv = v;
        const Real inv_rho0 = Real(1) / s.rest_density;
        for_each_neighbour_part<parts>(grid, vv.x, xs, part, [&](Index f, Vec3 r, Real r2) {
          // Every solid (this body or another) and wall: the room left for new fluid.
          if (vv.phase[f] == phase::solid || vv.phase[f] == phase::boundary) {
            phi += vv.mass[f] * inv_rho0 * W.W(r2);  // Psi_b / rho0 = V_b (Akinci 2012)
            return;
          }
          if (vv.phase[f] != phase::fluid) return;
          // Eq. 3: the relative velocity along x_s - x_f, only when approaching.
          Real vl = dot(vv.v[f] - vs, r);
          if (s.unit_direction) vl = r2 > Real(0) ? vl / sqrt(r2) : Real(0);
          vl = vl > Real(0) ? vl : Real(0);
          const Real speed = vl + vw + s.epsilon;
          sum += vv.mass[f] / vv.density[f] * speed * speed * W.W(r2);
        });
        return {sum, phi};
      },
      AddGathered{},
      SOLVO_LAMBDA(Index i, Gathered g) {
        if (v.phase[i] != phase::solid) return;
        v.excitation[i] += Real(0.5) * v.volume_mass[i] * g.sum;
        v.solid_fraction[i] = g.phi;
      });
}

void dissolution_detach(Backend& b, dissolution::Views v, dissolution::Settings s, double time,
                        Index* solids_changed) {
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
      });
}

SOLVO_KERNELS_END
