// Compiled once per backend by solvo_add_kernels().
#include "ballistic.hpp"
#include "gravity_box_kernels.hpp"

SOLVO_KERNELS_BEGIN

void gravity_box_step(Backend& b, View<Vec3> x, View<Vec3> v, gravity_box::BoxMotion m, double dt) {
  Vec3* pos = x.data;
  Vec3* vel = v.data;
  parallel_for(
      b, x.size, SOLVO_LAMBDA(Index i) {
        Vec3 p = pos[i], u = vel[i];
        for (int axis = 0; axis < 3; ++axis) {
          const gravity_box::AxisState s = gravity_box::advance_axis(
              {double(at(p, axis)), double(at(u, axis))}, at(m.gravity, axis), at(m.box_min, axis),
              at(m.box_max, axis), m.restitution, dt);
          at(p, axis) = Real(s.x);
          at(u, axis) = Real(s.v);
        }
        pos[i] = p;
        vel[i] = u;
      });
}

SOLVO_KERNELS_END
