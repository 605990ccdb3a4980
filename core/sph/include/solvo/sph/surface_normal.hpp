#pragma once
// The surface normal of Akinci, Akinci & Teschner 2013 (eq. 5), n_i = h sum_j (m_j / rho_j)
// grad W_ij over the fluid neighbours j of a fluid particle i: the colour field's gradient
// scaled by the support, about a unit vector pointing out of the fluid at a free surface and
// near zero inside. One definition for every pass that sums it: the fluid solver's force pass
// (which has m_j, rho_j and grad W_ij at hand) and akinci2013's own pass for fluids that do not.
#include <string>

#include "solvo/vec3.hpp"

namespace solvo::sph {

struct SurfaceNormalSum {
  Vec3 sum{0, 0, 0};
  /// A fluid neighbour j (not i itself) with mass m_j, density rho_j and grad W_ij.
  SOLVO_HD void add(Real m_j, Real rho_j, Vec3 grad) { sum += (m_j / rho_j) * grad; }
  /// n_i for support h.
  SOLVO_HD Vec3 normal(Real h) const { return h * sum; }
};

/// An extension point of a fluid solver that can sum the normals in its force pass
/// (Simulation::offer_extension); a plugin that needs them subscribes (Simulation::extend)
/// with the name of the Vec3 column to fill. The solver fills it for fluid particles before the
/// rest of the forces stage runs.
struct SurfaceNormalRequest {
  static constexpr const char* extension_name = "Akinci 2013 normals";
  std::string column;
};

}  // namespace solvo::sph
