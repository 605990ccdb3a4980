// bubbles: gas bubbles where solids detach (paper section 8.1, Fig. 14: antacid pills), moved by
// the fluid, their buoyant rise and basic Brownian motion (Kim et al. 2010).
//
// Bubbles are particles of phase `bubble` in the particle set, with columns radius and age
// (and the core velocity). They take part in no SPH sum of the fluid, walls or solids (those
// passes skip phase bubble) and carry no mass.
//
// Spawning. Every particle that a phase change detached (solid -> fluid, sph::PhaseChange:
// dissolution today, erosion and melting by the same path; sph::Detachments lists their
// changed_at columns) gives N ~ Poisson(mean_count) bubbles, uniform in the ball of the
// fluid's support radius h around it, with its velocity and a radius from the scene's law.
// Motion, each step, for a bubble at x with radius r:
//   v_f = sum_j (m_j / rho_j) v_j W(x - x_j, h) / S,  S = sum_j (m_j / rho_j) W(x - x_j, h)
//         over the fluid neighbours j (Shepard-normalised SPH interpolation, poly6 kernel),
//   v   = v_f + v_t(r) up,   x += v dt + sqrt(2 D dt) xi,  xi ~ N(0, 1) per axis,
// with the terminal rise v_t from a drag law: stokes, v_t = 2/9 (rho_l - rho_g) g r^2 / mu
// (a rigid sphere), hadamard, v_t = 1/3 (rho_l - rho_g) g r^2 / mu (Hadamard-Rybczynski, a
// clean bubble), constant, v_t = rise_velocity, or none. Removal: where S < surface_shepard
// (S is about 1 inside the fluid, 1/2 at a flat free surface, 0 above it) or outside the
// domain. The random numbers are Philox4x32-10 streams (bubbles_kernels.hpp) keyed by seed
// with counter (particle id, step, purpose, draw): the same bubbles for any thread count and
// backend. With `interpolation: nodes` the sums are taken at the nodes of a lattice of
// spacing h / 2 over the domain and interpolated trilinearly to the bubbles (for many more
// bubbles than nodes: the benchmark's million in 100 000 fluid particles). With `two_way`
// each bubble's buoyancy F_b = (rho_l - rho_g) 4/3 pi r^3 g up is spread over the fluid around
// it, v_j += dt / rho_j sum_b F_b W_jb / S_f(b), before the bubbles move.
//
// Bubbles change the number of particles, so this runs at the start of each step before the
// neighbour grid is rebuilt (Simulation::schedule_resize): move, flag and remove the bubbles,
// then spawn those of the particles that detached in the step before. The sums over the fluid
// use a copy of the fluid particles (position, velocity, m / rho) in a set and grid of the
// bubbles' own, so that a million bubbles in the fluid's cells cost their loops nothing.
#include <algorithm>
#include <cmath>
#include <memory>

#include "bubbles_kernels.hpp"
#include "solvo/buffer.hpp"
#include "solvo/columns.hpp"
#include "solvo/host_snapshot.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/phase.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"
#include "solvo/sph/phase_change.hpp"
#include "solvo/sph/settings.hpp"

namespace solvo::bubbles {

class Bubbles final : public Plugin {
 public:
  static constexpr const char* doc =
      "gas bubbles born where solids detach, carried by the fluid, rising and in Brownian motion";
  static void declare(Schema& s) {
    s.integer("seed", 1, "key of the random streams: the same seed gives the same bubbles")
        .range(0, 4294967295LL);
    s.real("mean_count", 1.0, "1",
           "mean number of bubbles per detached particle (each draws a Poisson count)")
        .range(0, 50);
    s.choice("radius_distribution", {"constant", "uniform", "lognormal"}, "constant",
             "bubble radii: constant (radius), uniform in [radius_min, radius_max], or lognormal "
             "with median radius and radius_spread the standard deviation of ln r");
    s.real("radius", 1e-4, "m", "bubble radius (constant) or median radius (lognormal)").positive();
    s.real("radius_min", 0.0, "m", "smallest radius of the uniform law").at_least(0);
    s.real("radius_max", 0.0, "m", "largest radius of the uniform law").at_least(0);
    s.real("radius_spread", 0.3, "1", "standard deviation of ln r of the lognormal law")
        .at_least(0);
    s.real("diffusion", 1e-7, "m^2/s",
           "D of the Brownian displacement sqrt(2 D dt) xi per axis (0: none)")
        .at_least(0);
    s.choice("drag_law", {"stokes", "hadamard", "constant", "none"}, "stokes",
             "terminal rise speed: stokes 2/9 (rho_l - rho_g) g r^2 / mu (rigid sphere, Re < 1), "
             "hadamard 1/3 (rho_l - rho_g) g r^2 / mu (clean bubble), constant rise_velocity, "
             "none");
    s.real("rise_velocity", 0.0, "m/s", "rise speed of drag_law: constant").at_least(0);
    s.real("liquid_viscosity", 1e-3, "Pa s", "dynamic viscosity mu of the drag laws").positive();
    s.real("gas_density", 1.2, "kg/m^3", "rho_g of the drag laws (rho_l: the fluid's rest density)")
        .at_least(0);
    s.choice("interpolation", {"sph", "nodes"}, "sph",
             "the fluid's velocity at a bubble: sph, the Shepard-normalised sum over its "
             "neighbours; nodes, the same sums at the nodes of a lattice of spacing h / 2 over "
             "the domain, trilinear between them (cheaper with many more bubbles than nodes)");
    s.boolean("two_way", false,
              "add each bubble's buoyancy (rho_l - rho_g) V g to the fluid around it (spread with "
              "the SPH weights of its fluid neighbours): dispersed bubbles lift the fluid");
    s.real("surface_shepard", 0.5, "1",
           "a bubble is removed where the Shepard sum S = sum_j (m_j / rho_j) W_j of the fluid "
           "around it is below this (about 1 inside, 1/2 at a flat free surface, 0 above)")
        .range(0.01, 1);
  }

  explicit Bubbles(const Parameters& p)
      : seed_(std::uint64_t(p.integer("seed"))),
        mean_(p.real("mean_count")),
        radius_law_(p.string("radius_distribution")),
        radius_(p.real("radius")),
        radius_min_(p.real("radius_min")),
        radius_max_(p.real("radius_max")),
        spread_(p.real("radius_spread")),
        diffusion_(p.real("diffusion")),
        drag_law_(p.string("drag_law")),
        rise_velocity_(p.real("rise_velocity")),
        mu_(p.real("liquid_viscosity")),
        gas_density_(p.real("gas_density")),
        surface_(p.real("surface_shepard")),
        nodes_mode_(p.string("interpolation") == "nodes"),
        two_way_(p.boolean("two_way")),
        location_(p.location("mean_count")) {
    if (radius_law_ == "uniform" && !(radius_min_ > 0 && radius_min_ <= radius_max_))
      throw Error("bubbles: radius_distribution uniform needs 0 < radius_min <= radius_max (" +
                  p.location("radius_min") + ")");
    if (drag_law_ == "constant" && !(rise_velocity_ > 0))
      throw Error("bubbles: drag_law constant needs a rise_velocity above 0 (" +
                  p.location("rise_velocity") + ")");
  }

  void setup(Simulation& sim) override {
    const auto* fluid = sim.shared<sph::Settings>();
    if (!fluid) throw Error("bubbles: needs a fluid (fluid: {plugin: wcsph, ...}) to move in");
    h_ = fluid->support_radius;
    rest_density_ = fluid->rest_density;
    // g: the fluid's gravity, which wcsph publishes in sph::Settings (wall_pressure.gravity, set
    // whatever the wall model). HydrostaticState's gravity is that of the initial state only: 0
    // unless the fluid starts hydrostatic (its default is not), which left the drag laws' rise
    // and the two-way buoyancy at 0. A fluid that publishes no gravity there: the hydrostatic
    // state's, as before.
    const Vec3 g = fluid->wall_pressure.gravity;
    if (norm2(g) > Real(0)) {
      gravity_ = double(norm(g));
      up_ = Real(-1.0 / gravity_) * g;
    } else if (const auto* hydro = sim.shared<sph::HydrostaticState>()) {
      up_ = hydro->up;
      gravity_ = hydro->gravity;
    }
    ParticleSet& ps = sim.particles();
    // Written in the bubbles' block only (OutputBlocks), not with every particle.
    ps.add_field<Real>("radius", "m", false, "bubble radius");
    ps.add_field<Real>("age", "s", false, "time since the bubble was born");
    ps.add_field<std::int32_t>("bubble_seen", "1", false,
                               "1: a detached particle that already fed bubbles, or a bubble");
    OutputBlocks blocks = sim.shared<OutputBlocks>() ? *sim.shared<OutputBlocks>() : OutputBlocks{};
    blocks.blocks.push_back(
        {"bubbles", phase::bubble, {"id", "phase", "velocity", "radius", "age"}});
    sim.share(blocks);
    sim.request_neighbours(h_);
    sim.schedule_resize(
        "bubbles", [this](Simulation& s) { step(s); },
        {{"position", "velocity", "phase", "id", "mass", "density", "radius", "changed_at"},
         {"position", "velocity", "radius", "age", "bubble_seen", "particles (adds, removes)"}});
  }

  void finish(Simulation&) override {
    if (born_ > 0 || removed_ > 0)
      std::cout << "bubbles: " << born_ << " born, " << removed_ << " removed\n";
  }

  /// Random streams are counters (id, step, draw): the step is their state. Kept here:
  /// whether the first step is behind us, and the counts for the summary.
  void save_state(const Simulation&, State& state) const override {
    state.put("started", std::int32_t(started_));
    state.put("born", born_);
    state.put("removed", removed_);
  }
  void measure(const Simulation&, std::map<std::string, double>& out) const override {
    out["born"] = double(born_);
    out["removed"] = double(removed_);
  }
  void restore_state(Simulation&, const State& state) override {
    started_ = state.get_one<std::int32_t>("started") != 0;
    born_ = state.get_one<std::int64_t>("born");
    removed_ = state.get_one<std::int64_t>("removed");
  }

 private:
  Views views(ParticleSet& ps) const {
    return {ps.field(columns::position).data,
            ps.field(columns::velocity).data,
            ps.field(columns::phase).data,
            ps.field(columns::id).data,
            ps.field<Real>("radius").data,
            ps.field<Real>("age").data,
            ps.field<std::int32_t>("bubble_seen").data,
            ps.field(sph::columns::mass).data,
            ps.field(sph::columns::density).data,
            ps.size()};
  }
  Stream stream() const { return {std::uint32_t(seed_ & 0xffffffffu), std::uint32_t(seed_ >> 32)}; }
  Birth birth() const {
    const RadiusLaw law = radius_law_ == "uniform"     ? RadiusLaw::uniform
                          : radius_law_ == "lognormal" ? RadiusLaw::lognormal
                                                       : RadiusLaw::constant;
    return {h_,
            Real(mean_),
            law,
            Real(radius_),
            Real(radius_min_),
            Real(radius_max_),
            Real(spread_),
            std::exp(-mean_),
            stream()};
  }
  Motion motion(const Simulation& sim) const {
    RiseLaw law = RiseLaw::none;
    double factor = 0;  // v_t = factor r^2
    const double buoyancy = (double(rest_density_) - gas_density_) * gravity_ / mu_;
    if (drag_law_ == "stokes") {
      law = RiseLaw::stokes;
      factor = 2.0 / 9.0 * buoyancy;
    } else if (drag_law_ == "hadamard") {
      law = RiseLaw::hadamard;
      factor = 1.0 / 3.0 * buoyancy;
    } else if (drag_law_ == "constant") {
      law = RiseLaw::constant;
    }
    return {h_,
            law,
            Real(rise_velocity_),
            Real(factor),
            up_,
            Real(diffusion_),
            Real(surface_),
            sim.domain_min(),
            sim.domain_max(),
            stream()};
  }

  void step(Simulation& sim) {
    if (!checked_) {  // after every plugin's setup: which phase changes feed us
      checked_ = true;
      if (const auto* d = sim.shared<sph::Detachments>()) detached_columns_ = d->changed_at;
      if (detached_columns_.empty())
        sim.warn(location_ +
                 ": bubbles: no phenomenon of the scene detaches particles (dissolution, ...): "
                 "no bubble will be born");
      if (detached_columns_.size() > 4)
        throw Error("bubbles: more than 4 phase changes detach particles; bubbles read 4");
    }
    ParticleSet& ps = sim.particles();
    const auto step = std::uint32_t(std::uint64_t(sim.step()) & 0xffffffffu);
    // The grid of the step before (none before the first build, in initialise()); nothing to
    // gather while there is no bubble.
    if (started_ && sim.neighbour_grid() &&
        SOLVO_RUN_KERNEL(sim.backend(), bubbles_present, views(ps)) > 0) {
      const Index n = ps.size();
      const FluidViews fluid = gather_fluid(sim);
      if (two_way_) push_fluid(sim, fluid);
      const Nodes nodes = node_values(sim, fluid);
      remove_.resize(sim.backend(), n);
      const Index flagged =
          SOLVO_RUN_KERNEL(sim.backend(), bubbles_move, fluid_grid_->view(), fluid, nodes,
                           views(ps), motion(sim), step, Real(sim.dt()), remove_.data());
      if (flagged > 0) {
        const Index removed = ps.remove(View<const std::int32_t>{remove_.data(), n});
        removed_ += removed;
      }
    }
    started_ = true;
    if (detached_columns_.empty() || mean_ <= 0) return;
    Detached d{{nullptr, nullptr, nullptr, nullptr}, int(detached_columns_.size())};
    for (std::size_t c = 0; c < detached_columns_.size(); ++c)
      d.changed_at[c] = ps.field<Real>(detached_columns_[c]).data;
    const Index n = ps.size();
    counts_.resize(sim.backend(), n + 1);
    offsets_.resize(sim.backend(), n + 1);
    const Index total = SOLVO_RUN_KERNEL(sim.backend(), bubbles_count, views(ps), d, birth(), step,
                                         counts_.data(), offsets_.data());
    if (total == 0) return;
    const Index first = ps.append(total);
    for (std::size_t c = 0; c < detached_columns_.size(); ++c)  // after append: moved
      d.changed_at[c] = ps.field<Real>(detached_columns_[c]).data;
    birth_keys_.resize(sim.backend(), total);
    SOLVO_RUN_KERNEL(sim.backend(), bubbles_birth, views(ps), d, counts_.data(), offsets_.data(), n,
                     first, birth(), step, birth_keys_.data());
    give_ids_in_birth_order(ps, first, total);
    born_ += total;
  }

  /// The new bubbles' ids (fresh from append, in the order of the rows, which follows the
  /// particles' order: on CUDA the order of a cell's particles is the atomics') given again in
  /// the order of (parent id, k), so that a bubble has the same id, hence the same random
  /// streams, on every backend and thread count.
  void give_ids_in_birth_order(ParticleSet& ps, Index first, Index total) {
    const std::vector<std::uint64_t> keys = birth_keys_.to_host();
    std::vector<Index> rank(keys.size());
    for (std::size_t i = 0; i < rank.size(); ++i) rank[i] = Index(i);
    std::sort(rank.begin(), rank.end(), [&](Index a, Index b) { return keys[a] < keys[b]; });
    const std::int32_t base = ps.next_id() - std::int32_t(total);
    std::vector<std::int32_t> ids(keys.size());
    for (std::size_t r = 0; r < rank.size(); ++r)
      ids[std::size_t(rank[r])] = base + std::int32_t(r);
    ps.upload(columns::id, ids, first);
  }

  /// The fluid, wall and solid particles' position, velocity, phase and volume in the bubbles'
  /// own set, sorted into their own grid (cells of h / 2 over the domain): the bubbles' sums meet
  /// no bubble.
  FluidViews gather_fluid(Simulation& sim) {
    ParticleSet& ps = sim.particles();
    if (!fluid_) {
      fluid_ = std::make_unique<ParticleSet>(sim.backend());
      fluid_->add_field<Real>("volume", "m^3", false);
      fluid_grid_ =
          std::make_unique<NeighbourGrid>(sim.backend(), sim.domain_min(), sim.domain_max(), h_, 2);
    }
    const Index n = ps.size();
    counts_.resize(sim.backend(), n + 1);
    offsets_.resize(sim.backend(), n + 1);
    const Index nf = SOLVO_RUN_KERNEL(sim.backend(), bubbles_fluid_offsets, views(ps),
                                      counts_.data(), offsets_.data());
    if (fluid_->size() < nf) {
      fluid_->append(nf - fluid_->size());
    } else if (fluid_->size() > nf) {
      std::vector<std::int32_t> drop(std::size_t(fluid_->size()), 0);
      std::fill(drop.begin() + nf, drop.end(), 1);
      Buffer<std::int32_t> flags(sim.backend(), drop);
      fluid_->remove(View<const std::int32_t>{flags.data(), flags.size()});
    }
    SOLVO_RUN_KERNEL(sim.backend(), bubbles_gather_fluid, views(ps), counts_.data(),
                     offsets_.data(), fluid_views(), rest_density_);
    fluid_grid_->build(*fluid_);  // sorts: the views after it
    return fluid_views();
  }
  /// Two-way coupling: each bubble's buoyancy, spread over the fluid around it, added to the
  /// fluid's velocity as the impulse of this step (the simulation's grid of the step before
  /// finds the bubbles around each fluid particle).
  void push_fluid(Simulation& sim, const FluidViews& fluid) {
    ParticleSet& ps = sim.particles();
    share_.resize(sim.backend(), ps.size());
    const Vec3 per_volume = Real((double(rest_density_) - gas_density_) * gravity_) * up_;  // N/m^3
    SOLVO_RUN_KERNEL(sim.backend(), bubbles_buoyancy_share, fluid_grid_->view(), fluid, views(ps),
                     h_, per_volume, share_.data());
    SOLVO_RUN_KERNEL(sim.backend(), bubbles_push_fluid, sim.grid().view(), views(ps), share_.data(),
                     h_, Real(sim.dt()), rest_density_);
  }

  /// With interpolation nodes: the SPH sums at the nodes of a lattice of spacing h / 2 over
  /// the domain, the part of it around the bubbles (whole nodes of the one lattice, so that a
  /// node's value does not depend on where the other bubbles are); else no nodes (values null).
  Nodes node_values(Simulation& sim, const FluidViews& fluid) {
    Nodes n{sim.domain_min(), h_ / 2, 0, 0, 0, nullptr};
    if (!nodes_mode_) return n;
    const Box box = SOLVO_RUN_KERNEL(sim.backend(), bubbles_box, views(sim.particles()));
    const Vec3 lo = sim.domain_min(), hi = sim.domain_max();
    int first[3], dims[3];
    for (int a = 0; a < 3; ++a) {
      const double s = double(n.spacing);
      const int last = int(std::ceil(double(at(hi, a) - at(lo, a)) / s));  // nodes 0 .. last
      const double b0 = std::clamp(double(at(box.lo, a) - at(lo, a)) / s, 0.0, double(last));
      const double b1 = std::clamp(double(at(box.hi, a) - at(lo, a)) / s, 0.0, double(last));
      first[a] = std::max(0, int(std::floor(b0)) - 1);
      dims[a] = std::min(last, int(std::ceil(b1)) + 1) - first[a] + 1;
      if (dims[a] < 2) {  // trilinear needs two nodes per axis
        first[a] = std::max(0, std::min(first[a], last - 1));
        dims[a] = 2;
      }
    }
    n.origin = lo + n.spacing * Vec3{Real(first[0]), Real(first[1]), Real(first[2])};
    n.nx = dims[0];
    n.ny = dims[1];
    n.nz = dims[2];
    const Index count = Index(n.nx) * n.ny * n.nz;
    node_values_.resize(sim.backend(), count);
    n.values = node_values_.data();
    SOLVO_RUN_KERNEL(sim.backend(), bubbles_nodes, fluid_grid_->view(), fluid, n, h_);
    return n;
  }
  FluidViews fluid_views() const {
    return {fluid_->field(columns::position).data, fluid_->field(columns::velocity).data,
            fluid_->field<Real>("volume").data, fluid_->field(columns::phase).data, fluid_->size()};
  }

  std::uint64_t seed_;
  double mean_;
  std::string radius_law_;
  double radius_, radius_min_, radius_max_, spread_, diffusion_;
  std::string drag_law_;
  double rise_velocity_, mu_, gas_density_, surface_;
  bool nodes_mode_, two_way_;
  Buffer<Vec3> share_;
  Buffer<NodeValue> node_values_;
  std::string location_;
  Real h_ = 0, rest_density_ = 1000;
  Vec3 up_{0, 1, 0};
  double gravity_ = 0;
  bool checked_ = false, started_ = false;
  std::vector<std::string> detached_columns_;
  std::int64_t born_ = 0, removed_ = 0;
  Buffer<std::int32_t> remove_;
  Buffer<Index> counts_, offsets_;
  Buffer<std::uint64_t> birth_keys_;  ///< (parent id << 24) + k of this step's births
  std::unique_ptr<ParticleSet> fluid_;
  std::unique_ptr<NeighbourGrid> fluid_grid_;
};

}  // namespace solvo::bubbles

SOLVO_REGISTER_PLUGIN(phenomenon, bubbles, solvo::bubbles::Bubbles)
