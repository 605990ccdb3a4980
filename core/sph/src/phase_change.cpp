#include "solvo/sph/phase_change.hpp"

#include <algorithm>
#include <vector>

#include "solvo/error.hpp"
#include "solvo/phase.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"
#include "solvo/sph/settings.hpp"
#include "solvo/state.hpp"

namespace solvo::sph {

namespace {
std::int64_t solid_particles(const ParticleSet& ps) {
  const auto phase = ps.download(columns::phase);
  return std::count(phase.begin(), phase.end(), phase::solid);
}
}  // namespace

void PhaseChange::setup(Simulation& sim, Options options) {
  options_ = std::move(options);
  const auto* fluid = sim.shared<Settings>();
  if (!fluid)
    throw Error("phase change of '" + options_.energy +
                "': needs a fluid (fluid: {plugin: wcsph, ...}) for its kernel support and rest "
                "density");
  rule_ = {fluid->support_radius, fluid->rest_density, Real(options_.exposure),
           options_.exposure_support > 0};
  ParticleSet& ps = sim.particles();
  for (const std::string* c : {&options_.energy, &options_.threshold})
    if (!ps.has_field(*c))
      throw Error("phase change: the phenomenon must add its column '" + *c + "' first");
  ps.add_field<Real>(options_.changed_at, "s", true, options_.changed_doc);
  ps.add_field(columns::solid_fraction, "1", true,
               "phi_s: how much of a solid particle's kernel solids and walls fill");
  ps.add_field(columns::exposure_support, "m", false, "h_e of the exposure rule's kernel");
  ps.add_field(columns::exposure_volume, "m^3", false, "V_e of the exposure rule");
  ps.upload(options_.changed_at, std::vector<Real>(ps.size(), Real(-1)));
  solid_start_ = solid_particles(ps);
  // The boundary's marks (SolidsChanged): a detachment marks the solids whose Psi it changes.
  if (const auto* changed = sim.shared<SolidsChanged>();
      changed && !changed->marks.empty() && !ps.has_field(changed->marks)) {
    ps.add_field<Index>(changed->marks, "1", false,
                        "1: a detachment nearby changed this solid particle's Psi");
    ps.upload(changed->marks, std::vector<Index>(ps.size(), 0));
  }
  Detachments detachments = sim.shared<Detachments>() ? *sim.shared<Detachments>() : Detachments{};
  if (std::find(detachments.changed_at.begin(), detachments.changed_at.end(),
                options_.changed_at) == detachments.changed_at.end()) {
    detachments.energy.resize(detachments.changed_at.size());
    detachments.changed_at.push_back(options_.changed_at);
    detachments.energy.push_back(options_.energy);
  }
  sim.share(detachments);
  if (rule_.solid_support) {
    // h_e = exposure_support x the solid's own spacing (V / N)^(1/3), at most the fluid's h
    // (the neighbour grid's reach); `origin` is the solid's index + 1.
    const auto origin = ps.download(columns::origin);
    const auto phase = ps.download(columns::phase);
    const auto* solids = sim.shared<SolidSpacings>();
    std::vector<Real> support(origin.size(), 0);
    for (std::size_t i = 0; i < origin.size(); ++i) {
      const int k = origin[i] - 1;
      if (phase[i] != phase::solid || !solids || k < 0 || k >= int(solids->spacing.size()))
        continue;
      support[i] = Real(
          std::min(options_.exposure_support * solids->spacing[std::size_t(k)], double(rule_.h)));
    }
    ps.upload(columns::exposure_support, support);
    exposure_stale_.upload(sim.backend(), std::vector<Index>{1});
  }
}

double PhaseChange::remaining_solid_fraction(const Simulation& sim) const {
  if (solid_start_ == 0) return 0;
  return double(solid_particles(sim.particles())) / double(solid_start_);
}

void PhaseChange::save_state(const Simulation& sim, State& state) const {
  if (!rule_.solid_support) return;
  Index stale = 0;
  sim.backend().copy_to_host(&stale, exposure_stale_.data(), sizeof stale);
  state.put("exposure_stale", std::int32_t(stale));
}

void PhaseChange::restore_state(Simulation& sim, const State& state) {
  if (!rule_.solid_support) return;
  exposure_stale_.upload(sim.backend(),
                         std::vector<Index>{Index(state.get_one<std::int32_t>("exposure_stale"))});
}

PhaseChangeViews PhaseChange::views(ParticleSet& ps) const {
  return {ps.field(columns::position).data,
          ps.field(columns::phase).data,
          ps.field(columns::body).data,
          ps.field(columns::mass).data,
          ps.field(columns::solid_mass).data,
          ps.field<Real>(options_.energy).data,
          ps.field<Real>(options_.threshold).data,
          ps.field<Real>(options_.changed_at).data,
          ps.field(columns::solid_fraction).data,
          ps.field(columns::exposure_support).data,
          ps.field(columns::exposure_volume).data,
          ps.size()};
}

void PhaseChange::detach(Simulation& sim) {
  const PhaseChangeViews v = views(sim.particles());
  SOLVO_RUN_KERNEL(sim.backend(), phase_change_exposure_volumes, sim.grid().view(), v, rule_,
                   stale());
  SOLVO_RUN_KERNEL(sim.backend(), phase_change_exposure, sim.grid().view(), v, rule_, false);
  ChangedSolids changed;
  if (const auto* s = sim.shared<SolidsChanged>()) {
    changed.flag = s->flag;
    if (!s->marks.empty() && sim.particles().has_field(s->marks)) {
      changed.marks = sim.particles().field<Index>(s->marks).data;
      changed.radius2 = s->radius * s->radius;
    }
  }
  SOLVO_RUN_KERNEL(sim.backend(), phase_change_detach, sim.grid().view(), v, rule_, sim.time(),
                   changed, stale());
}

void PhaseChange::update_solid_fraction(Simulation& sim) {
  const PhaseChangeViews v = views(sim.particles());
  SOLVO_RUN_KERNEL(sim.backend(), phase_change_exposure_volumes, sim.grid().view(), v, rule_,
                   stale());
  SOLVO_RUN_KERNEL(sim.backend(), phase_change_exposure, sim.grid().view(), v, rule_, true);
}

}  // namespace solvo::sph
