#pragma once
// From a shape to a sampled solid: SDF grid (cached for meshes), the sampler's particles
// (cached), and their volume mass (Eq. 4). `solvo sample` and scene solids both use this.
#include <cstdint>
#include <string>
#include <vector>

#include "solvo/geometry/cache.hpp"
#include "solvo/geometry/sampler.hpp"
#include "solvo/geometry/sdf_grid.hpp"
#include "solvo/geometry/volume_mass.hpp"
#include "solvo/particle_set.hpp"

namespace solvo::geometry {

struct SolidRequest {
  std::string name;  ///< for messages ("solid 'bunny'")
  ShapePtr shape;
  Sampler* sampler = nullptr;
  std::string sampler_name;
  double spacing = 0;         ///< particle spacing; 0: from count
  std::int64_t count = 0;     ///< number of particles; 0: V / spacing^3
  double density = 1000;      ///< kg/m^3, for the particle mass of Eq. 4
  double support = 0;         ///< SPH support h of Eq. 4; 0: support_factor spacings
  double support_factor = 2;  ///< h in particle spacings when `support` is 0
  bool use_cache = true;
  /// Non-homogeneous sampling (paper Fig. 5): the part of `shape` inside `refine` is sampled
  /// at `refine_spacing`, the rest at `spacing`; one solid, one volume mass (Eq. 4) over all.
  ShapePtr refine;
  double refine_spacing = 0;
};

struct SampledSolid {
  std::vector<Vec3> positions;
  VolumeMass mass;
  SdfGrid sdf;
  double volume = 0;   ///< of the shape (exact when known, else integrated on the SDF grid)
  double spacing = 0;  ///< (V / N)^(1/3) for the particles made
  std::int64_t count = 0;
  double sdf_seconds = 0, sampling_seconds = 0, volume_mass_seconds = 0;
  bool sdf_from_cache = false, samples_from_cache = false;
};

/// Errors (a spacing larger than the shape, a count that cannot be made) name
/// `request.name`.
SampledSolid sample_solid(const SolidRequest& request, Backend& backend, const Cache& cache);

/// Appends the particles of `solid` to `ps` as phase solid of body `body` moving at
/// `velocity`, with their columns volume_mass, solid_mass, surface and origin (body + 1: the
/// scene solid, which survives splits and dissolution; added if missing).
void append_solid(ParticleSet& ps, const SampledSolid& solid, std::int32_t body, Vec3 velocity);

}  // namespace solvo::geometry
