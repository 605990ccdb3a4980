#pragma once
// Eq. 2 over the solid and the shared phase change's exposure rule, the kernels in their
// order. The plugin runs gather_excitation() (or folds the force pass's sums) and then
// sph::PhaseChange::detach() (solvo/sph/phase_change.hpp), which runs the kernels that
// expose() and detach() run here; the tests call these, on the dissolution's own views, to
// check each stage on hand-made states.
#include <cstdint>

#include "dissolution_kernels.hpp"
#include "solvo/buffer.hpp"
#include "solvo/sph/phase_change_kernels.hpp"

namespace solvo::dissolution {

/// The phase change's view of the dissolution's columns: E_s is the energy, E0 the threshold.
inline sph::PhaseChangeViews phase_change_views(const Views& v) {
  return {v.x,
          v.phase,
          v.body,
          v.mass,
          v.solid_mass,
          v.excitation,
          v.activation,
          v.dissolved_at,
          v.solid_fraction,
          v.exposure_support,
          v.exposure_volume,
          v.n};
}
inline sph::PhaseChangeRule phase_change_rule(const Settings& s) {
  return {s.h, s.rest_density, s.exposure, s.solid_support};
}

/// phi_s for the particles past E0, where the phase change applies the exposure rule; with
/// Settings::solid_support the exposure volumes first, where *exposure_stale says the solids
/// changed (nullptr: always).
inline void expose(Backend& b, const NeighbourGrid& grid, const Views& v, const Settings& s,
                   Index* exposure_stale) {
  SOLVO_RUN_KERNEL(b, phase_change_exposure_volumes, grid.view(), phase_change_views(v),
                   phase_change_rule(s), exposure_stale);
  SOLVO_RUN_KERNEL(b, phase_change_exposure, grid.view(), phase_change_views(v),
                   phase_change_rule(s), false);
}

/// Marks the grid's cells that hold fluid and adds Eq. 2's excitation to every solid particle
/// (scanning only those cells).
inline void gather_excitation(Backend& b, const NeighbourGrid& grid, const Views& v,
                              const Settings& s, BodyMotion motion,
                              Buffer<std::uint8_t>& fluid_cells) {
  fluid_cells.resize(b, Index(grid.cell_count()));
  SOLVO_RUN_KERNEL(b, dissolution_fluid_cells, grid.view(), v, fluid_cells.data());
  SOLVO_RUN_KERNEL(b, dissolution_excite, grid.view(),
                   static_cast<const std::uint8_t*>(fluid_cells.data()), v, s, motion);
}

/// gather_excitation(), then expose().
inline void excite(Backend& b, const NeighbourGrid& grid, const Views& v, const Settings& s,
                   BodyMotion motion, Buffer<std::uint8_t>& fluid_cells,
                   Index* exposure_stale = nullptr) {
  gather_excitation(b, grid, v, s, motion, fluid_cells);
  expose(b, grid, v, s, exposure_stale);
}

/// The same where the fluid's force pass summed Eq. 2 into `sums` (sph::ExcitationRequest):
/// folds them into E_s (clearing them), then expose().
inline void excite_from_sums(Backend& b, const NeighbourGrid& grid, const Views& v,
                             const Settings& s, Real* sums, Index* exposure_stale = nullptr) {
  SOLVO_RUN_KERNEL(b, dissolution_fold_sums, v, sums);
  expose(b, grid, v, s, exposure_stale);
}

/// The phase change of the exposed particles past E0 (what sph::PhaseChange::detach() runs
/// after expose()).
inline void detach(Backend& b, const Views& v, const Settings& s, double time,
                   Index* solids_changed, Index* exposure_stale) {
  SOLVO_RUN_KERNEL(b, phase_change_detach, GridView{}, phase_change_views(v), phase_change_rule(s),
                   time, sph::ChangedSolids{solids_changed}, exposure_stale);
}

}  // namespace solvo::dissolution
