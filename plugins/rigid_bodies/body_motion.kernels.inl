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

/// tile_start[k] for every body k below `bodies` (and the total at `bodies`): where its
/// tiles begin when its run, from item_start[k] to item_start[k + 1], is cut into tiles.
void body_load_tile_starts(Backend& b, std::int32_t bodies, const Index* item_start,
                           Index* tile_start) {
  using rigid_bodies::load_tile;
  parallel_for(
      b, Index(bodies) + 1, SOLVO_LAMBDA(Index k) {
        const Index count = k < bodies ? item_start[k + 1] - item_start[k] : 0;
        tile_start[k] = (count + load_tile - 1) / load_tile;
      });
  exclusive_scan(b, tile_start, tile_start, Index(bodies) + 1);
}

void body_loads(Backend& b, rigid_bodies::LoadViews v, rigid_bodies::WallContact wall,
                rigid_bodies::Point gravity, const rigid_bodies::Point* centres,
                std::int32_t bodies, rigid_bodies::LoadWork w, rigid_bodies::Loads* out) {
  using rigid_bodies::load_tile;
  using rigid_bodies::load_tiles_at_most;
  using rigid_bodies::Loads;
  if (bodies <= 0) return;
  const std::uint32_t none = std::uint32_t(bodies);
  std::uint32_t* key = w.key;
  const Index* order = w.order;
  const Index* segment = w.segment_start;
  // 1. Key: the body of each solid particle; every other particle in the last bin.
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        const std::int32_t k = v.body[i];
        key[i] = v.phase[i] == phase::solid && k >= 0 && k < bodies ? std::uint32_t(k) : none;
      });
  // 2. The particles grouped by body: body k's run is order[segment[k] ... segment[k + 1]).
  counting_sort(b, key, v.n, none + 1, w.segment_start, w.order);
  // 3. Each run cut into tiles, every tile summed in order (the pass is sized for the most
  //    tiles there can be; those past the last body's do nothing).
  {
    const Index* starts = w.tile_start[0];
    Loads* sums = w.tile_loads[0];
    body_load_tile_starts(b, bodies, segment, w.tile_start[0]);
    parallel_for(
        b, load_tiles_at_most(v.n, bodies), SOLVO_LAMBDA(Index t) {
          if (t >= starts[bodies]) return;
          const std::int32_t k = body_of_tile(starts, bodies, t);
          const Index begin = segment[k] + (t - starts[k]) * load_tile;
          const Index end = begin + load_tile < segment[k + 1] ? begin + load_tile : segment[k + 1];
          const rigid_bodies::Point c = centres[k];
          Loads sum{0, 0, 0, 0, 0, 0, 0};
          for (Index j = begin; j < end; ++j)
            sum = AddLoads{}(sum, particle_loads(v, wall, gravity, c, order[j]));
          sums[t] = sum;
        });
  }
  // 4. The tiles' sums of each body summed in tiles again, level by level, until each body
  //    has one: ceil(log_32 n) levels in all, known on the host without a read-back.
  int level = 0;
  Index largest = (v.n + load_tile - 1) / load_tile;  // the most tiles one body can have
  Index bound = load_tiles_at_most(v.n, bodies);      // the most tiles of all bodies
  while (largest > 1) {
    const Index* in_start = w.tile_start[level % 2];
    const Loads* in = w.tile_loads[level % 2];
    const Index* starts = w.tile_start[(level + 1) % 2];
    Loads* sums = w.tile_loads[(level + 1) % 2];
    body_load_tile_starts(b, bodies, in_start, w.tile_start[(level + 1) % 2]);
    bound = load_tiles_at_most(bound, bodies);
    parallel_for(
        b, bound, SOLVO_LAMBDA(Index t) {
          if (t >= starts[bodies]) return;
          const std::int32_t k = body_of_tile(starts, bodies, t);
          const Index begin = in_start[k] + (t - starts[k]) * load_tile;
          const Index end =
              begin + load_tile < in_start[k + 1] ? begin + load_tile : in_start[k + 1];
          Loads sum{0, 0, 0, 0, 0, 0, 0};
          for (Index j = begin; j < end; ++j) sum = AddLoads{}(sum, in[j]);
          sums[t] = sum;
        });
    largest = (largest + load_tile - 1) / load_tile;
    ++level;
  }
  // 5. Each body's one tile (none for a body without particles).
  const Index* starts = w.tile_start[level % 2];
  const Loads* sums = w.tile_loads[level % 2];
  parallel_for(
      b, Index(bodies), SOLVO_LAMBDA(Index k) {
        out[k] = starts[k + 1] > starts[k] ? sums[starts[k]] : Loads{0, 0, 0, 0, 0, 0, 0};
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
