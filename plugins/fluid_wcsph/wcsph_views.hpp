#pragma once
// The columns the wcsph kernels read and write, taken from a particle set (host).
#include "solvo/particle_set.hpp"
#include "wcsph_kernels.hpp"

namespace solvo::wcsph {

/// No surface normals, surface tension, neighbour list or excitation: the caller sets those it
/// wants.
inline FluidViews views_of(ParticleSet& ps) {
  return FluidViews{ps.field<Vec3>("position").data,
                    ps.field<Vec3>("velocity").data,
                    ps.field<Vec3>("acceleration").data,
                    ps.field<std::int32_t>("phase").data,
                    ps.field<Real>("mass").data,
                    ps.field<Real>("density").data,
                    ps.field<Real>("pressure").data,
                    ps.field<Real>("boundary_viscosity").data,
                    nullptr,
                    nullptr,
                    NeighbourListView{},
                    nullptr,
                    nullptr,
                    ps.size()};
}

}  // namespace solvo::wcsph
