#include "solvo/geometry/solid_sampling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>

#include "solvo/phase.hpp"
#include "solvo/sph/columns.hpp"

namespace solvo::geometry {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Count, spacing and volume mass (Eq. 4) of the sampled positions.
void finish_solid(const SolidRequest& r, SampledSolid& out) {
  out.count = std::int64_t(out.positions.size());
  out.spacing = std::cbrt(out.volume / double(out.count));
  const auto t0 = std::chrono::steady_clock::now();
  const double support = r.support > 0 ? r.support : r.support_factor * out.spacing;
  out.mass = compute_volume_mass(out.positions, out.sdf, out.volume, r.density, support);
  out.volume_mass_seconds = seconds_since(t0);
}

/// The two parts of a refined solid sampled on their own, joined, and given one volume mass.
SampledSolid sample_refined(const SolidRequest& r, Backend& backend, const Cache& cache) {
  if (r.count > 0 || r.spacing <= 0)
    throw Error(r.name + ": a refined solid needs a 'spacing' (not a 'count')");
  if (!(r.refine_spacing > 0)) throw Error(r.name + ": refine: 'spacing' must be positive");
  SolidRequest coarse = r;
  coarse.refine = nullptr;
  coarse.shape = make_difference(r.shape, {r.refine});
  coarse.name = r.name + ", outside 'refine'";
  SolidRequest fine = coarse;
  fine.shape = make_intersection({r.shape, r.refine});
  fine.spacing = r.refine_spacing;
  fine.name = r.name + ", inside 'refine'";
  SampledSolid out = sample_solid(coarse, backend, cache);
  const SampledSolid inner = sample_solid(fine, backend, cache);
  out.positions.insert(out.positions.end(), inner.positions.begin(), inner.positions.end());
  out.sampling_seconds += inner.sampling_seconds;
  out.sdf_seconds += inner.sdf_seconds;
  out.samples_from_cache = out.samples_from_cache && inner.samples_from_cache;

  const double spacing = std::min(r.spacing, r.refine_spacing);
  auto t0 = std::chrono::steady_clock::now();
  bool cached = false;
  out.sdf = SdfGrid::cached(*r.shape, 0.5 * spacing, 3 * spacing, cache, &cached);
  out.sdf_seconds += seconds_since(t0);
  out.sdf_from_cache = out.sdf_from_cache && inner.sdf_from_cache && cached;
  const std::optional<double> exact = r.shape->volume();
  out.volume = exact ? *exact : out.sdf.volume();
  finish_solid(r, out);
  return out;
}

}  // namespace

SampledSolid sample_solid(const SolidRequest& r, Backend& backend, const Cache& cache) {
  if (r.refine) return sample_refined(r, backend, cache);
  if (!r.shape || !r.sampler) throw Error(r.name + ": no shape or no sampler");
  if (r.spacing <= 0 && r.count <= 0) throw Error(r.name + ": give a spacing or a count");
  SampledSolid out;
  // The SDF grid needs a spacing before the volume is known: from the count, the bounds
  // give an upper bound of the volume, refined below.
  double spacing = r.spacing;
  std::optional<double> exact = r.shape->volume();
  if (spacing <= 0) {
    const Vec3d b = r.shape->bounds().size();
    spacing = std::cbrt((exact ? *exact : b.x * b.y * b.z) / double(r.count));
  }
  const double cell = 0.5 * spacing, margin = 3 * spacing;
  auto t0 = std::chrono::steady_clock::now();
  out.sdf = SdfGrid::cached(*r.shape, cell, margin, cache, &out.sdf_from_cache);
  out.sdf_seconds = seconds_since(t0);
  out.volume = exact ? *exact : out.sdf.volume();

  SamplingTask task;
  task.backend = &backend;
  task.sdf = &out.sdf;
  task.volume = out.volume;
  if (r.count > 0) {
    task.count = r.count;
    task.spacing = std::cbrt(out.volume / double(r.count));
  } else {
    task.spacing = r.spacing;
    const double n = std::round(out.volume / (spacing * spacing * spacing));
    task.count = n < 1 ? 0 : n > 2e9 ? std::int64_t(2e9) : std::int64_t(n);
  }
  check_sampling_task(task, r.name);

  std::ostringstream key;
  key.precision(17);
  key << r.shape->key() << "|" << r.sampler_name << ":" << r.sampler->key()
      << "|count=" << task.count << "|spacing=" << task.spacing << "|cell=" << cell
      << "|real=" << sizeof(Real) << "|backend=" << to_string(backend.kind());
  t0 = std::chrono::steady_clock::now();
  if (r.use_cache) {
    if (auto bytes = cache.read("samples", key.str());
        bytes && !bytes->empty() && bytes->size() % sizeof(Vec3) == 0) {
      out.positions.resize(bytes->size() / sizeof(Vec3));
      std::memcpy(out.positions.data(), bytes->data(), bytes->size());
      out.samples_from_cache = true;
    }
  }
  if (!out.samples_from_cache) {
    out.positions = r.sampler->sample(task);
    if (out.positions.empty()) throw Error(r.name + ": the sampler produced no particles");
    if (r.use_cache)
      cache.write("samples", key.str(),
                  std::string(reinterpret_cast<const char*>(out.positions.data()),
                              out.positions.size() * sizeof(Vec3)));
  }
  out.sampling_seconds = seconds_since(t0);
  finish_solid(r, out);
  return out;
}

void append_solid(ParticleSet& ps, const SampledSolid& solid, std::int32_t body, Vec3 velocity) {
  ps.add_field(sph::columns::volume_mass, "kg", true,
               "volume mass m_vs of solid particles (Eq. 4)");
  ps.add_field(sph::columns::solid_mass, "kg", false,
               "mass m_s = rho_s V / N of a solid particle (it keeps it when it dissolves)");
  ps.add_field(sph::columns::surface, "1", true,
               "1 where a solid particle took its volume mass from the nearest "
               "interior particle");
  ps.add_field(sph::columns::origin, "1", true,
               "1 + index of the scene solid a particle was sampled in (it keeps "
               "it when it dissolves or its body splits); 0: not from a solid");
  const std::size_t n = solid.positions.size();
  const Index first = ps.append(std::int64_t(n));
  ps.upload(columns::position, solid.positions, first);
  ps.upload(columns::velocity, std::vector<Vec3>(n, velocity), first);
  ps.upload(columns::phase, std::vector<std::int32_t>(n, phase::solid), first);
  ps.upload(columns::body, std::vector<std::int32_t>(n, body), first);
  ps.upload(sph::columns::origin, std::vector<std::int32_t>(n, body + 1), first);
  ps.upload(sph::columns::volume_mass, solid.mass.volume_mass, first);
  ps.upload(sph::columns::solid_mass, std::vector<Real>(n, Real(solid.mass.particle_mass)), first);
  ps.upload(sph::columns::surface,
            std::vector<std::int32_t>(solid.mass.surface.begin(), solid.mass.surface.end()), first);
}

}  // namespace solvo::geometry
