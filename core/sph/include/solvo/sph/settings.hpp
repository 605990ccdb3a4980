#pragma once
// What the fluid solver publishes (Simulation::share) for the plugins whose sums must use
// the same kernel and support: boundaries, dissolution, surface tension.
#include <cmath>

#include "solvo/neighbour_list.hpp"
#include "solvo/vec3.hpp"

namespace solvo::sph {

enum class Kernel : int { muller, cubic_spline };

/// The pressure p_b that a fluid particle i assigns to a boundary neighbour b in the
/// symmetric pressure term m_b (p_i / rho_i^2 + p_b / rho0^2) grad W_ib (rho_b = rho0):
/// - akinci2012: none (Akinci et al. 2012 eq. 10 as printed: p_i / rho_i^2 alone), which
///   holds fluid at half the stiffness of fluid and lets it pack against walls;
/// - mirrored: p_b = p_i;
/// - hydrostatic: p_b = p_i + rho_i g . (x_b - x_i), the mirrored pressure plus the weight of
///   the fluid between i and b (Adami, Hu & Adams 2012, eq. 27, with one fluid neighbour
///   and the wall's own acceleration left out), so that a wall below fluid at rest pushes
///   with the pressure the fluid would have there.
enum class WallPressure : int { akinci2012, mirrored, hydrostatic };

struct WallPressureModel {
  WallPressure mode = WallPressure::akinci2012;
  Real rest_density = 1000;
  Vec3 gravity{0, 0, 0};

  /// p_b / rho0^2 for the boundary neighbours of one fluid particle, set up once per
  /// particle so that the neighbour loop does a dot product and a max, with no branch and
  /// four registers: p_b / rho0^2 = max(c + k . x_ib, 0), c = p_i / rho0^2 (0 for
  /// akinci2012), k = -rho_i g / rho0^2 (hydrostatic) or 0.
  struct ForParticle {
    Real c;
    Vec3 k;
    /// x_ib = x_i - x_b.
    SOLVO_HD Real term(Vec3 x_ib) const {
      const Real t = c + dot(k, x_ib);
      return t > Real(0) ? t : Real(0);  // p_b clamped at zero, as p_i is
    }
  };

  /// For fluid particle i with pressure p_i and density rho_i.
  SOLVO_HD ForParticle at(Real p_i, Real rho_i) const {
    const Real inv = Real(1) / (rest_density * rest_density);
    const Real c = mode == WallPressure::akinci2012 ? Real(0) : p_i * inv;
    const Real k = mode == WallPressure::hydrostatic ? -rho_i * inv : Real(0);
    return {c, k * gravity};
  }
};

/// What a fluid solver publishes when it records its fluid particles' neighbours in its
/// density pass: the list of the current step, valid from the density stage to the end of
/// the forces stage (positions unchanged); count null when there is none.
struct FluidNeighbours {
  const NeighbourListView* list;
};

struct Settings {
  Real support_radius;  ///< h
  Real rest_density;    ///< rho0
  Real sound_speed;     ///< c
  Kernel kernel;
  WallPressureModel wall_pressure{};  ///< how walls push (the reaction uses the same)
};

}  // namespace solvo::sph

namespace solvo::sph {

/// The density of fluid at rest under gravity, from the Tait law (Becker & Teschner 2007
/// eq. 7): rho(depth) = rho0 (1 + rho0 |g| depth / B)^(1/gamma), depth measured down from
/// the initial free surface. The fluid publishes it so that walls start consistent with it.
struct HydrostaticState {
  Vec3 up;         ///< unit vector against gravity
  double surface;  ///< height (along up) of the initial free surface
  double rest_density, gravity, stiffness, gamma;

  double density(Vec3 x) const {
    const double depth = surface - double(dot(x, up));
    if (depth <= 0) return rest_density;
    return rest_density * std::pow(1.0 + rest_density * gravity * depth / stiffness, 1.0 / gamma);
  }
};

}  // namespace solvo::sph
