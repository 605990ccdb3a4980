#pragma once
#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"
#include "sph_sampling.hpp"

/// p / rho^2 from the number density with the wall continuum (see sph_sampling.hpp).
SOLVO_DECLARE_KERNEL(void, sph_sampling_density,
                     (Backend & b, GridView grid, View<const Vec3> x, solvo::geometry::SdfView sdf,
                      sampler_sph::RelaxSettings s, View<Real> rho))

/// One damped pseudo-time step of the pressure relaxation: updates v and writes the new,
/// projected positions to `next` (x is read by neighbours, so it is not written here).
SOLVO_DECLARE_KERNEL(void, sph_sampling_step,
                     (Backend & b, GridView grid, View<const Vec3> x, View<Vec3> v,
                      View<const Real> rho, solvo::geometry::SdfView sdf,
                      sampler_sph::RelaxSettings s, View<Vec3> next))
