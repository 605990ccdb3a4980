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
