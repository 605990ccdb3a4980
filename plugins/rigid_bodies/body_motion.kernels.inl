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

/// The loads of particle i about centre c: its force (fluid, gravity, walls, other bodies)
/// and that force's torque r x f.
SOLVO_HD SOLVO_INLINE rigid_bodies::Loads particle_loads(const rigid_bodies::LoadViews& v,
                                                         const rigid_bodies::WallContact& wall,
                                                         const rigid_bodies::Point& gravity,
                                                         const rigid_bodies::Point& c, Index i) {
  const double m = v.mass[i];
  const Vec3 x = v.x[i], u = v.v[i], f = v.fluid_force[i];
  double fx = f.x + m * gravity.x, fy = f.y + m * gravity.y, fz = f.z + m * gravity.z;
  if (wall.enabled) {
    const double k = wall.stiffness, d = wall.damping;
    fx += m * wall_axis(x.x, u.x, wall.lo.x, wall.hi.x, false, k, d);
    fy += m * wall_axis(x.y, u.y, wall.lo.y, wall.hi.y, wall.open_top, k, d);
    fz += m * wall_axis(x.z, u.z, wall.lo.z, wall.hi.z, false, k, d);
  }
  if (v.touch) {
    const Vec3 t = v.touch[i];
    fx += t.x;
    fy += t.y;
    fz += t.z;
  }
  const double rx = x.x - c.x, ry = x.y - c.y, rz = x.z - c.z;
  return {fx, fy, fz, ry * fz - rz * fy, rz * fx - rx * fz, rx * fy - ry * fx, 1};
}

/// The body whose tiles hold tile t: the last k with tile_start[k] <= t (bisection over the
/// bodies + 1 ascending starts; tile_start[0] = 0 <= t).
SOLVO_HD SOLVO_INLINE std::int32_t body_of_tile(const Index* tile_start, std::int32_t bodies,
                                                Index t) {
  std::int32_t lo = 0, hi = bodies;  // tile_start[lo] <= t < tile_start[hi]: t is a tile
  while (hi - lo > 1) {
    const std::int32_t mid = lo + (hi - lo) / 2;
    if (tile_start[mid] <= t)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}
}  // namespace

void body_loads(Backend& b, rigid_bodies::LoadViews v, rigid_bodies::WallContact wall,
                rigid_bodies::Point gravity, const rigid_bodies::Point* centres,
                std::int32_t bodies, rigid_bodies::LoadWork w, rigid_bodies::Loads* out) {
  using rigid_bodies::load_tile;
  if (bodies <= 0) return;
  const std::uint32_t none = std::uint32_t(bodies);
  // 1. Key: the body of each solid particle; every other particle in the last bin.
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        const std::int32_t k = v.body[i];
        w.key[i] = v.phase[i] == phase::solid && k >= 0 && k < bodies ? std::uint32_t(k) : none;
      });
  // 2. The particles grouped by body: body k's run is order[segment_start[k] ...
  //    segment_start[k + 1]).
  counting_sort(b, w.key, v.n, none + 1, w.segment_start, w.order);
  // 3. Each run cut into tiles of load_tile particles; tile_start[k]: body k's first tile.
  parallel_for(
      b, Index(bodies) + 1, SOLVO_LAMBDA(Index k) {
        const Index count = k < bodies ? w.segment_start[k + 1] - w.segment_start[k] : 0;
        w.tile_start[k] = (count + load_tile - 1) / load_tile;
      });
  exclusive_scan(b, w.tile_start, w.tile_start, Index(bodies) + 1);
  // 4. Every tile summed in order (the host sized the pass for the most tiles there can be;
  //    those past the last body's do nothing).
  parallel_for(
      b, rigid_bodies::load_tiles_at_most(v.n, bodies), SOLVO_LAMBDA(Index t) {
        if (t >= w.tile_start[bodies]) return;
        const std::int32_t k = body_of_tile(w.tile_start, bodies, t);
        const Index begin = w.segment_start[k] + (t - w.tile_start[k]) * load_tile;
        const Index run_end = w.segment_start[k + 1];
        const Index end = begin + load_tile < run_end ? begin + load_tile : run_end;
        const rigid_bodies::Point c = centres[k];
        rigid_bodies::Loads sum{0, 0, 0, 0, 0, 0, 0};
        for (Index j = begin; j < end; ++j)
          sum = AddLoads{}(sum, particle_loads(v, wall, gravity, c, w.order[j]));
        w.tile_loads[t] = sum;
      });
  // 5. Each body's tiles added in order.
  parallel_for(
      b, Index(bodies), SOLVO_LAMBDA(Index k) {
        rigid_bodies::Loads sum{0, 0, 0, 0, 0, 0, 0};
        for (Index t = w.tile_start[k]; t < w.tile_start[k + 1]; ++t)
          sum = AddLoads{}(sum, w.tile_loads[t]);
        out[k] = sum;
      });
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
