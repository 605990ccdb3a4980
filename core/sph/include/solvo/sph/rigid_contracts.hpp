#pragma once
// What the boundary and rigid-body plugins publish for each other and for the phenomena
// (Simulation::share): the container for contact, the request for reaction forces, and the
// bodies' rigid motion.
#include <vector>

#include "solvo/vec3.hpp"

namespace solvo::sph {

/// The container's inner box, published by the boundary plugin (contact for rigid bodies).
struct ContainerBox {
  Vec3 lo, hi;
  bool open_top = true;
  int periodic = 0;  ///< axes without walls, bit a for axis a: the domain repeats along them
};

/// Published by a rigid-body plugin: the boundary plugin then computes the fluid's force on
/// every solid particle each step (`boundary_force`), not only at output times.
struct ReactionForcesWanted {};

/// Rigid motion of the bodies, published by a rigid-body plugin for those that need a
/// body's spin (the v_w term of Eq. 2): omega and centre of mass, by body id.
struct BodyMotionSet {
  std::vector<Vec3> omega, centre;
};

}  // namespace solvo::sph
