#pragma once
// Entry points of body_motion.kernels.inl: the per-step work of rigid bodies on the
// backend. What the fluid, gravity and contact do to each body is summed over its particles
// (body_loads: one segmented reduction keyed by body id, whatever the number of bodies); the
// host integrates the few bodies (rigid_bodies.cpp) and body_move puts their particles where
// the bodies went. Nothing but one small record per body crosses to the host and back.
#include <cstdint>

#include "solvo/kernel.hpp"

namespace solvo::rigid_bodies {

struct LoadViews {
  const Vec3* x;
  const Vec3* v;
  const Vec3* fluid_force;  ///< Akinci 2012 reaction of the fluid on each particle (N)
  const Vec3* touch;        ///< contact force of other bodies (N), or null: none touch
  const std::int32_t* phase;
  const std::int32_t* body;
  const Real* mass;  ///< volume mass (Eq. 4)
  Index n;
};

/// Penalty contact of particles with the container's faces, per unit particle mass.
struct WallContact {
  bool enabled;  ///< false: no container
  bool open_top;
  Vec3 lo, hi;
  double stiffness;  ///< 1/s^2
  double damping;    ///< 1/s
};

/// A point or vector in double precision (bodies' centres, gravity).
struct Point {
  double x, y, z;
};

/// One body's force and torque about its centre (double: summed over up to 10^5
/// particles), and how many particles it has now.
struct Loads {
  double fx, fy, fz, tx, ty, tz;
  std::int64_t count;
};

/// Items summed by one work item of body_loads: a body's run of particles is cut into tiles
/// of this many, each summed in order; the tiles' sums are summed again in tiles of this
/// many, and so on until one is left per body (a tree of fan-in 32, so that no work item of
/// a GPU adds more than 32 records whatever the size of a body).
constexpr Index load_tile = 32;

/// The most tiles n items of `bodies` bodies can make: each body's last tile may be partly
/// filled.
inline Index load_tiles_at_most(Index n, std::int32_t bodies) {
  return n / load_tile + Index(bodies) + 1;
}

/// Backend memory body_loads works in, sized by the caller (rigid_bodies.cpp).
struct LoadWork {
  std::uint32_t* key;    ///< n: each particle's body, or `bodies` when it is in none
  Index* order;          ///< n: the particles grouped by body (counting sort)
  Index* segment_start;  ///< bodies + 2: where each body's particles begin in `order`
  Index* tile_start[2];  ///< bodies + 1 each: where each body's tiles begin, levels alternating
  Loads* tile_loads[2];  ///< load_tiles_at_most(n, bodies) each: the tiles' sums, alternating
};

struct MoveViews {
  Vec3* x;
  Vec3* v;
  const Vec3* offset;  ///< position in its body's frame
  const std::int32_t* phase;
  const std::int32_t* body;
  Index n;
};

/// A body's pose and motion: x = centre + R offset, v = velocity + omega x (R offset).
struct BodyState {
  Real rotation[9];  ///< row-major
  Vec3 centre, velocity, omega;
};

}  // namespace solvo::rigid_bodies

/// Queues into out[k], for every body k below `bodies`, the loads on it: over its solid
/// particles, the fluid's force, m g, the wall contact m a_wall(x, v) and the other bodies'
/// contact, and their torques about centres[k]; plus its particle count. One pass over the
/// particles for all bodies (a counting sort by body id, then sums per tile of each body's
/// run, and of the tiles' sums). On OpenMP the result does not depend on the thread count: the sort
/// is stable and every sum runs in a fixed order.
SOLVO_DECLARE_KERNEL(void, body_loads,
                     (Backend & b, rigid_bodies::LoadViews v, rigid_bodies::WallContact wall,
                      rigid_bodies::Point gravity, const rigid_bodies::Point* centres,
                      std::int32_t bodies, rigid_bodies::LoadWork work, rigid_bodies::Loads* out))
/// Moves every solid particle of a body below `bodies` rigidly with states[body].
SOLVO_DECLARE_KERNEL(void, body_move,
                     (Backend & b, rigid_bodies::MoveViews v, const rigid_bodies::BodyState* states,
                      std::int32_t bodies))
