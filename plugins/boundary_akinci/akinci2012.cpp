// akinci2012: a box container sampled with boundary particles (Akinci et al. 2012,
// "Versatile rigid-fluid coupling for incompressible SPH"). Each boundary particle carries
// Psi_b = rho0 V_b with V_b = 1 / sum_k W_bk over boundary neighbours (eq. 4-5), stored in
// its `mass` column, so that fluid sums treat walls of any sampling density correctly; the
// fluid solver adds the boundary pressure (eq. 10) and friction (eq. 11) terms. The force the
// fluid exerts on each boundary particle is stored in `boundary_force` at output times.
// Solid particles (a scene's `solids:`) are boundaries too: their Psi is computed per body
// from the body's own particles, every step, as dissolution thins them.
//
// Walls: `layers` layers of particles outside [box_min, box_max] at the fluid's spacing,
// offset by half a spacing like the fluid's lattice; the top is open by default, with room
// above it (one box height) before particles count as having left the domain.
#include <sstream>
#include <vector>

#include "akinci_kernels.hpp"
#include "solvo/buffer.hpp"
#include "solvo/geometry/solid_set.hpp"
#include "solvo/phase.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"
#include "solvo/sph/lattice.hpp"
#include "solvo/sph/phase_change.hpp"
#include "solvo/sph/rigid_contracts.hpp"
#include "solvo/state.hpp"

namespace solvo::akinci {

/// The column of marks for the solids whose Psi a detachment changed (sph::SolidsChanged;
/// added by the phase change where a scene has one).
constexpr const char* kPsiDue = "psi_due";

class Akinci2012 final : public Plugin {
 public:
  static constexpr const char* doc =
      "box container of boundary particles with Akinci 2012 volumes and reaction forces";

  static void declare(Schema& s) {
    s.vec3("box_min", std::nullopt, "m", "inner lower corner of the container");
    s.vec3("box_max", std::nullopt, "m", "inner upper corner of the container");
    s.integer("layers", 2, "layers of boundary particles in each wall").range(1, 8);
    s.real("spacing", 0.0, "m", "boundary particle spacing; 0: the fluid's").at_least(0);
    s.real("friction", 0.0, "1", "Akinci 2012 friction coefficient sigma; 0: free slip")
        .range(0, 10);
    s.boolean("open_top", true, "leave the container open at the top (no lid)");
    s.string("periodic", "",
             "axes along which the box repeats instead of having walls, any of x, y, z (e.g. "
             "'x' or 'xz': a channel whose water leaves at box_max and comes back at box_min); "
             "each a whole number of spacings and at least 2 h long; empty: a closed box");
    s.boolean("contain", true,
              "put fluid that crosses a wall face back on it (Mueller 2003, sec. 5.1): a safety "
              "net for splashes whose density is too low for the wall pressure to hold them");
    s.choice("volume", {"lattice", "sampled"}, "lattice",
             "boundary volume V_b: lattice, that of the wall lattice (walls at least h thick: "
             "fluid at a wall sees a full neighbourhood); sampled, Akinci 2012 eq. 4 from the "
             "boundary neighbours (for thin or irregular sampling)");
    s.choice("solid_volume", {"sampled", "particle"}, "sampled",
             "volume V_b of solid particles: sampled, Akinci 2012 eq. 4 over the body's own "
             "particles (the paper's; its outer layer's sums lack the outside, so their volumes "
             "come out too large); particle, the solid's V / N, as for the volume mass (no "
             "recomputation when particles dissolve)");
  }

  explicit Akinci2012(const Parameters& p)
      : lo_(p.vec3("box_min")),
        hi_(p.vec3("box_max")),
        layers_(int(p.integer("layers"))),
        spacing_(p.real("spacing")),
        friction_(Real(p.real("friction"))),
        open_top_(p.boolean("open_top")),
        contain_(p.boolean("contain")),
        lattice_volume_(p.string("volume") == "lattice"),
        particle_solid_volume_(p.string("solid_volume") == "particle") {
    for (int a = 0; a < 3; ++a)
      if (!(at(lo_, a) < at(hi_, a)))
        throw Error("akinci2012: box_min must lie below box_max on every axis (" +
                    p.location("box_min") + ")");
    for (const char c : p.string("periodic")) {
      if (c != 'x' && c != 'y' && c != 'z')
        throw Error("akinci2012: periodic takes the axes x, y and z, e.g. 'xz', not '" +
                    p.string("periodic") + "' (" + p.location("periodic") + ")");
      periodic_[std::size_t(c - 'x')] = true;
    }
    periodic_location_ = p.location("periodic");
    if (periodic_[1] && !open_top_)
      throw Error("akinci2012: a lid (open_top: false) is a wall across the periodic axis y (" +
                  p.location("open_top") + ")");
  }

  void setup(Simulation& sim) override {
    const double d = spacing_ > 0 ? spacing_ : sim.particle_spacing();
    if (!(d > 0))
      throw Error("akinci2012: no spacing given and no fluid plugin set one (give 'spacing')");
    const sph::Settings* sph = sim.shared<sph::Settings>();
    if (!sph)
      throw Error("akinci2012: needs a fluid plugin (fluid: {plugin: wcsph, ...}) before it");
    settings_ = *sph;
    if (lattice_volume_ && layers_ * d < double(settings_.support_radius) * (1 - 1e-6))
      throw Error("akinci2012: volume 'lattice' needs walls at least h thick: " +
                  std::to_string(layers_) + " layers of " + std::to_string(d) +
                  " m < h = " + std::to_string(settings_.support_radius) +
                  " m; use more layers or volume: sampled");
    check_periodic(d);
    ParticleSet& ps = sim.particles();
    ps.add_field(sph::columns::boundary_force, "N", true,
                 "force of the fluid on a boundary particle");
    check_fluid_inside(ps);
    const std::vector<Vec3> walls = sample_walls(d);
    const Index first = ps.append(Index(walls.size()));
    ps.upload(columns::position, walls, first);
    ps.upload(columns::phase, std::vector<std::int32_t>(walls.size(), phase::boundary), first);
    ps.upload(sph::columns::boundary_viscosity, std::vector<Real>(walls.size(), friction_), first);
    if (lattice_volume_) {
      // Psi_b = rho0 V_b with V_b the lattice volume 1 / sum W: Akinci's eq. 4 for a wall
      // that continues beyond its outer layer, which is what the fluid sees.
      // Walls below the fluid's initial surface start at its hydrostatic density, so that
      // fluid at rest next to them sees the neighbourhood it would see inside the fluid.
      const double volume =
          1.0 / sph::lattice_sum(settings_.kernel, d, double(settings_.support_radius));
      const sph::HydrostaticState* hydro = sim.shared<sph::HydrostaticState>();
      std::vector<Real> psi(walls.size());
      for (std::size_t i = 0; i < walls.size(); ++i)
        psi[i] = Real(volume * (hydro ? hydro->density(walls[i]) : double(settings_.rest_density)));
      ps.upload(sph::columns::mass, psi, first);
      psi_ready_ = true;
    }
    const Real t = Real(layers_ * d);
    Vec3 dom_lo = lo_ - Vec3{t, t, t}, dom_hi = hi_ + Vec3{t, t, t};
    if (open_top_) dom_hi.y = hi_.y + (hi_.y - lo_.y);
    for (int a = 0; a < 3; ++a)
      if (periodic_[std::size_t(a)]) at(dom_lo, a) = at(lo_, a), at(dom_hi, a) = at(hi_, a);
    sim.set_domain(dom_lo, dom_hi, "akinci2012", periodic_);
    sim.request_neighbours(settings_.support_radius);

    // Static walls: Psi once the first grid exists (before the initial output).
    sim.schedule(Stage::neighbours, "akinci2012",
                 [this](Simulation& s) {
                   if (psi_ready_) return;
                   SOLVO_RUN_KERNEL(s.backend(), akinci_psi, s.grid().view(), views(s),
                                    settings_.rest_density, settings_.support_radius,
                                    settings_.kernel, phase::boundary, nullptr, nullptr);
                   psi_ready_ = true;
                 },
                 {{"position", "phase"}, {"mass"}});
    // Solids are boundaries too, each body with its own Psi (eq. 4 over its own particles),
    // recomputed when dissolution or a split changed them (sph::SolidsChanged): after a
    // detachment only for the solids within h of it, which the phase change marks.
    solids_changed_.upload(sim.backend(), std::vector<Index>{sph::SolidsChanged::all});
    sim.share(sph::SolidsChanged{solids_changed_.data(),
                                 particle_solid_volume_ ? "" : std::string(kPsiDue),
                                 settings_.support_radius});
    sim.schedule(Stage::neighbours, "akinci2012 solids",
                 [this](Simulation& s) {
                   const auto* solids = s.shared<geometry::SolidSet>();
                   if (!solids) return;
                   if (particle_solid_volume_) {
                     if (!solid_volumes_set_) set_solid_volumes(s, *solids);
                     return;
                   }
                   ParticleSet& set = s.particles();
                   Index* marks = set.has_field(kPsiDue) ? set.field<Index>(kPsiDue).data : nullptr;
                   SOLVO_RUN_KERNEL(s.backend(), akinci_psi, s.grid().view(), views(s),
                                    settings_.rest_density, settings_.support_radius,
                                    settings_.kernel, phase::solid, solids_changed_.data(), marks);
                 },
                 {{"position", "phase", "body"}, {"mass", kPsiDue}});
    // Akinci's wall pressure is the fluid particle's own, clamped at zero: a thin splash
    // (under-dense, no pressure) meets no resistance and would pass the walls. The
    // container's faces hold it, after the fluid has moved (scene order: fluid first).
    if (contain_)
      sim.schedule(Stage::integrate, "akinci2012 contain",
                   [this](Simulation& s) {
                     ParticleSet& set = s.particles();
                     SOLVO_RUN_KERNEL(s.backend(), akinci_contain, set.field(columns::position),
                                      set.field(columns::velocity),
                                      View<const std::int32_t>(set.field(columns::phase)), lo_, hi_,
                                      open_top_, periodic_mask());
                   },
                   {{"phase"}, {"position", "velocity"}});
    // The container is static: nothing moves it, so its reaction forces are only computed
    // for the output (wall loads in ParaView), saving a neighbour pass per step; rigid
    // bodies compute theirs every step.
    sim.schedule(
        Stage::output, "akinci2012", [this](Simulation& s) { reaction(s, false); },
        {{"position", "velocity", "phase", "mass", "density", "pressure"}, {"boundary_force"}});
    // Moving solids need the fluid's force on them every step (two-way coupling).
    sim.schedule(
        Stage::forces, "akinci2012 reaction",
        [this](Simulation& s) {
          if (s.shared<sph::ReactionForcesWanted>()) reaction(s, true);
        },
        {{"position", "velocity", "phase", "mass", "density", "pressure"}, {"boundary_force"}});
    sim.share(sph::ContainerBox{lo_, hi_, open_top_, periodic_mask()});
  }

  /// Psi of the walls is computed once (a restart has it in the mass column),
  /// and the solids' Psi is due again only when sph::SolidsChanged was raised.
  void save_state(const Simulation& sim, State& state) const override {
    state.put("psi_ready", std::int32_t(psi_ready_));
    state.put("solid_volumes_set", std::int32_t(solid_volumes_set_));
    Index changed = 0;
    sim.backend().copy_to_host(&changed, solids_changed_.data(), sizeof changed);
    state.put("solids_changed", std::int32_t(changed));
  }
  void restore_state(Simulation& sim, const State& state) override {
    psi_ready_ = state.get_one<std::int32_t>("psi_ready") != 0;
    solid_volumes_set_ = state.get_one<std::int32_t>("solid_volumes_set") != 0;
    solids_changed_.upload(
        sim.backend(), std::vector<Index>{Index(state.get_one<std::int32_t>("solids_changed"))});
  }

 private:
  int periodic_mask() const {
    return (periodic_[0] ? 1 : 0) | (periodic_[1] ? 2 : 0) | (periodic_[2] ? 4 : 0);
  }

  /// A periodic axis must hold whole spacings (the lattices of the fluid and the walls then
  /// continue across it without a gap or an overlap) and two support radii.
  void check_periodic(double d) const {
    for (int a = 0; a < 3; ++a) {
      if (!periodic_[std::size_t(a)]) continue;
      const double length = double(at(hi_, a)) - double(at(lo_, a));
      const double cells = length / d;
      std::ostringstream m;
      m << "akinci2012: the periodic axis "
        << "xyz"[a] << " (" << periodic_location_ << ") is " << length << " m long, ";
      if (length < 2 * double(settings_.support_radius)) {
        m << "shorter than two support radii (2 h = " << 2 * double(settings_.support_radius)
          << " m)";
        throw Error(m.str());
      }
      if (std::abs(cells - std::round(cells)) > 1e-4) {
        m << "not a whole number of spacings (" << d << " m): " << cells;
        throw Error(m.str());
      }
    }
  }

  std::vector<Vec3> sample_walls(double d) const {
    std::vector<Vec3> out;
    int n[3];
    for (int a = 0; a < 3; ++a)
      n[a] = sph::lattice_cells(double(at(hi_, a)) - double(at(lo_, a)), d);
    // No walls across a periodic axis: its lattice runs over the period only.
    const int L = layers_;
    const int Lx = periodic_[0] ? 0 : L, Ly = periodic_[1] ? 0 : L, Lz = periodic_[2] ? 0 : L;
    for (int k = -Lz; k < n[2] + Lz; ++k)
      for (int j = -Ly; j < n[1] + (open_top_ ? 0 : Ly); ++j)
        for (int i = -Lx; i < n[0] + Lx; ++i) {
          const bool inside = i >= 0 && i < n[0] && j >= 0 && j < n[1] && k >= 0 && k < n[2];
          if (inside) continue;
          out.push_back(lo_ + Vec3{Real((i + 0.5) * d), Real((j + 0.5) * d), Real((k + 0.5) * d)});
        }
    return out;
  }

  void check_fluid_inside(const ParticleSet& ps) const {
    const auto x = ps.download(columns::position);
    const auto phase = ps.download(columns::phase);
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (phase[i] != phase::fluid) continue;
      for (int a = 0; a < 3; ++a)
        if (at(x[i], a) < at(lo_, a) || at(x[i], a) > at(hi_, a)) {
          std::ostringstream m;
          m << "akinci2012: fluid particle at [" << x[i].x << ", " << x[i].y << ", " << x[i].z
            << "] lies outside the container box_min .. box_max: the fluid block must lie "
               "inside it (it would overlap the walls)";
          throw Error(m.str());
        }
    }
  }

  /// boundary_force on walls and solids, or on solids only (each step, for moving bodies:
  /// the walls' are read only at output times). The reaction is the opposite of the fluid's
  /// wall force, with the same wall pressure.
  void reaction(Simulation& s, bool solids_only) const {
    SOLVO_RUN_KERNEL(s.backend(), akinci_reaction, s.grid().view(), views(s),
                     settings_.support_radius, settings_.kernel, settings_.wall_pressure,
                     solids_only);
  }

  /// Psi_b = rho0 V / N of the scene solid each solid particle was sampled in (`origin`), once:
  /// the volumes travel with their particles, and a particle that dissolves takes its fluid
  /// mass from the dissolution plugin.
  void set_solid_volumes(Simulation& s, const geometry::SolidSet& solids) {
    ParticleSet& ps = s.particles();
    const auto phase = ps.download(columns::phase);
    const auto origin = ps.download(sph::columns::origin);
    auto mass = ps.download(sph::columns::mass);
    for (std::size_t i = 0; i < phase.size(); ++i) {
      if (phase[i] != phase::solid) continue;
      const int k = origin[i] - 1;
      if (k < 0 || k >= int(solids.solids.size()) || solids.solids[std::size_t(k)].count <= 0)
        throw Error("akinci2012: solid particle " + std::to_string(i) +
                    " has no scene solid (origin " + std::to_string(origin[i]) + ")");
      const geometry::SolidInfo& info = solids.solids[std::size_t(k)];
      mass[i] = Real(double(settings_.rest_density) * info.volume / double(info.count));
    }
    ps.upload(sph::columns::mass, mass);
    solid_volumes_set_ = true;
  }

  BoundaryViews views(Simulation& s) const {
    ParticleSet& ps = s.particles();
    Real* mass = ps.field(sph::columns::mass).data;
    return BoundaryViews{ps.field(columns::position).data,
                         ps.field(columns::phase).data,
                         ps.field(columns::body).data,
                         mass,
                         mass,
                         ps.field(sph::columns::density).data,
                         ps.field(sph::columns::pressure).data,
                         ps.field(sph::columns::boundary_force).data,
                         ps.size()};
  }

  Vec3 lo_, hi_;
  int layers_;
  double spacing_;
  Real friction_;
  bool open_top_;
  bool contain_;
  bool lattice_volume_;
  std::array<bool, 3> periodic_{false, false, false};
  std::string periodic_location_;
  bool particle_solid_volume_;
  bool solid_volumes_set_ = false;
  sph::Settings settings_{};
  bool psi_ready_ = false;
  Buffer<Index> solids_changed_;  ///< sph::SolidsChanged
};

}  // namespace solvo::akinci

SOLVO_REGISTER_PLUGIN(boundary, akinci2012, solvo::akinci::Akinci2012)
