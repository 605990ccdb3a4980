#pragma once
// One step of Eq. 6 on the melting's views, the kernels in their order: the heaters'
// temperature now, the cells that hold heaters, the gather over the solid. The plugin runs
// it and then sph::PhaseChange::detach(); the tests call it on hand-made states.
#include <cstdint>

#include "melting_kernels.hpp"
#include "solvo/buffer.hpp"
#include "solvo/columns.hpp"
#include "solvo/particle_set.hpp"
#include "solvo/sph/columns.hpp"

namespace solvo::melting {

/// The conduction kernels' columns of `ps` (the plugin's and the tests' lattices).
inline ConductionViews conduction_views(ParticleSet& ps) {
  return {ps.field(columns::position).data,
          ps.field(columns::phase).data,
          ps.field<std::int32_t>("heater").data,
          ps.field(sph::columns::mass).data,
          ps.field(sph::columns::density).data,
          ps.field(sph::columns::solid_mass).data,
          ps.field<Real>("thermal_volume").data,
          ps.field<Real>("conductivity").data,
          ps.field<Real>("heat_capacity").data,
          ps.field<Real>("melting_temperature").data,
          ps.field<Real>("latent_heat").data,
          ps.field<Real>("enthalpy").data,
          ps.field<Real>("temperature").data,
          ps.field<Real>("conduction_rate").data,
          ps.field<std::int32_t>("heater_faces").data,
          ps.field<Real>("heater_weight").data,
          ps.size()};
}

inline void heat(Backend& b, const NeighbourGrid& grid, const Views& v, const HeaterField& f,
                 const Settings& s, Real dt, Buffer<std::uint8_t>& heater_cells) {
  SOLVO_RUN_KERNEL(b, melting_heater_temperature, v, f);
  heater_cells.resize(b, Index(grid.cell_count()));
  SOLVO_RUN_KERNEL(b, melting_heater_cells, grid.view(), v, heater_cells.data());
  SOLVO_RUN_KERNEL(b, melting_heat, grid.view(),
                   static_cast<const std::uint8_t*>(heater_cells.data()), v, s, dt);
}

}  // namespace solvo::melting

namespace solvo::melting {

/// One step of heat_model conduction: the heaters' temperature now (Dirichlet) or, with
/// fixed-flux heaters (s.flux), their receivers' weights S_h; the rates of the heat equation
/// plus the heaters' flux; then e and T. `v` gives the heaters' columns (x, heater,
/// temperature).
inline void conduct(Backend& b, const NeighbourGrid& grid, const Views& v,
                    const ConductionViews& cv, const HeaterField& f, const ConductionSettings& s,
                    Real dt) {
  if (s.flux)
    SOLVO_RUN_KERNEL(b, melting_flux_weights, grid.view(), cv, s);
  else
    SOLVO_RUN_KERNEL(b, melting_heater_temperature, v, f);
  SOLVO_RUN_KERNEL(b, melting_conduction_rate, grid.view(), cv, s);
  if (s.flux) SOLVO_RUN_KERNEL(b, melting_flux_source, grid.view(), cv, s);
  SOLVO_RUN_KERNEL(b, melting_conduction_update, cv, s, dt);
}

}  // namespace solvo::melting
