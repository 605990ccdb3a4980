#pragma once
// Entry points of body_motion.kernels.inl: the per-step work of rigid bodies on the
// backend. What the fluid, gravity and contact do to each body is summed over its particles
// (body_loads); the host integrates the few bodies (rigid_bodies.cpp) and body_move puts
// their particles where the bodies went. Nothing but one small record per body crosses to
// the host and back.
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

/// Queues into *out the loads on body `body`: over its solid particles, the fluid's force,
/// m g, the wall contact m a_wall(x, v) and the other bodies' contact, and their torques
/// about `centre`; plus its particle count.
SOLVO_DECLARE_KERNEL(void, body_loads,
                     (Backend & b, rigid_bodies::LoadViews v, rigid_bodies::WallContact wall,
                      rigid_bodies::Point gravity, std::int32_t body, rigid_bodies::Point centre,
                      rigid_bodies::Loads* out))
/// Moves every solid particle of a body below `bodies` rigidly with states[body].
SOLVO_DECLARE_KERNEL(void, body_move,
                     (Backend & b, rigid_bodies::MoveViews v, const rigid_bodies::BodyState* states,
                      std::int32_t bodies))
