// Compiled once per backend by solvo_add_kernels(); see body_contact_kernels.hpp.
#include "body_contact_kernels.hpp"
#include "solvo/phase.hpp"

SOLVO_KERNELS_BEGIN

Index body_contact(Backend& b, GridView grid, rigid_bodies::ContactViews v,
                   rigid_bodies::ContactSettings s) {
  return transform_reduce(
      b, v.n, Index(0),
      SOLVO_LAMBDA(Index i)->Index {
        Vec3 f{0, 0, 0};
        Index touching = 0;
        const std::int32_t body = v.body[i];
        if (v.phase[i] == phase::solid && body >= 0) {
          const rigid_bodies::ContactViews vv = v;
          const Vec3 xi = v.x[i], vi = v.v[i];
          const Real mi = v.mass[i], d2 = s.distance * s.distance;
          for_each_neighbour(grid, vv.x, xi, [&](Index j, Vec3 r, Real r2) {
            if (r2 >= d2 || r2 <= Real(0) || vv.phase[j] != phase::solid) return;
            if (vv.body[j] < 0 || vv.body[j] == body) return;
            const Real dist = sqrt(r2);
            const Vec3 n = (Real(1) / dist) * r;  // r = x_i - x_j: from j to i
            const Real vn = dot(vi - vv.v[j], n);
            const Real push = s.stiffness * (s.distance - dist) - s.damping * vn;
            const Real mu = mi * vv.mass[j] / (mi + vv.mass[j]);
            if (push > Real(0)) f = f + (mu * push) * n;
            ++touching;
          });
        }
        v.force[i] = f;
        return touching;
      },
      Plus{});
}

SOLVO_KERNELS_END
