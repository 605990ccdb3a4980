#pragma once
// The excitation energy of Jiang, Southern & Zhang 2018 (Eq. 2-3): what one fluid particle f
// adds to a solid particle s in a step, (m_f / rho_f) (|v_l| + |v_w| + eps)^2 W_poly6(x_s -
// x_f, h), with v_l the fluid's approach along x_s - x_f (Eq. 3) and v_w = omega x r the solid's
// spin. One definition for both passes that sum it: the dissolution plugin's own pass over the
// solid and the fluid solver's force pass, which visits the same pairs from the fluid's side
// (ExcitationRequest).
#include <string>

#include "solvo/sph/kernels.hpp"
#include "solvo/vec3.hpp"

namespace solvo::sph {

/// Per-body rigid motion for v_w = omega x r (Eq. 2): body b spins with omega[b] about
/// centre[b]; `bodies` entries (0: no rotation term). Backend memory.
struct BodySpin {
  const Vec3* omega;
  const Vec3* centre;
  int bodies;
  /// |omega x r| of a particle of `body` at x (0 for no body or no spin).
  SOLVO_HD Real speed(std::int32_t body, Vec3 x) const {
    if (body < 0 || body >= bodies) return 0;
    const Vec3 w = cross(omega[body], x - centre[body]);
    return sqrt(dot(w, w));
  }
};

/// Eq. 2-3's constants, the dissolution plugin's keys `epsilon` and `direction`: held once
/// by each struct that carries them to a pass (dissolution::Settings, ExcitationRequest,
/// wcsph::FluidParameters).
struct ExcitationConstants {
  Real epsilon = Real(1e-5);   ///< thermal term of Eq. 2 (m/s)
  bool unit_direction = true;  ///< Eq. 3 with the unit vector (x_s - x_f) / |x_s - x_f|
};

struct Excitation {
  Poly6 W;  ///< on the fluid's support h
  ExcitationConstants c;
  /// The pair's term for r = x_s - x_f (|r|^2 = r2 < h^2), v_fs = v_f - v_s, the solid's spin
  /// speed v_w and the fluid's m_f / rho_f; Eq. 2's E_s grows by 1/2 m_vs times the sum.
  SOLVO_HD Real term(Vec3 r, Real r2, Vec3 v_fs, Real v_w, Real m_over_rho) const {
    Real v_l = dot(v_fs, r);  // only when approaching
    if (c.unit_direction) v_l = r2 > Real(0) ? v_l / sqrt(r2) : Real(0);
    v_l = v_l > Real(0) ? v_l : Real(0);
    const Real speed = v_l + v_w + c.epsilon;
    return m_over_rho * speed * speed * W.W(r2);
  }
};

/// An extension point of a fluid solver's force pass (Simulation::offer_extension) that sums
/// Eq. 2 for the solid particles among its neighbours; the dissolution plugin subscribes
/// (Simulation::extend) with the Real column the pass adds each solid particle's sum of terms
/// to (atomically), the terms' settings and the bodies' spin (pointers to the plugin's
/// buffers, which it keeps current). The pass uses the state it sees, before the step's
/// integration; the plugin folds the sums into E_s afterwards and clears them.
struct ExcitationRequest {
  static constexpr const char* extension_name = "Eq. 2 sums for the solid neighbours";
  std::string sums;
  ExcitationConstants constants;
  const BodySpin* spin = nullptr;
};

}  // namespace solvo::sph
