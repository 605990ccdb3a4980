// Compiled once per backend by solvo_add_kernels(); see body_motion_kernels.hpp.
#include "body_motion_kernels.hpp"
#include "solvo/phase.hpp"

SOLVO_KERNELS_BEGIN

namespace {
struct AddLoads {
  SOLVO_HD rigid_bodies::Loads operator()(const rigid_bodies::Loads& a,
                                          const rigid_bodies::Loads& b) const {
    return {a.fx + b.fx, a.fy + b.fy, a.fz + b.fz,      a.tx + b.tx,
            a.ty + b.ty, a.tz + b.tz, a.count + b.count};
  }
};

/// The wall's penalty on one axis: a spring past a face, a damper only while moving out.
SOLVO_HD SOLVO_INLINE double wall_axis(double p, double u, double lo, double hi, bool top_open,
                                       double k, double c) {
  double a = 0;
  const double below = lo - p, above = p - hi;
  if (below > 0) a += k * below - c * (u < 0 ? u : 0);
  if (above > 0 && !top_open) a -= k * above + c * (u > 0 ? u : 0);
  return a;
}
}  // namespace

void body_loads(Backend& b, rigid_bodies::LoadViews v, rigid_bodies::WallContact wall,
                rigid_bodies::Point gravity, std::int32_t body, rigid_bodies::Point centre,
                rigid_bodies::Loads* out) {
  const double cx = centre.x, cy = centre.y, cz = centre.z;
  transform_reduce_to(
      b, v.n, rigid_bodies::Loads{0, 0, 0, 0, 0, 0, 0},
      SOLVO_LAMBDA(Index i)->rigid_bodies::Loads {
        if (v.phase[i] != phase::solid || v.body[i] != body) return {0, 0, 0, 0, 0, 0, 0};
        const double m = v.mass[i];
        const Vec3 x = v.x[i], u = v.v[i], f = v.fluid_force[i];
        double fx = f.x + m * gravity.x, fy = f.y + m * gravity.y, fz = f.z + m * gravity.z;
        if (wall.enabled) {
          const double k = wall.stiffness, c = wall.damping;
          fx += m * wall_axis(x.x, u.x, wall.lo.x, wall.hi.x, false, k, c);
          fy += m * wall_axis(x.y, u.y, wall.lo.y, wall.hi.y, wall.open_top, k, c);
          fz += m * wall_axis(x.z, u.z, wall.lo.z, wall.hi.z, false, k, c);
        }
        if (v.touch) {
          const Vec3 t = v.touch[i];
          fx += t.x;
          fy += t.y;
          fz += t.z;
        }
        const double rx = x.x - cx, ry = x.y - cy, rz = x.z - cz;
        return {fx, fy, fz, ry * fz - rz * fy, rz * fx - rx * fz, rx * fy - ry * fx, 1};
      },
      AddLoads{}, out);
}

void body_move(Backend& b, rigid_bodies::MoveViews v, const rigid_bodies::BodyState* states,
               std::int32_t bodies) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        const std::int32_t k = v.body[i];
        if (v.phase[i] != phase::solid || k < 0 || k >= bodies) return;
        const rigid_bodies::BodyState& s = states[k];
        const Vec3 o = v.offset[i];
        const Real* R = s.rotation;
        const Vec3 r{R[0] * o.x + R[1] * o.y + R[2] * o.z, R[3] * o.x + R[4] * o.y + R[5] * o.z,
                     R[6] * o.x + R[7] * o.y + R[8] * o.z};
        v.x[i] = s.centre + r;
        v.v[i] = s.velocity + cross(s.omega, r);
      });
}

SOLVO_KERNELS_END
