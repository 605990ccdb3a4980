#pragma once
// Entry point of body_contact.kernels.inl: contact between rigid bodies, a penalty spring and
// damper between the particles of different bodies that come closer than a contact distance
// (the discrete-element contact of Cundall & Strack 1979 on the bodies' particles; rigid
// particle bodies as in Harada et al. 2007).
#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"

namespace solvo::rigid_bodies {

struct ContactViews {
  const Vec3* x;
  const Vec3* v;
  const std::int32_t* phase;
  const std::int32_t* body;
  const Real* mass;  ///< the particles' volume masses (Eq. 4): the bodies' mass distribution
  Vec3* force;       ///< out: contact force on each solid particle (N)
  Index n;
};

struct ContactSettings {
  Real distance;   ///< particles of two bodies closer than this touch (m)
  Real stiffness;  ///< spring per unit reduced mass (1/s^2)
  Real damping;    ///< damper per unit reduced mass (1/s)
};

}  // namespace solvo::rigid_bodies

/// For every solid particle i, the sum over particles j of other bodies within the contact
/// distance d of mu_ij max(k (d - r) - c v_n, 0) n, with n the unit vector from j to i,
/// v_n = (v_i - v_j) . n and mu_ij = m_i m_j / (m_i + m_j): a repulsion, equal and opposite
/// for the pair. Returns the number of touching pairs counted from both sides.
SOLVO_DECLARE_KERNEL(Index, body_contact,
                     (Backend & b, GridView grid, rigid_bodies::ContactViews v,
                      rigid_bodies::ContactSettings s))
