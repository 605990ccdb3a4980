#pragma once
// Values of the integer `phase` column: which group a particle belongs to. Writers
// export it, so ParaView users can threshold fluid, walls and solids apart.
#include <cstdint>

namespace solvo::phase {

constexpr std::int32_t fluid = 0;     ///< moves with the fluid solver
constexpr std::int32_t boundary = 1;  ///< static wall (container)
constexpr std::int32_t solid = 2;     ///< part of a solid; `body` holds its rigid body id
constexpr std::int32_t bubble = 3;    ///< gas bubble (appears and vanishes)

}  // namespace solvo::phase
