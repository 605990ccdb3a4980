#pragma once
// Eq. 2 over the solid and the exposure rule's phi_s, the kernels in their order: shared by
// the plugin and the tests, so that both run the same sequence, with Eq. 2 summed by the
// dissolution's own pass (excite) or by the fluid's force pass (excite_from_sums).
#include <cstdint>

#include "dissolution_kernels.hpp"
#include "solvo/buffer.hpp"

namespace solvo::dissolution {

/// phi_s for the particles past E0, where dissolution_detach applies the exposure rule; with
/// Settings::solid_support the exposure volumes first, where *exposure_stale says the solids
/// changed (nullptr: always).
inline void expose(Backend& b, const NeighbourGrid& grid, const Views& v, const Settings& s,
                   Index* exposure_stale) {
  SOLVO_RUN_KERNEL(b, dissolution_exposure_volumes, grid.view(), v, s, exposure_stale);
  SOLVO_RUN_KERNEL(b, dissolution_exposure, grid.view(), v, s, false);
}

/// Marks the grid's cells that hold fluid, adds Eq. 2's excitation to every solid particle
/// (scanning only those cells), then expose().
inline void excite(Backend& b, const NeighbourGrid& grid, const Views& v, const Settings& s,
                   BodyMotion motion, Buffer<std::uint8_t>& fluid_cells,
                   Index* exposure_stale = nullptr) {
  fluid_cells.resize(b, Index(grid.cell_count()));
  SOLVO_RUN_KERNEL(b, dissolution_fluid_cells, grid.view(), v, fluid_cells.data());
  SOLVO_RUN_KERNEL(b, dissolution_excite, grid.view(),
                   static_cast<const std::uint8_t*>(fluid_cells.data()), v, s, motion);
  expose(b, grid, v, s, exposure_stale);
}

/// The same where the fluid's force pass summed Eq. 2 into `sums` (sph::ExcitationRequest):
/// folds them into E_s (clearing them), then expose().
inline void excite_from_sums(Backend& b, const NeighbourGrid& grid, const Views& v,
                             const Settings& s, Real* sums, Index* exposure_stale = nullptr) {
  SOLVO_RUN_KERNEL(b, dissolution_fold_sums, v, sums);
  expose(b, grid, v, s, exposure_stale);
}

}  // namespace solvo::dissolution
