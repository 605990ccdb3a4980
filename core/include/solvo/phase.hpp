#pragma once
// Values of the integer `phase` column: which group a particle belongs to. Writers
// export it, so ParaView users can threshold fluid, walls and solids apart.
#include <cstdint>

namespace solvo::phase {

constexpr std::int32_t fluid = 0;     ///< moves with the fluid solver
constexpr std::int32_t boundary = 1;  ///< static wall (container)
constexpr std::int32_t solid = 2;     ///< part of a solid; `body` holds its rigid body id
constexpr std::int32_t bubble = 3;    ///< gas bubble (appears and vanishes)
/// Eroded grain carried by the flow (plugins/sediment): keeps the solid's mass m_s, moves by
/// its own drag law, and is re-attached as `solid` where it comes to rest on one. Like a
/// bubble it is in no SPH sum of the fluid, walls or solids (density, forces, volumes Psi).
constexpr std::int32_t sediment = 4;

/// Whether a particle of phase p takes part in the SPH sums of the fluid, walls and solids
/// (density, pressure and viscous forces, surface tension): fluid, boundary and solid do;
/// bubbles and sediment are dispersed phases that only read the fluid around them.
constexpr bool in_sph_sums(std::int32_t p) {
  return p != bubble && p != sediment;
}

}  // namespace solvo::phase
