#pragma once
// The relaxation of the sph sampler, shared by its kernels on every backend. It follows
// Jiang et al. 2015 ("Blue noise sampling using an SPH-based method"): particles relax
// under SPH pressure towards uniform density.
//
// Particles of unit mass carry the number density rho_i = sum_j W(x_i - x_j) + rho_wall,
// W the cubic spline of support H. The pressure p = (c^2 n0 / gamma) (rho / n0)^gamma is
// positive everywhere (gamma = 1: an ideal gas; the default 7, Tait's exponent, penalises
// density deviations harder), and the symmetric SPH pressure force
//   a_i = -sum_j (p_i / rho_i^2 + p_j / rho_j^2) (1 + eps f_ij^4) grad W_ij
// (grad W of Mueller's spiky kernel, which does not vanish at r = 0, so that coincident
// pairs of the random start repel) pushes particles from dense to sparse regions until the
// density is uniform. f_ij = W_ij / W(spacing) is Monaghan's (2000) short-range repulsion
// against clumping; it parts close pairs in the first half of the iterations and fades out
// in the second, where the pressure alone evens out the density.
//
// Outside the shape there are no particles; the missing neighbours are stood in for by a
// continuum of the target number density n0 filling the half-space beyond the tangent
// plane: rho_wall(s) = n0 F(s), F(s) the fraction of the kernel beyond a plane at distance
// s, with the same pressure as the particle (a mirror). Without it the surface layer would
// be under-dense and pulled outwards. Particles are kept at a depth of at least
// `surface_depth` (half a spacing: the outermost layer of a packing whose cells end at the
// surface) by projection along the SDF gradient.
#include "solvo/geometry/sdf_view.hpp"
#include "solvo/sph/kernels.hpp"

namespace solvo::sampler_sph {

struct WallTable {
  static constexpr int bins = 65;
  Real F[bins];  ///< kernel fraction beyond a plane at s = i H / (bins - 1)
  Real A[bins];  ///< -dF/ds: the kernel integrated over that plane
  SOLVO_HD void lookup(Real s_over_H, Real& f, Real& a) const {
    if (s_over_H >= Real(1)) {
      f = a = 0;
      return;
    }
    Real t = (s_over_H > Real(0) ? s_over_H : Real(0)) * Real(bins - 1);
    int i = int(t);
    if (i > bins - 2) i = bins - 2;
    t -= Real(i);
    f = F[i] + (F[i + 1] - F[i]) * t;
    a = A[i] + (A[i + 1] - A[i]) * t;
  }
};

struct RelaxSettings {
  Real support;        ///< H
  Real n0;             ///< target number density N / V
  Real c2;             ///< c^2, the squared sound speed at the target density
  Real gamma;          ///< exponent of the equation of state (1: ideal gas)
  Real dt;             ///< pseudo time step
  Real damping;        ///< velocity kept per iteration, in [0, 1)
  Real max_step;       ///< largest displacement per iteration
  Real surface_depth;  ///< particles stay at signed distance <= -surface_depth
  Real repulsion;      ///< epsilon of the short-range term (Monaghan 2000)
  Real inv_w_spacing;  ///< 1 / W(spacing)
  WallTable wall;
};

/// The wall table for the cubic spline of support H (host, numerical quadrature).
WallTable make_wall_table(double support);

}  // namespace solvo::sampler_sph
