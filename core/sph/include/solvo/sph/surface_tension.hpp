#pragma once
// Akinci, Akinci & Teschner 2013, "Versatile surface tension and adhesion for SPH fluids": the
// pair terms of surface tension (cohesion, eq. 1-2, and curvature, eq. 4) symmetrised by
// K_ij (eq. 6), and of adhesion to boundary particles (eq. 7-8). One definition for every pass
// that sums them: akinci2013's own force pass, and the fluid solver's force pass when it adds
// them there (SurfaceTensionRequest).
#include <cmath>
#include <string>

#include "solvo/sph/kernels.hpp"
#include "solvo/vec3.hpp"

namespace solvo::sph {

/// Cohesion spline (eq. 2), support h; its constants computed once a pass.
struct Cohesion {
  Real h, factor, offset;  ///< factor 32 / (pi h^9), offset h^6 / 64
  explicit Cohesion(Real support) : h(support) {
    const Real h3 = support * support * support;
    factor = Real(32) / (pi * h3 * h3 * h3);
    offset = h3 * h3 / Real(64);
  }
  SOLVO_HD Real operator()(Real r) const {
    if (r > h || r <= Real(0)) return 0;
    const Real d = (h - r) * (h - r) * (h - r) * r * r * r;
    return factor * (Real(2) * r > h ? d : Real(2) * d - offset);
  }
};

/// Adhesion kernel (eq. 8), support h: 0.007 / h^3.25 (-4 r^2 / h + 6 r - 2 h)^1/4 for
/// h / 2 < r <= h; the fourth root as two square roots.
struct Adhesion {
  Real h, factor;
  explicit Adhesion(Real support)
      : h(support), factor(Real(0.007) / Real(std::pow(double(support), 3.25))) {}
  SOLVO_HD Real operator()(Real r) const {
    if (r > h || Real(2) * r <= h) return 0;
    const Real q = -Real(4) * r * r / h + Real(6) * r - Real(2) * h;
    return q > Real(0) ? factor * sqrt(sqrt(q)) : Real(0);
  }
};

/// What a pass needs to sum the pair terms: the two kernels and the coefficients.
struct SurfaceTension {
  Cohesion cohesion;
  Adhesion adhesion;
  Real two_rest_density;  ///< 2 rho0, the numerator of K_ij
  Real gamma;             ///< surface tension coefficient (eq. 1, 4)
  Real beta;              ///< adhesion coefficient (eq. 7); 0: none
  SurfaceTension(Real h, Real rest_density, Real gamma_, Real beta_)
      : cohesion(h),
        adhesion(h),
        two_rest_density(Real(2) * rest_density),
        gamma(gamma_),
        beta(beta_) {}
};

/// The sums for one fluid particle i, at distance r = |x_ij| > 0 from each neighbour.
struct SurfaceTensionSum {
  Vec3 tension{0, 0, 0}, adhesive{0, 0, 0};
  /// A fluid neighbour j: K_ij (m_j C(r) x_ij / r + n_i - n_j); K_ij = 2 rho0 / (rho_i + rho_j)
  /// amplifies the forces at the surface, where densities are low (eq. 6).
  SOLVO_HD void add_fluid(const SurfaceTension& s, Real rho_i, Real rho_j, Real m_j, Vec3 xij,
                          Real r, Vec3 n_i, Vec3 n_j) {
    const Real K = s.two_rest_density / (rho_i + rho_j);
    tension += K * ((m_j * s.cohesion(r) / r) * xij + (n_i - n_j));
  }
  /// A boundary neighbour b with volume Psi_b: Psi_b A(r) x_ib / r.
  SOLVO_HD void add_boundary(const SurfaceTension& s, Real psi_b, Vec3 xib, Real r) {
    adhesive += (psi_b * s.adhesion(r) / r) * xib;
  }
  /// The acceleration -gamma sum_j ... - beta sum_b ...: eq. 1, 4, 6 and 7 divided by m_i.
  SOLVO_HD Vec3 acceleration(const SurfaceTension& s) const {
    return (-s.gamma) * tension + (-s.beta) * adhesive;
  }
};

/// An extension point of a fluid solver whose force pass can add surface tension and
/// adhesion (Simulation::offer_extension); a surface tension plugin subscribes
/// (Simulation::extend). The pass then reads the normals n_j of the previous step from column
/// `previous_normal` (they are summed in the same pass, so this step's are not complete until
/// it ends) and writes this step's to `normal`.
struct SurfaceTensionRequest {
  static constexpr const char* extension_name = "Akinci 2013 cohesion and adhesion";
  std::string normal, previous_normal;
  Real gamma = 0, beta = 0;
};

}  // namespace solvo::sph
