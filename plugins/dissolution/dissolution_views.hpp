#pragma once
// The columns the dissolution kernels read and write, taken from a particle set (host).
#include "dissolution_kernels.hpp"
#include "solvo/particle_set.hpp"
#include "solvo/sph/columns.hpp"

namespace solvo::dissolution {

inline Views views_of(ParticleSet& ps) {
  return {ps.field(columns::position).data,
          ps.field(columns::velocity).data,
          ps.field(columns::phase).data,
          ps.field(columns::body).data,
          ps.field(sph::columns::mass).data,
          ps.field(sph::columns::density).data,
          ps.field(sph::columns::volume_mass).data,
          ps.field(sph::columns::solid_mass).data,
          ps.field<Real>("activation_energy").data,
          ps.field<Real>("excitation").data,
          ps.field<Real>("dissolved_at").data,
          ps.field(sph::columns::solid_fraction).data,
          ps.field(sph::columns::exposure_support).data,
          ps.field(sph::columns::exposure_volume).data,
          ps.size()};
}

}  // namespace solvo::dissolution
