#include "solvo/solids/solids.hpp"

#include <cmath>
#include <cstdio>

#include "solvo/geometry/solid_sampling.hpp"
#include "solvo/phase.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"
#include "solvo/sph/phase_change.hpp"
#include "solvo/sph/settings.hpp"

namespace solvo::solids {

using namespace geometry;

const Schema& solid_schema() {
  static const Schema s = [] {
    Schema x;
    x.string("name", std::nullopt, "name of the solid, for messages and the output");
    x.real("spacing", 0.0, "m", "particle spacing; 0: the fluid's spacing").at_least(0);
    x.integer("count", 0, "number of particles instead of a spacing; 0: V / spacing^3").at_least(0);
    x.real("density", 1000.0, "kg/m^3", "density of the solid (particle mass, Eq. 4)").positive();
    x.vec3("velocity", std::array<double, 3>{0, 0, 0}, "m/s", "velocity at start");
    x.choice("motion", {"fixed", "kinematic", "dynamic"}, "fixed",
             "fixed: never moves; kinematic: moves with its velocity and angular_velocity; "
             "dynamic: moved by gravity, the fluid and contact (needs rigid: {plugin: "
             "rigid_bodies})");
    x.vec3("angular_velocity", std::array<double, 3>{0, 0, 0}, "rad/s",
           "spin about the centre of mass (kinematic: for ever; dynamic: at start)");
    x.boolean("cache", true, "reuse samples cached by an earlier run of the same solid");
    return x;
  }();
  return s;
}

const Schema& refine_schema() {
  static const Schema s = [] {
    Schema x;
    x.real("spacing", std::nullopt, "m",
           "particle spacing inside the refine shape (the solid's own spacing elsewhere)")
        .positive();
    return x;
  }();
  return s;
}

void read_solid_keys(const Parameters& p, SolidSpec& spec) {
  spec.name = p.string("name");
  spec.spacing = p.real("spacing");
  spec.count = p.integer("count");
  spec.density = p.real("density");
  spec.velocity = p.vec3("velocity");
  spec.motion = p.string("motion");
  spec.angular_velocity = p.vec3("angular_velocity");
  if (spec.motion == "kinematic" && norm(spec.velocity) == 0 && norm(spec.angular_velocity) == 0)
    throw Error("solid '" + spec.name +
                "': a kinematic body needs a velocity or an "
                "angular_velocity (" +
                p.location("motion") + ")");
  spec.cache = p.boolean("cache");
}

void Solids::setup(Simulation& sim) {
  ParticleSet& ps = sim.particles();
  const auto* fluid = sim.shared<sph::Settings>();
  const Cache cache;
  SolidSet set;
  std::vector<SampledSolid> sampled;
  for (std::size_t b = 0; b < specs_.size(); ++b) {
    const SolidSpec& spec = specs_[b];
    const std::string who = "solid '" + spec.name + "' (" + spec.location + ")";
    SolidRequest r;
    r.name = who;
    r.shape = spec.shape;
    r.sampler = spec.sampler.get();
    r.sampler_name = spec.sampler_name;
    r.count = spec.count;
    r.spacing = spec.count > 0 ? 0.0 : spec.spacing > 0 ? spec.spacing : sim.particle_spacing();
    if (r.count == 0 && r.spacing <= 0)
      throw Error(who + ": give 'spacing' or 'count' (there is no fluid spacing to take)");
    r.density = spec.density;
    r.support = fluid ? double(fluid->support_radius) : 0.0;
    r.use_cache = spec.cache;
    r.refine = spec.refine;
    r.refine_spacing = spec.refine_spacing;
    sampled.push_back(sample_solid(r, sim.backend(), cache));
    const SampledSolid& s = sampled.back();
    if (sim.has_domain()) {
      const Vec3 lo = sim.domain_min(), hi = sim.domain_max();
      for (const Vec3& p : s.positions)
        for (int a = 0; a < 3; ++a)
          if (at(p, a) < at(lo, a) || at(p, a) > at(hi, a))
            throw Error(who + ": reaches outside the container, at " + to_string(p));
    }
    for (std::size_t o = 0; o < b; ++o)
      for (const Vec3& p : s.positions)
        if (sampled[o].sdf.distance({p.x, p.y, p.z}) < 0)
          throw Error(who + ": overlaps solid '" + specs_[o].name + "' at " + to_string(p));
    if (log_) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "solid '%s': %lld particles by '%s' (%s%.2f s), spacing %.4g m, sdf %dx%dx%d "
                    "(%s%.2f s)",
                    spec.name.c_str(), static_cast<long long>(s.count), spec.sampler_name.c_str(),
                    s.samples_from_cache ? "cached, " : "", s.sampling_seconds, s.spacing,
                    s.sdf.nodes(0), s.sdf.nodes(1), s.sdf.nodes(2),
                    s.sdf_from_cache ? "cached, " : "", s.sdf_seconds);
      log_(line);
    }
    set.solids.push_back({spec.name, int(b), s.count, s.volume, spec.density, s.spacing, spec.shape,
                          spec.motion, spec.velocity, spec.angular_velocity, spec.material});
  }

  // Fluid where a solid is goes: particles closer than half a fluid spacing to a solid.
  const double margin = 0.5 * sim.particle_spacing();
  if (ps.size() > 0 && !sampled.empty()) {
    const auto x = ps.download(columns::position);
    const auto phase = ps.download(columns::phase);
    std::vector<std::int32_t> remove(x.size(), 0);
    Index removed = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (phase[i] != phase::fluid) continue;
      for (const auto& s : sampled)
        if (s.sdf.distance({x[i].x, x[i].y, x[i].z}) < margin) {
          remove[i] = 1;
          ++removed;
          break;
        }
    }
    if (removed) {
      Buffer<std::int32_t> flags(sim.backend(), remove);
      ps.remove(flags.view());
      if (log_) log_(std::to_string(removed) + " fluid particles inside the solids removed");
    }
  }

  ps.add_field(sph::columns::mass, "kg", true, "particle mass (boundary: Akinci 2012 Psi)");
  for (std::size_t b = 0; b < sampled.size(); ++b)
    append_solid(ps, sampled[b], std::int32_t(b), specs_[b].velocity);
  sph::SolidSpacings spacings;
  for (const auto& s : set.solids) spacings.spacing.push_back(s.spacing);
  sim.share(spacings);
  sim.share(set);
}

}  // namespace solvo::solids
