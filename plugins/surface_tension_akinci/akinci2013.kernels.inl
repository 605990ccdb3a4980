#include "akinci2013_kernels.hpp"
#include "solvo/phase.hpp"
#include "solvo/sph/kernels.hpp"
#include "solvo/sph/surface_normal.hpp"
#include "solvo/sph/surface_tension.hpp"

SOLVO_KERNELS_BEGIN

namespace {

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
  sph::SurfaceTension s;
  SOLVO_HD void operator()(Index i) const {
    if (v.phase[i] != phase::fluid) return;
    const akinci2013::Views w = v;
    const sph::SurfaceTension st = s;
    const Real rhoi = w.density[i];
    const Vec3 ni = w.normal[i];
    const bool adhere = st.beta > Real(0);
    sph::SurfaceTensionSum sum;
    neighbours(w.x, i, w.x[i], [&](Index j, Vec3 xij, Real r2) {
      if (j == i) return;
      const Real r = sqrt(r2);
      if (r <= Real(0)) return;
      if (w.phase[j] == phase::fluid)
        sum.add_fluid(st, rhoi, w.density[j], w.mass[j], xij, r, ni, w.normal[j]);
      else if (adhere && phase::in_sph_sums(w.phase[j]))  // bubbles, sediment: not in it
        sum.add_boundary(st, w.mass[j], xij, r);
    });
    v.a[i] += sum.acceleration(st);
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
  const sph::SurfaceTension s(c.h, c.rest_density, c.gamma, c.beta);
  with_neighbours<false>(grid, list, [&](auto nb) {
    parallel_for(b, v.n, Forces<decltype(nb)>{nb, v, s});
  });
}

SOLVO_KERNELS_END
