#include <cmath>

#include "akinci2013_kernels.hpp"
#include "solvo/phase.hpp"
#include "solvo/sph/kernels.hpp"
#include "solvo/sph/surface_normal.hpp"

SOLVO_KERNELS_BEGIN

namespace {

/// Cohesion spline (Akinci 2013, eq. 2), support h; its constants computed once a pass.
struct Cohesion {
  Real h, factor, offset;  ///< factor 32 / (pi h^9), offset h^6 / 64
  explicit Cohesion(Real support) : h(support) {
    const Real h3 = support * support * support;
    factor = Real(32) / (sph::pi * h3 * h3 * h3);
    offset = h3 * h3 / Real(64);
  }
  SOLVO_HD Real operator()(Real r) const {
    if (r > h || r <= Real(0)) return 0;
    const Real d = (h - r) * (h - r) * (h - r) * r * r * r;
    return factor * (Real(2) * r > h ? d : Real(2) * d - offset);
  }
};

/// Adhesion kernel (Akinci 2013, eq. 8), support h: 0.007 / h^3.25 (-4 r^2 / h + 6 r - 2 h)^1/4
/// for h / 2 < r <= h; the fourth root as two square roots.
struct Adhesion {
  Real h, factor;
  explicit Adhesion(Real support)
      : h(support), factor(Real(0.007) / Real(std::pow(double(support), 3.25))) {}
  SOLVO_HD Real operator()(Real r) const {
    if (r > h || Real(2) * r <= h) return 0;
    const Real q = -Real(4) * r * r / h + Real(6) * r - Real(2) * h;
    return q > Real(0) ? factor * sqrt(sqrt(q)) : Real(0);
  }
};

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
    sph::SurfaceNormalSum n;
    for_each_neighbour(grid, w.x, w.x[i], [&](Index j, Vec3 xij, Real r2) {
      if (j == i || w.phase[j] != phase::fluid) return;
      n.add(w.mass[j], w.density[j], g.grad(xij, sqrt(r2)));
    });
    v.normal[i] = n.normal(c.h);
  }
};

template <class Neighbours>
struct Forces {
  Neighbours neighbours;
  akinci2013::Views v;
  akinci2013::Coefficients c;
  Cohesion C;
  Adhesion A;
  /// The acceleration -gamma sum_j K_ij (m_j C(r) x_ij / r + n_i - n_j) - beta sum_b Psi_b
  /// A(r) x_ib / r: eq. 1, 4, 6 and 7 divided by m_i.
  SOLVO_HD void operator()(Index i) const {
    if (v.phase[i] != phase::fluid) return;
    const akinci2013::Views w = v;
    const Cohesion cohesion = C;
    const Adhesion adhesion = A;
    const Real two_rho0 = Real(2) * c.rest_density, rhoi = w.density[i];
    const Vec3 ni = w.normal[i];
    const bool adhere = c.beta > Real(0);
    Vec3 tension{0, 0, 0}, adhesive{0, 0, 0};
    neighbours(w.x, i, w.x[i], [&](Index j, Vec3 xij, Real r2) {
      if (j == i) return;
      const Real r = sqrt(r2);
      if (r <= Real(0)) return;
      if (w.phase[j] == phase::fluid) {
        // K_ij amplifies the forces at the surface, where densities are low (eq. 6).
        const Real K = two_rho0 / (rhoi + w.density[j]);
        tension += K * ((w.mass[j] * cohesion(r) / r) * xij + (ni - w.normal[j]));
      } else if (adhere) {
        adhesive += (w.mass[j] * adhesion(r) / r) * xij;
      }
    });
    v.a[i] += (-c.gamma) * tension + (-c.beta) * adhesive;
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

void akinci2013_forces(Backend& b, GridView grid, NeighbourListView list, akinci2013::Views v,
                       akinci2013::Coefficients c) {
  if (list.count)
    parallel_for(b, v.n,
                 Forces<ListedNeighbours>{{grid, list}, v, c, Cohesion(c.h), Adhesion(c.h)});
  else
    parallel_for(b, v.n, Forces<GridNeighbours>{{grid}, v, c, Cohesion(c.h), Adhesion(c.h)});
}

SOLVO_KERNELS_END
