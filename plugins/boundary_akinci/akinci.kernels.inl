#include "akinci_kernels.hpp"
#include "solvo/phase.hpp"
#include "solvo/sph/kernels.hpp"
#include "solvo/sph/phase_change_kernels.hpp"

SOLVO_KERNELS_BEGIN

namespace {
template <class Kernel>
struct Psi {
  GridView grid;
  akinci::BoundaryViews v;
  Real rest_density;
  Kernel W;
  std::int32_t target;
  const Index* changed;  ///< skip unless *changed (null: always)
  Index* marks;          ///< where *changed is ChangedSolids::marked, only where marks[b]
  SOLVO_HD void operator()(Index b) const {
    const Index due = changed ? *changed : sph::ChangedSolids::all;
    if (due == 0) return;
    bool marked = false;
    if (marks && marks[b]) {
      marked = true;
      marks[b] = 0;
    }
    if (v.phase[b] != target || (due == sph::ChangedSolids::marked && !marked)) return;
    Real sum = 0;
    const akinci::BoundaryViews bv = v;
    const Kernel w = W;
    const std::int32_t body = bv.body[b], ph = target;
    for_each_neighbour(grid, bv.x, bv.x[b], [&](Index k, Vec3, Real r2) {
      if (bv.phase[k] == ph && bv.body[k] == body) sum += w.W(r2);
    });
    v.psi_out[b] = rest_density / sum;  // sum > 0: the particle itself contributes
  }
};

template <class Gradient>
struct Reaction {
  GridView grid;
  akinci::BoundaryViews v;
  Gradient G;
  sph::WallPressureModel wall;  ///< the fluid's p_b
  bool solids_only;
  SOLVO_HD void operator()(Index b) const {
    if (v.phase[b] != phase::solid && (solids_only || v.phase[b] != phase::boundary)) return;
    const akinci::BoundaryViews bv = v;
    const Gradient g = G;
    const Vec3 xb = bv.x[b];
    Vec3 f{0, 0, 0};
    for_each_neighbour(grid, bv.x, xb, [&](Index i, Vec3 xbi, Real r2) {
      if (bv.phase[i] != phase::fluid) return;
      const Real rho = bv.density[i];
      // grad_i W(x_i - x_b) = -grad W(x_b - x_i).
      const Vec3 grad_i = -g.grad(xbi, sqrt(r2));
      const Real p = bv.pressure[i];
      f += (bv.mass[i] * bv.mass[b] * (p / (rho * rho) + wall.at(p, rho).term(-xbi))) * grad_i;
    });
    bv.force[b] = f;
  }
};
}  // namespace

void akinci_psi(Backend& b, GridView grid, akinci::BoundaryViews v, Real rest_density, Real h,
                akinci::KernelKind kernel, std::int32_t target, Index* changed, Index* marks) {
  if (kernel == akinci::KernelKind::muller)
    parallel_for(b, v.n,
                 Psi<sph::Poly6>{grid, v, rest_density, sph::Poly6(h), target, changed, marks});
  else
    parallel_for(
        b, v.n,
        Psi<sph::CubicSpline>{grid, v, rest_density, sph::CubicSpline(h), target, changed, marks});
  if (changed)  // on the device: no wait for the host
    parallel_for(
        b, 1, SOLVO_LAMBDA(Index) { *changed = 0; });
}

void akinci_reaction(Backend& b, GridView grid, akinci::BoundaryViews v, Real h,
                     akinci::KernelKind kernel, sph::WallPressureModel wall, bool solids_only) {
  if (kernel == akinci::KernelKind::muller)
    parallel_for(b, v.n,
                 Reaction<sph::SpikyGradient>{grid, v, sph::SpikyGradient(h), wall, solids_only});
  else
    parallel_for(b, v.n,
                 Reaction<sph::CubicSpline>{grid, v, sph::CubicSpline(h), wall, solids_only});
}

void akinci_contain(Backend& b, View<Vec3> x, View<Vec3> v, View<const std::int32_t> phase, Vec3 lo,
                    Vec3 hi, bool open_top, int periodic) {
  Vec3* pos = x.data;
  Vec3* vel = v.data;
  const std::int32_t* ph = phase.data;
  // No count comes back: a reduction would make the host wait for the GPU every step.
  parallel_for(
      b, x.size, SOLVO_LAMBDA(Index i) {
        if (ph[i] != phase::fluid) return;
        Vec3 p = pos[i], u = vel[i];
        bool hit = false;
        for (int a = 0; a < 3; ++a) {
          if (periodic & (1 << a)) continue;  // the grid wraps it
          if (at(p, a) < at(lo, a)) {
            at(p, a) = at(lo, a);
            if (at(u, a) < Real(0)) at(u, a) = 0;
            hit = true;
          } else if (at(p, a) > at(hi, a) && !(open_top && a == 1)) {
            at(p, a) = at(hi, a);
            if (at(u, a) > Real(0)) at(u, a) = 0;
            hit = true;
          }
        }
        if (hit) {
          pos[i] = p;
          vel[i] = u;
        }
      });
}

SOLVO_KERNELS_END
