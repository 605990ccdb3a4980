#pragma once
// The one phase-change path (solid -> fluid) that every phenomenon calls: dissolution,
// erosion and melting differ only in the energy a solid particle gathers and its threshold.
//
// A phenomenon owns a PhaseChange. In setup() it adds its energy and threshold columns and
// calls PhaseChange::setup() with their names; each step, after adding to the energy, it
// calls detach(), which
//   1. with the exposure rule, computes phi_s for the particles past their threshold,
//   2. turns the exposed ones into fluid with their mass m_s (the density ratio rho_s / rho0
//      sets the volume change, paper section 6.2) and records the time,
//   3. raises sph::SolidsChanged, on which the boundary recomputes the solids' volumes Psi
//      and the rigid-body plugin regrows its bodies (region growing) and their mass
//      properties.
// The kernels are in solvo/sph/phase_change_kernels.hpp.
#include <string>
#include <vector>

#include "solvo/buffer.hpp"
#include "solvo/sph/phase_change_kernels.hpp"
#include "solvo/state.hpp"
#include "solvo/view.hpp"

namespace solvo {
class ParticleSet;
class Simulation;
}  // namespace solvo

namespace solvo::sph {

/// A flag in device memory, published by the boundary plugin: a plugin that changes which
/// particles are solid or which body they belong to (a phase change, region growing) sets
/// *flag = all, on the device or from the host; the boundary plugin then recomputes the
/// solids' volumes Psi in its next neighbours stage and clears it. Bodies are rigid, so
/// nothing else changes a solid particle's Psi, and unchanged solids cost no neighbour pass.
///
/// Where the boundary names a `marks` column (Psi from the solid's own particles, which a
/// detachment changes only within `radius` of it), PhaseChange::setup() adds that column and
/// a detachment marks the particles within `radius` of the detached one (marks[k] = 1) and
/// sets *flag = marked unless it is already set: then only the marked solids' Psi is
/// recomputed, a neighbour pass over a few particles instead of every solid's. Writers that
/// do not mark (region growing, a deposition) set *flag = all, which wins over `marked`.
struct SolidsChanged {
  static constexpr Index all = ChangedSolids::all;        ///< every solid's Psi is due
  static constexpr Index marked = ChangedSolids::marked;  ///< only the marked solids' Psi
  Index* flag = nullptr;
  std::string marks;  ///< the column of marks (Index), or empty: no marks
  Real radius = 0;    ///< Psi's support: a detachment changes the Psi of solids within it
};

/// Published by the solids plugin: each solid's sampling spacing (V / N)^(1/3), by the
/// `origin` column's value - 1, for rules on the solid's own scale.
struct SolidSpacings {
  std::vector<double> spacing;
};

/// Published by every PhaseChange in its setup() (each adds its column): the columns in which
/// the phase changes of the scene record when a particle changed phase (-1 before). A plugin
/// fed by detachments (bubbles) reads them after set-up and so meets every phenomenon's
/// (dissolution, erosion, melting), in any scene order: a particle of phase fluid with a time
/// >= 0 in any of them has detached.
struct Detachments {
  std::vector<std::string> changed_at;
  /// The energy column E_s of each of them (same order; may be shorter where a phase change
  /// names none): a plugin that turns a detached particle back into solid (sediment's
  /// deposition) resets it, so that the particle gathers its energy anew.
  std::vector<std::string> energy;
};

class PhaseChange {
 public:
  struct Options {
    std::string energy;      ///< column of E_s (Real), added by the phenomenon
    std::string threshold;   ///< column of E0 (Real), added by the phenomenon
    std::string changed_at;  ///< column of the time of the change (Real, -1 before), added here
    std::string changed_doc = "time a particle changed phase; -1: never";
    /// The exposure rule: detach only where phi_s <= exposure; above 1.5 nothing is buried so
    /// deep, so a larger value turns the rule off.
    double exposure = 0.9;
    /// phi_s's kernel in units of each solid's sampling spacing (V / N)^(1/3); 0: the fluid's h.
    double exposure_support = 0;
  };

  /// Adds the columns (changed_at, solid_fraction, exposure_support, exposure_volume) and
  /// reads the fluid's h and rho0 (sph::Settings) and the solids (geometry::SolidSet through
  /// `solid_spacing`, each solid particle's sampling spacing by `origin`). Call in setup(),
  /// after the phenomenon added its energy and threshold columns.
  void setup(Simulation& sim, Options options);
  /// Steps 1-3 above; call once per step after the energy was updated.
  void detach(Simulation& sim);
  /// phi_s of every solid particle (the exported `solid_fraction` column); for outputs.
  void update_solid_fraction(Simulation& sim);

  /// The solid particles left, as a fraction of those at setup() (a batch study's measure).
  double remaining_solid_fraction(const Simulation& sim) const;

  /// For checkpoints: whether the exposure volumes are due for recomputation.
  void save_state(const Simulation& sim, State& state) const;
  void restore_state(Simulation& sim, const State& state);

  const PhaseChangeRule& rule() const { return rule_; }
  PhaseChangeViews views(ParticleSet& ps) const;

 private:
  /// Set when particles detach, so that the exposure volumes are recomputed (solid support).
  Index* stale() { return rule_.solid_support ? exposure_stale_.data() : nullptr; }
  Options options_;
  PhaseChangeRule rule_{};
  Buffer<Index> exposure_stale_;
  std::int64_t solid_start_ = 0;  ///< solid particles at setup()
};

/// A phase-change phenomenon's checkpoint (dissolution, melting): its log under "log/" (a
/// Log with save(State&) and restore(const State&)) and the phase change's own state under
/// "phase_change/".
template <class Log>
void save_phenomenon_state(const Simulation& sim, const PhaseChange& change, const Log& log,
                           State& state) {
  State own_log, own_change;
  log.save(own_log);
  change.save_state(sim, own_change);
  state.graft("log", own_log);
  state.graft("phase_change", own_change);
}
template <class Log>
void restore_phenomenon_state(Simulation& sim, PhaseChange& change, Log& log, const State& state) {
  log.restore(state.subtree("log"));
  change.restore_state(sim, state.subtree("phase_change"));
}

}  // namespace solvo::sph
