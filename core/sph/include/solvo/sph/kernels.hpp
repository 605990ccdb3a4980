#pragma once
// SPH smoothing kernels with compact support h (a particle's neighbours lie within h).
//
// Müller, Charypar & Gross 2003, "Particle-based fluid simulation for interactive
// applications": poly6 for densities, the gradient of spiky for pressure forces, the
// Laplacian of the viscosity kernel for laminar viscosity. Monaghan 1992, "Smoothed
// particle hydrodynamics": the cubic spline, here in the form with support h.
// Each is normalised so that the integral of W over its support is 1.
#include "solvo/vec3.hpp"

namespace solvo::sph {

constexpr Real pi = Real(3.14159265358979323846);

/// Müller 2003, eq. 20: W = 315 / (64 pi h^9) (h^2 - r^2)^3.
struct Poly6 {
  Real h2, factor;
  SOLVO_HD explicit Poly6(Real h)
      : h2(h * h), factor(Real(315) / (Real(64) * pi * h * h * h * h * h * h * h * h * h)) {}
  SOLVO_HD Real W(Real r2) const {
    if (r2 >= h2) return 0;
    const Real d = h2 - r2;
    return factor * d * d * d;
  }
};

/// Müller 2003, eq. 21, gradient: grad W = -45 / (pi h^6) (h - r)^2 x / r.
struct SpikyGradient {
  Real h, factor;
  SOLVO_HD explicit SpikyGradient(Real h_)
      : h(h_), factor(Real(-45) / (pi * h_ * h_ * h_ * h_ * h_ * h_)) {}
  /// x: vector from the neighbour to the particle; r = |x|.
  SOLVO_HD Vec3 grad(Vec3 x, Real r) const {
    if (r >= h || r <= Real(0)) return {0, 0, 0};
    const Real d = h - r;
    return (factor * d * d / r) * x;
  }
};

/// Müller 2003, eq. 22, Laplacian: lap W = 45 / (pi h^6) (h - r).
struct ViscosityLaplacian {
  Real h, factor;
  SOLVO_HD explicit ViscosityLaplacian(Real h_)
      : h(h_), factor(Real(45) / (pi * h_ * h_ * h_ * h_ * h_ * h_)) {}
  SOLVO_HD Real laplacian(Real r) const { return r >= h ? Real(0) : factor * (h - r); }
};

/// Monaghan 1992 cubic spline with support h: q = r / h,
/// W = 8 / (pi h^3) (6 q^3 - 6 q^2 + 1) for q <= 1/2, 8 / (pi h^3) 2 (1 - q)^3 for q <= 1.
struct CubicSpline {
  Real h, inv_h, k, l;
  SOLVO_HD explicit CubicSpline(Real h_)
      : h(h_),
        inv_h(Real(1) / h_),
        k(Real(8) / (pi * h_ * h_ * h_)),
        l(Real(48) / (pi * h_ * h_ * h_)) {}
  SOLVO_HD Real W(Real r2) const {
    const Real q = sqrt(r2) * inv_h;
    if (q >= Real(1)) return 0;
    if (q <= Real(0.5)) return k * (Real(6) * q * q * q - Real(6) * q * q + Real(1));
    const Real d = Real(1) - q;
    return k * Real(2) * d * d * d;
  }
  SOLVO_HD Vec3 grad(Vec3 x, Real r) const {
    const Real q = r * inv_h;
    if (q >= Real(1) || r <= Real(0)) return {0, 0, 0};
    const Real g =
        q <= Real(0.5) ? l * q * (Real(3) * q - Real(2)) : -l * (Real(1) - q) * (Real(1) - q);
    return (g * inv_h / r) * x;
  }
};

}  // namespace solvo::sph
