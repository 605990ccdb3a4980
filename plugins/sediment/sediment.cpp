// sediment: eroded particles kept as grains carried by the flow, which deposit where it is
// slow (beyond the paper, whose section 8.2 ignores "sediment carried and relocated").
//
// Every particle that a phase change of the scene detaches (sph::Detachments: dissolution,
// erosion) becomes a grain of phase `sediment` instead of fluid, keeping the solid's mass
// m_s = rho_s V / N and its density rho_s (its scene solid's, by `origin`). A grain takes
// part in no SPH sum of the fluid, walls or solids (phase::in_sph_sums): the coupling is one
// way, the fluid does not feel the grains. Each step, after the fluid moved (phenomena stage),
// a grain at x with velocity v follows
//   dv/dt = f(Re_p) (u_f - v) / tau_p + (1 - rho_f / rho_s) g,   tau_p = rho_s d^2 / (18 mu)
// with u_f the Shepard-normalised SPH interpolation of the fluid's velocity at x,
//   u_f = sum_j (m_j / rho_j) v_j W(x - x_j, h) / sum_j (m_j / rho_j) W(x - x_j, h)
// over the fluid neighbours (poly6), rho_f = rho0, the drag law `stokes` (f = 1) or
// `schiller_naumann` (f = 1 + 0.15 Re_p^0.687, Re_p = rho_f |u_f - v| d / mu, Schiller &
// Naumann 1933), integrated exactly over the step for u_f and f frozen, then x += dt v
// (symplectic Euler: the new velocity moves it). Where there is no water around (Shepard sum
// S_f <= 0.1) it falls freely. The terminal velocity in still fluid is
// v_t = (rho_s - rho_f) g d^2 / (18 mu f). Solid and wall particles within r_c (contact_distance
// solid spacings) hold a grain: the part of its velocity towards them is removed. The grains
// stay in the container (akinci2012's box, the faces as its contain holds the fluid).
//
// Deposition: a grain in contact with a solid, resting on it (the contact normal has a
// component up), slower than deposit_speed and suspended at least deposit_delay becomes solid
// again: phase solid, the body of its nearest solid particle (fixed solids only), velocity 0,
// the energies of the phase changes reset (so it erodes again like any surface particle), and
// sph::SolidsChanged raised so that the boundary recomputes the solids' volumes Psi.
//
// Mass balance: solid + suspended + deposited = initial solid mass, exactly, at every step:
// each particle's m_s never changes; the sums are taken in integers of a quantum q = 2^e kg
// (with single precision, every m_s is an integer multiple of q and the balance is that of the
// masses themselves; the totals stay below 2^53 q, so their doubles are exact too).
#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <limits>

#include "sediment_kernels.hpp"
#include "sediment_log.hpp"
#include "solvo/atomic_file.hpp"
#include "solvo/buffer.hpp"
#include "solvo/columns.hpp"
#include "solvo/error.hpp"
#include "solvo/geometry/solid_set.hpp"
#include "solvo/phase.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"
#include "solvo/sph/phase_change.hpp"
#include "solvo/sph/rigid_contracts.hpp"
#include "solvo/sph/settings.hpp"

namespace solvo::sediment {

class Sediment final : public Plugin {
 public:
  static constexpr const char* doc =
      "eroded particles kept as sediment: grains carried by the flow (drag, buoyancy, gravity) "
      "that deposit as solid where they come to rest on one; mass conserved exactly";
  static void declare(Schema& s) {
    s.real("grain_diameter", 2e-4, "m",
           "d of the drag law, for the solids that set none: tau_p = rho_s d^2 / (18 mu)")
        .positive();
    s.choice("drag_law", {"stokes", "schiller_naumann"}, "schiller_naumann",
             "the drag on a grain: stokes, f = 1 (Re_p < 1); schiller_naumann, f = 1 + 0.15 "
             "Re_p^0.687 (Re_p < 1000), Re_p = rho_f |u_f - v| d / mu; dv/dt = f (u_f - v) / "
             "tau_p + (1 - rho_f / rho_s) g");
    s.real("fluid_viscosity", 1e-3, "Pa s", "dynamic viscosity mu of the drag law (water: 1e-3)")
        .positive();
    s.real("deposit_speed", 0.01, "m/s",
           "a grain resting on a solid deposits once slower than this (0: never deposits)")
        .at_least(0);
    s.real("deposit_delay", 0.02, "s",
           "a grain deposits only after it was suspended this long (a particle just eroded, "
           "still at rest at the surface, is not put back at once)")
        .at_least(0);
    s.real("contact_distance", 1.1, "1",
           "r_c in units of the grain's solid spacing (V / N)^(1/3): solid and wall particles "
           "within r_c hold a grain (no velocity towards them) and a solid one within it is "
           "what it deposits on; at most the fluid's support h")
        .range(0.1, 4);
    s.real("fluid_gap", 0.6, "1",
           "a grain deposits only where no fluid particle is nearer than this, in units of its "
           "solid spacing: a solid particle put next to fluid would crush it (the boundary's "
           "pressure)")
        .range(0, 2);
    s.string("log", "sediment",
             "file name (no folder) of the mass-balance log: NAME.csv in the output folder, one "
             "row per output time with the solid, suspended and deposited mass; empty: none");
  }
  static void declare_solid(Schema& s) {
    s.real("grain_diameter", 0.0, "m",
           "d of this solid's grains in the sediment's drag law; 0: the sediment plugin's "
           "grain_diameter")
        .at_least(0);
  }

  explicit Sediment(const Parameters& p)
      : diameter_(p.real("grain_diameter")),
        law_(p.string("drag_law") == "stokes" ? DragLaw::stokes : DragLaw::schiller_naumann),
        mu_(p.real("fluid_viscosity")),
        deposit_speed_(p.real("deposit_speed")),
        deposit_delay_(p.real("deposit_delay")),
        contact_(p.real("contact_distance")),
        fluid_gap_(p.real("fluid_gap")),
        log_name_(p.string("log").empty() ? "" : plain_file_name(p, "log") + ".csv"),
        location_(p.location("grain_diameter")),
        contact_location_(p.location("contact_distance")) {}

  void setup(Simulation& sim) override {
    const auto* fluid = sim.shared<sph::Settings>();
    if (!fluid)
      throw Error("sediment: needs a fluid (fluid: {plugin: wcsph, ...}) to carry the grains (" +
                  location_ + ")");
    const auto* solids = sim.shared<geometry::SolidSet>();
    if (!solids || solids->solids.empty())
      throw Error(
          "sediment: the scene has no solids to erode into sediment (add a 'solids:' section "
          "and a phenomenon that detaches particles, such as dissolution) (" +
          location_ + ")");
    model_.h = fluid->support_radius;
    model_.rest_density = fluid->rest_density;
    model_.viscosity = Real(mu_);
    model_.law = law_;
    model_.fluid_shepard = Real(0.1);
    model_.deposit_speed = Real(deposit_speed_);
    model_.deposit_delay = Real(deposit_delay_);
    Vec3 g = fluid->wall_pressure.gravity;
    if (!(norm2(g) > Real(0)))
      if (const auto* hydro = sim.shared<sph::HydrostaticState>())
        g = Real(-hydro->gravity) * hydro->up;
    model_.gravity = g;
    model_.up = norm2(g) > Real(0) ? Real(-1) / norm(g) * g : Vec3{0, 0, 1};
    // The grains of each scene solid (by origin - 1) and the bodies they may deposit on.
    const double rho0 = double(fluid->rest_density);
    std::vector<Grain> grains;
    int bodies = 0;
    for (const auto& solid : solids->solids) bodies = std::max(bodies, solid.body + 1);
    std::vector<std::int32_t> accepts(std::size_t(std::max(bodies, 1)), 0);
    for (const auto& solid : solids->solids) {
      const Parameters* own = solid.material_of("sediment");
      const double d =
          own && own->real("grain_diameter") > 0 ? own->real("grain_diameter") : diameter_;
      const double rho_s = solid.density;
      if (!(rho_s > 0))
        throw Error("sediment: solid '" + solid.name + "' has no density (" + location_ + ")");
      const double contact = contact_ * solid.spacing;
      if (contact > double(model_.h))
        throw Error("sediment: contact_distance x the spacing of solid '" + solid.name + "' (" +
                    std::to_string(contact) + " m) is beyond the fluid's support h (" +
                    std::to_string(double(model_.h)) + " m), the neighbour search's reach (" +
                    contact_location_ + ")");
      grains.push_back({Real(rho_s * d * d / (18 * mu_)), Real(1 - rho0 / rho_s), Real(d),
                        Real(contact),
                        Real(solid.count > 0 ? rho0 * solid.volume / double(solid.count) : 0),
                        Real(fluid_gap_ * solid.spacing), Real(0.5 * solid.spacing)});
      if (solid.motion == "fixed" && solid.body >= 0) accepts[std::size_t(solid.body)] = 1;
    }
    grains_.upload(sim.backend(), grains);
    accepts_.upload(sim.backend(), accepts);
    model_.grains = grains_.data();
    model_.grain_count = int(grains.size());
    model_.accepts = accepts_.data();
    model_.body_count = bodies;

    ParticleSet& ps = sim.particles();
    if (!ps.has_field(sph::columns::solid_mass.name) || !ps.has_field(sph::columns::origin.name))
      throw Error(
          "sediment: the solids have no masses m_s (solid_mass): sample them with the "
          "solids section (" +
          location_ + ")");
    ps.add_field<std::int32_t>("deposited", "1", true,
                               "1: solid that settled as sediment (deposited); 0: else");
    ps.add_field<Real>("suspended_for", "s", false, "time since a grain became sediment");
    // The initial solid mass, in the quantum that makes every m_s an integer (sediment.cpp).
    const auto phase = ps.download(columns::phase);
    const auto m = ps.download(sph::columns::solid_mass);
    int emin = INT_MAX;
    double total = 0;
    for (std::size_t i = 0; i < phase.size(); ++i) {
      if (phase[i] != phase::solid || !(m[i] > 0)) continue;
      int e = 0;
      std::frexp(double(m[i]), &e);
      emin = std::min(emin, e);
      total += double(m[i]);
    }
    if (emin == INT_MAX) emin = 0;
    int etotal = 0;
    std::frexp(total, &etotal);
    // Every m_s = k 2^(e - digits) with k an integer (e: its binary exponent); and the total
    // below 2^52 quanta, so that every sum of quanta is an exact double (and fits an int64).
    quantum_exponent_ = std::max(emin - std::numeric_limits<Real>::digits, etotal - 52);
    initial_ = 0;
    for (std::size_t i = 0; i < phase.size(); ++i)
      if (phase[i] == phase::solid) initial_ += quanta(m[i]);

    sim.request_neighbours(model_.h);
    // The phase changes set up before this plugin schedule their phenomena work before ours
    // (scene order), so their detachments become grains in our work of the same step.
    const auto* before = sim.shared<sph::Detachments>();
    changes_before_ = before ? before->changed_at.size() : 0;
    // Those of a phase change after us: at the start of the next step, before the fluid's
    // density pass, so that no fluid pass meets them.
    sim.schedule_resize("sediment",
                        [this](Simulation& s) {
                          check(s);
                          if (changed_at_.size() > changes_before_) convert(s);
                        },
                        {{"phase", "changed_at"}, {"phase", "deposited", "suspended_for"}});
    sim.schedule(
        Stage::phenomena, "sediment", [this](Simulation& s) { step(s); },
        {{"position", "velocity", "phase", "body", "origin", "mass", "density", "changed_at"},
         {"position", "velocity", "phase", "body", "mass", "deposited", "suspended_for",
          "excitation"}});
    log_ = SedimentLog(
        log_name_.empty()
            ? ""
            : (std::filesystem::path(sim.run_info().output_folder) / log_name_).string());
    sim.schedule(
        Stage::output, "sediment",
        [this](Simulation& s) { log_.record(s.time(), balance(s), initial_, quantum_exponent_); },
        {{"phase", "solid_mass", "deposited", "changed_at"}, {}});
  }

  void measure(const Simulation& sim, std::map<std::string, double>& out) const override {
    const Balance b = balance(sim);
    out["solid_mass"] = kg(b.solid);
    out["suspended_mass"] = kg(b.suspended);
    out["deposited_mass"] = kg(b.deposited);
    out["initial_mass"] = kg(initial_);
    out["balance_error"] = kg(b.total() - initial_);  // 0 exactly
    out["suspended"] = double(b.suspended_count);
    out["deposited"] = double(b.deposited_count);
  }
  void save_state(const Simulation&, State& state) const override {
    State log;
    log_.save(log);
    state.graft("log", log);
    state.put("initial_quanta", initial_);
    state.put("quantum_exponent", std::int32_t(quantum_exponent_));
  }
  void restore_state(Simulation&, const State& state) override {
    log_.restore(state.subtree("log"));
    initial_ = state.get_one<std::int64_t>("initial_quanta");
    quantum_exponent_ = state.get_one<std::int32_t>("quantum_exponent");
  }

  /// The balance now (host sums over the downloaded columns; for the log and measure()).
  Balance balance(const Simulation& sim) const {
    const ParticleSet& ps = sim.particles();
    const auto phase = ps.download(columns::phase);
    const auto m = ps.download(sph::columns::solid_mass);
    const auto deposited = ps.download<std::int32_t>("deposited");
    std::vector<std::vector<Real>> changed;
    for (const auto& c : changed_at_) changed.push_back(ps.download<Real>(c));
    Balance b;
    for (std::size_t i = 0; i < phase.size(); ++i) {
      const std::int32_t p = phase[i];
      if (p == phase::solid) {
        if (deposited[i]) {
          b.deposited += quanta(m[i]);
          ++b.deposited_count;
        } else {
          b.solid += quanta(m[i]);
          ++b.solid_count;
        }
        continue;
      }
      // Detached in this step and not a grain yet (the phase change ran after the sediment's
      // phenomena work): a grain from the next step's start on, counted as one now.
      bool detached = p == phase::sediment;
      for (std::size_t c = 0; c < changed.size() && !detached; ++c)
        detached = p == phase::fluid && changed[c][i] >= Real(0);
      if (detached) {
        b.suspended += quanta(m[i]);
        ++b.suspended_count;
      }
    }
    return b;
  }

 private:
  std::int64_t quanta(Real m) const {
    return std::llround(std::ldexp(double(m), -quantum_exponent_));
  }
  double kg(std::int64_t q) const { return std::ldexp(double(q), quantum_exponent_); }

  /// Once every plugin is set up (the first resize work runs in initialise()): the phase
  /// changes that feed the grains, and the container.
  void check(Simulation& sim) {
    if (checked_) return;
    checked_ = true;
    const auto* d = sim.shared<sph::Detachments>();
    if (!d || d->changed_at.empty())
      throw Error(
          "sediment: no phenomenon of the scene detaches particles (dissolution, ...): there is "
          "nothing to turn into sediment (" +
          location_ + ")");
    if (d->changed_at.size() > 4)
      throw Error("sediment: more than 4 phase changes detach particles; sediment reads 4 (" +
                  location_ + ")");
    changed_at_ = d->changed_at;
    energy_.assign(changed_at_.size(), "");
    for (std::size_t c = 0; c < d->energy.size() && c < energy_.size(); ++c)
      energy_[c] = d->energy[c];
    if (const auto* box = sim.shared<sph::ContainerBox>()) {
      model_.lo = box->lo;
      model_.hi = box->hi;
      model_.open_top = box->open_top;
      model_.periodic = box->periodic;
    } else {
      model_.lo = sim.domain_min();
      model_.hi = sim.domain_max();
      model_.open_top = false;
      model_.periodic = 0;
      for (int a = 0; a < 3; ++a) model_.periodic |= sim.periodic(a) ? 1 << a : 0;
    }
    if (sim.shared<sph::BodyMotionSet>())
      sim.warn(location_ +
               ": sediment: deposits join fixed solids only; the rigid-body plugin's links "
               "(found once) do not include them");
  }

  Views views(ParticleSet& ps) {
    target_.resize(ps.backend(), ps.size());
    push_.resize(ps.backend(), ps.size());
    return {ps.field(columns::position).data,
            ps.field(columns::velocity).data,
            ps.field(columns::phase).data,
            ps.field(columns::body).data,
            ps.field(sph::columns::origin).data,
            ps.field(sph::columns::mass).data,
            ps.field(sph::columns::density).data,
            ps.field<std::int32_t>("deposited").data,
            ps.field<Real>("suspended_for").data,
            target_.data(),
            push_.data(),
            ps.field(columns::id).data,
            ps.size()};
  }
  Detached detached(ParticleSet& ps) const {
    Detached d{{nullptr, nullptr, nullptr, nullptr}, {nullptr, nullptr, nullptr, nullptr}, 0};
    d.count = int(changed_at_.size());
    for (std::size_t c = 0; c < changed_at_.size(); ++c) {
      d.changed_at[c] = ps.field<Real>(changed_at_[c]).data;
      if (!energy_[c].empty() && ps.has_field(energy_[c]))
        d.energy[c] = ps.field<Real>(energy_[c]).data;
    }
    return d;
  }
  void convert(Simulation& sim) {
    ParticleSet& ps = sim.particles();
    if (ps.size() == 0) return;
    SOLVO_RUN_KERNEL(sim.backend(), sediment_convert, views(ps), detached(ps));
  }
  void step(Simulation& sim) {
    check(sim);
    ParticleSet& ps = sim.particles();
    if (ps.size() == 0) return;
    const Views v = views(ps);
    const Detached d = detached(ps);
    SOLVO_RUN_KERNEL(sim.backend(), sediment_convert, v, d);
    const Real dt = Real(sim.dt());
    SOLVO_RUN_KERNEL(sim.backend(), sediment_velocity, sim.grid().view(), v, model_, dt);
    const auto* changed = sim.shared<sph::SolidsChanged>();
    SOLVO_RUN_KERNEL(sim.backend(), sediment_advance, v, model_, d, dt,
                     changed ? changed->flag : nullptr);
  }

  double diameter_;
  DragLaw law_;
  double mu_, deposit_speed_, deposit_delay_, contact_, fluid_gap_;
  std::string log_name_, location_, contact_location_;
  Model model_{};
  Buffer<Grain> grains_;
  Buffer<std::int32_t> accepts_, target_;
  Buffer<Vec3> push_;
  bool checked_ = false;
  std::size_t changes_before_ = 0;  ///< phase changes set up before this plugin
  std::vector<std::string> changed_at_, energy_;
  std::int64_t initial_ = 0;
  int quantum_exponent_ = 0;
  SedimentLog log_;
};

}  // namespace solvo::sediment

SOLVO_REGISTER_PLUGIN(phenomenon, sediment, solvo::sediment::Sediment)
