#pragma once
// The columns the wcsph kernels read and write, taken from a particle set (host).
#include "solvo/particle_set.hpp"
#include "solvo/sph/columns.hpp"
#include "wcsph_kernels.hpp"

namespace solvo::wcsph {

/// No surface normals, surface tension, neighbour list or excitation: the caller sets those it
/// wants.
inline FluidViews views_of(ParticleSet& ps) {
  return FluidViews{ps.field(columns::position).data,
                    ps.field(columns::velocity).data,
                    ps.field(sph::columns::acceleration).data,
                    ps.field(columns::phase).data,
                    ps.field(sph::columns::mass).data,
                    ps.field(sph::columns::density).data,
                    ps.field(sph::columns::pressure).data,
                    ps.field(sph::columns::boundary_viscosity).data,
                    nullptr,
                    nullptr,
                    NeighbourListView{},
                    nullptr,
                    nullptr,
                    nullptr,
                    ps.size()};
}

}  // namespace solvo::wcsph
