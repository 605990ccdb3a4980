#pragma once
// Eq. 2 over the solid and the exposure rule's phi_s, the kernels in their order: shared by
// the plugin and the tests, so that both run the same sequence.
#include <cstdint>

#include "dissolution_kernels.hpp"
#include "solvo/buffer.hpp"

namespace solvo::dissolution {

/// Marks the grid's cells that hold fluid, adds Eq. 2's excitation to every solid particle
/// (scanning only those cells), then computes phi_s for the particles past E0, where
/// dissolution_detach applies the exposure rule. With Settings::solid_support the exposure
/// volumes come first, where *exposure_stale says the solids changed (nullptr: always).
inline void excite(Backend& b, const NeighbourGrid& grid, const Views& v, const Settings& s,
                   BodyMotion motion, Buffer<std::uint8_t>& fluid_cells,
                   Index* exposure_stale = nullptr) {
  fluid_cells.resize(b, Index(grid.cell_count()));
  SOLVO_RUN_KERNEL(b, dissolution_fluid_cells, grid.view(), v, fluid_cells.data());
  SOLVO_RUN_KERNEL(b, dissolution_excite, grid.view(),
                   static_cast<const std::uint8_t*>(fluid_cells.data()), v, s, motion);
  SOLVO_RUN_KERNEL(b, dissolution_exposure_volumes, grid.view(), v, s, exposure_stale);
  SOLVO_RUN_KERNEL(b, dissolution_exposure, grid.view(), v, s, false);
}

}  // namespace solvo::dissolution
