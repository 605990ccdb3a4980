#pragma once
// The columns that SPH plugins share: who adds each (with its unit and doc) and who reads it.
#include <cstdint>

#include "solvo/column.hpp"
#include "solvo/columns.hpp"
#include "solvo/vec3.hpp"

namespace solvo::sph::columns {

using namespace solvo::columns;

// The fluid solver's (wcsph).
inline constexpr Column<Real> mass{"mass"};                  ///< kg; a boundary's: Akinci 2012 Psi
inline constexpr Column<Real> density{"density"};            ///< kg/m^3
inline constexpr Column<Real> pressure{"pressure"};          ///< Pa
inline constexpr Column<Vec3> acceleration{"acceleration"};  ///< m/s^2
// The boundary's (akinci2012).
inline constexpr Column<Real> boundary_viscosity{"boundary_viscosity"};  ///< Akinci friction
inline constexpr Column<Vec3> boundary_force{"boundary_force"};  ///< N, the fluid on a particle
// The solids' (sampling, Eq. 4).
inline constexpr Column<Real> volume_mass{"volume_mass"};  ///< kg, m_vs (Eq. 4)
inline constexpr Column<Real> solid_mass{"solid_mass"};    ///< kg, m_s = rho_s V / N
inline constexpr Column<std::int32_t> origin{"origin"};    ///< the solid's index + 1
inline constexpr Column<std::int32_t> surface{"surface"};  ///< 1: on the solid's surface
// The rigid bodies'.
inline constexpr Column<Vec3> body_offset{"body_offset"};  ///< m, in the body's frame
// The phase change's (sph::PhaseChange).
inline constexpr Column<Real> solid_fraction{"solid_fraction"};      ///< phi_s
inline constexpr Column<Real> exposure_support{"exposure_support"};  ///< m, h_e
inline constexpr Column<Real> exposure_volume{"exposure_volume"};    ///< m^3, V_e
// Akinci 2013 surface tension's.
inline constexpr Column<Vec3> surface_normal{"surface_normal"};
inline constexpr Column<Vec3> surface_normal_previous{"surface_normal_previous"};

}  // namespace solvo::sph::columns
