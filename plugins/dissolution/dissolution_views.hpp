#pragma once
// The columns the dissolution kernels read and write, taken from a particle set (host).
#include "dissolution_kernels.hpp"
#include "solvo/particle_set.hpp"

namespace solvo::dissolution {

inline Views views_of(ParticleSet& ps) {
  return {ps.field<Vec3>("position").data,
          ps.field<Vec3>("velocity").data,
          ps.field<std::int32_t>("phase").data,
          ps.field<std::int32_t>("body").data,
          ps.field<Real>("mass").data,
          ps.field<Real>("density").data,
          ps.field<Real>("volume_mass").data,
          ps.field<Real>("solid_mass").data,
          ps.field<Real>("activation_energy").data,
          ps.field<Real>("excitation").data,
          ps.field<Real>("dissolved_at").data,
          ps.field<Real>("solid_fraction").data,
          ps.field<Real>("exposure_support").data,
          ps.field<Real>("exposure_volume").data,
          ps.size()};
}

}  // namespace solvo::dissolution
