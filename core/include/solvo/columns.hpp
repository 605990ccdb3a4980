#pragma once
// The columns every particle set has (ParticleSet adds them).
#include <cstdint>

#include "solvo/column.hpp"
#include "solvo/vec3.hpp"

namespace solvo::columns {

inline constexpr Column<std::int32_t> id{"id"};        ///< stable particle id
inline constexpr Column<std::int32_t> phase{"phase"};  ///< solvo/phase.hpp's values
inline constexpr Column<std::int32_t> body{"body"};    ///< rigid body of a solid particle, -1
inline constexpr Column<Vec3> position{"position"};    ///< m
inline constexpr Column<Vec3> velocity{"velocity"};    ///< m/s

}  // namespace solvo::columns
