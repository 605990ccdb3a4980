#pragma once
// Entry points of melting.kernels.inl (paper, section 8.3: Eq. 6).
#include <cstdint>

#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"

namespace solvo::melting {

struct Views {
  const Vec3* x;
  const std::int32_t* phase;
  const std::int32_t* heater;  ///< 1: a heater particle (the pan), 0: any other
  const Real* volume_mass;     ///< m_vs (Eq. 4)
  Real* temperature;           ///< theta of the heater particles (K); 0 elsewhere
  Real* energy;                ///< E_s (J), Eq. 6 accumulated over time
  Index n;
};

/// The pan's temperature at one time: theta(x) = theta0 + gradient . (x - centre).
struct HeaterField {
  Real theta0;    ///< K, at the centre (a constant or the time table's value now)
  Vec3 gradient;  ///< K/m
  Vec3 centre;    ///< m, the middle of the heater's bounding box
};

struct Settings {
  Real h;              ///< support of the poly6 kernel (the fluid's)
  Real heater_volume;  ///< V_h = d_h^3 of a heater particle (m^3)
  Real rate;           ///< c, heat_rate (J / (kg K s))
};

/// heat_model conduction (Cleary & Monaghan 1999): the columns of the heat equation.
struct ConductionViews {
  const Vec3* x;
  const std::int32_t* phase;
  const std::int32_t* heater;
  const Real* mass;                  ///< fluid: its mass
  const Real* density;               ///< fluid: rho
  const Real* solid_mass;            ///< solid: m_s = rho_s V / N (the mass it melts into)
  const Real* volume;                ///< solid: V / N of its solid; heater: d_h^3 (m^3)
  const Real* conductivity;          ///< solid and heater: k (W / (m K)); fluid: the fluid's
  const Real* heat_capacity;         ///< c of the material the particle started as (J / (kg K))
  const Real* melting_temperature;   ///< T_m of that material (K); fluid from the start: 0
  const Real* latent_heat;           ///< L of that material (J/kg); fluid from the start: 0
  Real* enthalpy;                    ///< e (J/kg)
  Real* temperature;                 ///< T (K)
  Real* rate;                        ///< de/dt of this step (W/kg)
  const std::int32_t* heater_faces;  ///< flux heaters: bits of the exposed lattice faces
  Real* heater_weight;               ///< flux heaters: S_h = sum_a V_a W_ah over its receivers
  Index n;
};

/// The bits of melting::ConductionViews::heater_faces: the heater's lattice neighbour across
/// that face lies outside the heater shape. Bit 2 a is +e_a, bit 2 a + 1 is -e_a. A heater
/// emits through an exposed face into the particles in that face's pyramid: r = x_a - x_h
/// (r . n > 0) no less along the face's normal n than along the other two axes.
SOLVO_HD SOLVO_INLINE bool faces_towards(std::int32_t faces, Vec3 r) {
  const Real ax = r.x < 0 ? -r.x : r.x, ay = r.y < 0 ? -r.y : r.y, az = r.z < 0 ? -r.z : r.z;
  const bool x = ax > 0 && ax >= ay && ax >= az, y = ay > 0 && ay >= ax && ay >= az,
             z = az > 0 && az >= ax && az >= ay;
  return (x && (faces & (r.x > 0 ? 1 : 2))) || (y && (faces & (r.y > 0 ? 4 : 8))) ||
         (z && (faces & (r.z > 0 ? 16 : 32)));
}

struct ConductionSettings {
  Real h;                    ///< support of the cubic spline kernel (the fluid's)
  Real eta2;                 ///< eta^2 = 0.01 h^2, keeps 1 / (r^2 + eta^2) finite
  Real fluid_conductivity;   ///< k_l (W / (m K))
  Real fluid_heat_capacity;  ///< c_l (J / (kg K))
  std::int32_t flux;         ///< 1: fixed-flux heaters (heater_flux), 0: Dirichlet at theta
  Real heat_flux;            ///< q (W/m^2) of fixed-flux heaters
  Real heater_area;          ///< A_h = d_h^2, the area a surface heater particle emits through
};

/// T(e) of a particle that started as a material of heat capacity c, melting temperature
/// T_m and latent heat L, melting into fluid of heat capacity c_l (enthalpy from 0 K):
///   e <= c T_m:          T = e / c                       (solid)
///   c T_m < e < c T_m + L: T = T_m                       (melting: absorbing L)
///   e >= c T_m + L:      T = T_m + (e - c T_m - L) / c_l (melted)
/// A fluid from the start has T_m = L = 0 and c = c_l: T = e / c_l.
SOLVO_HD SOLVO_INLINE Real temperature_of(Real e, Real c, Real tm, Real latent, Real cl) {
  const Real solidus = c * tm;
  if (e <= solidus) return e / c;
  if (e < solidus + latent) return tm;
  return tm + (e - solidus - latent) / cl;
}

}  // namespace solvo::melting

/// theta = f.theta0 + f.gradient . (x - f.centre) on every heater particle.
SOLVO_DECLARE_KERNEL(void, melting_heater_temperature,
                     (Backend & b, melting::Views v, melting::HeaterField f))
/// cells[c] = 1 where cell c of the grid holds a heater particle, else 0.
SOLVO_DECLARE_KERNEL(void, melting_heater_cells,
                     (Backend & b, GridView grid, melting::Views v, std::uint8_t* cells))
/// Eq. 6 as a rate, over one step dt:
///   E_s += dt c m_vs sum_h V_h theta_h W_poly6(x_s - x_h, h)
/// for every solid particle, scanning only the cells that hold heater particles.
SOLVO_DECLARE_KERNEL(void, melting_heat,
                     (Backend & b, GridView grid, const std::uint8_t* heater_cells,
                      melting::Views v, melting::Settings s, Real dt))
/// heat_model conduction, Cleary & Monaghan 1999 (eq. 8): for every fluid and solid particle
///   de_a/dt = (V_a / m_a) sum_b V_b K_ab (T_a - T_b) r_ab . grad_a W_ab / (r_ab^2 + eta^2)
/// over the fluid, solid and heater particles b within h, K_ab = 4 k_a k_b / (k_a + k_b) (twice
/// the harmonic mean), V = m / rho. Walls that are not heaters take no part (adiabatic), nor do
/// fixed-flux heaters (s.flux: their heat enters as melting_flux_source).
SOLVO_DECLARE_KERNEL(void, melting_conduction_rate,
                     (Backend & b, GridView grid, melting::ConductionViews v,
                      melting::ConductionSettings s))
/// Fixed-flux heaters, pass 1: on every heater particle h with exposed faces,
///   S_h = sum_a V_a W_ah
/// over its receivers a: fluid and solid particles within h in the pyramid of an exposed face
/// (faces_towards(faces_h, x_a - x_h)); 0 where none (W the cubic spline).
SOLVO_DECLARE_KERNEL(void, melting_flux_weights,
                     (Backend & b, GridView grid, melting::ConductionViews v,
                      melting::ConductionSettings s))
/// Fixed-flux heaters, pass 2: every fluid and solid particle a adds its share of the power
/// q A_h of each heater h it receives from,
///   de_a/dt += (1 / m_a) sum_h q A_h V_a W_ah / S_h,
/// so that the particles touching h take q A_h in all (sum_a V_a W_ah / S_h = 1).
SOLVO_DECLARE_KERNEL(void, melting_flux_source,
                     (Backend & b, GridView grid, melting::ConductionViews v,
                      melting::ConductionSettings s))
/// e += dt de/dt and T = T(e) on every fluid and solid particle; heaters keep theta (Dirichlet).
SOLVO_DECLARE_KERNEL(void, melting_conduction_update,
                     (Backend & b, melting::ConductionViews v, melting::ConductionSettings s,
                      Real dt))
