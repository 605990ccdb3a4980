#include "akinci2013_kernels.hpp"
#include "solvo/phase.hpp"
#include "solvo/sph/kernels.hpp"

SOLVO_KERNELS_BEGIN

namespace {

/// Cohesion spline (Akinci 2013, eq. 2), support h.
SOLVO_HD SOLVO_INLINE Real cohesion(Real r, Real h) {
  if (r > h || r <= Real(0)) return 0;
  const Real h3 = h * h * h;
  const Real factor = Real(32) / (sph::pi * h3 * h3 * h3);
  const Real d = (h - r) * (h - r) * (h - r) * r * r * r;
  if (Real(2) * r > h) return factor * d;
  return factor * (Real(2) * d - h3 * h3 / Real(64));
}

/// Adhesion kernel (Akinci 2013, eq. 8), support h.
SOLVO_HD SOLVO_INLINE Real adhesion(Real r, Real h) {
  if (r > h || Real(2) * r <= h) return 0;
  return Real(0.007) / pow(h, Real(3.25)) *
         pow(-Real(4) * r * r / h + Real(6) * r - Real(2) * h, Real(0.25));
}

template <class Gradient>
struct Normals {
  GridView grid;
  akinci2013::Views v;
  akinci2013::Coefficients c;
  Gradient G;
  SOLVO_HD void operator()(Index i) const {
    if (v.phase[i] != phase::fluid) return;
    const akinci2013::Views w = v;
    const Gradient g = G;
    Vec3 n{0, 0, 0};
    for_each_neighbour(grid, w.x, w.x[i], [&](Index j, Vec3 xij, Real r2) {
      if (j == i || w.phase[j] != phase::fluid) return;
      n += (w.mass[j] / w.density[j]) * g.grad(xij, sqrt(r2));
    });
    v.normal[i] = c.h * n;
  }
};

struct Forces {
  GridView grid;
  akinci2013::Views v;
  akinci2013::Coefficients c;
  SOLVO_HD void operator()(Index i) const {
    if (v.phase[i] != phase::fluid) return;
    const akinci2013::Views w = v;
    const akinci2013::Coefficients k = c;
    const Real mi = w.mass[i], rhoi = w.density[i];
    const Vec3 ni = w.normal[i];
    Vec3 f{0, 0, 0};
    for_each_neighbour(grid, w.x, w.x[i], [&](Index j, Vec3 xij, Real r2) {
      if (j == i) return;
      const Real r = sqrt(r2);
      if (r <= Real(0)) return;
      const Vec3 dir = (Real(1) / r) * xij;
      if (w.phase[j] == phase::fluid) {
        // K_ij amplifies the forces at the surface, where densities are low (eq. 6).
        const Real K = Real(2) * k.rest_density / (rhoi + w.density[j]);
        const Vec3 coh = (-k.gamma * mi * w.mass[j] * cohesion(r, k.h)) * dir;
        const Vec3 curv = (-k.gamma * mi) * (ni - w.normal[j]);
        f += K * (coh + curv);
      } else if (k.beta > Real(0)) {
        f += (-k.beta * mi * w.mass[j] * adhesion(r, k.h)) * dir;
      }
    });
    v.a[i] += (Real(1) / mi) * f;
  }
};

}  // namespace

void akinci2013_normals(Backend& b, GridView grid, akinci2013::Views v,
                        akinci2013::Coefficients c) {
  if (c.kernel == sph::Kernel::muller)
    parallel_for(b, v.n, Normals<sph::SpikyGradient>{grid, v, c, sph::SpikyGradient(c.h)});
  else
    parallel_for(b, v.n, Normals<sph::CubicSpline>{grid, v, c, sph::CubicSpline(c.h)});
}

void akinci2013_forces(Backend& b, GridView grid, akinci2013::Views v, akinci2013::Coefficients c) {
  parallel_for(b, v.n, Forces{grid, v, c});
}

SOLVO_KERNELS_END
