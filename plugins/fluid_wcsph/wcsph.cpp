// wcsph: weakly compressible SPH (Becker & Teschner 2007) with the Müller 2003 kernels
// (poly6 density, spiky pressure gradient, viscosity Laplacian) or the Monaghan 1992 cubic
// spline, the Tait equation of state, artificial (Monaghan 1992) or laminar viscosity,
// symplectic Euler steps bounded by CFL and force conditions, and a divergence guard.
// Boundary particles (phase 1, from a boundary plugin) enter every sum through their
// Akinci 2012 Psi_b, stored in their `mass` column.
// Particle mass: sph::FluidMaterial's, which puts the initial block at rest density.
#include <cmath>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

#include "solvo/buffer.hpp"
#include "solvo/phase.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"
#include "solvo/sph/divergence_guard.hpp"
#include "solvo/sph/fluid_material.hpp"
#include "solvo/sph/kernels.hpp"
#include "solvo/sph/lattice.hpp"
#include "solvo/sph/neighbour_search.hpp"
#include "solvo/sph/settings.hpp"
#include "solvo/sph/surface_normal.hpp"
#include "solvo/sph/surface_tension.hpp"
#include "solvo/sph/time_step.hpp"
#include "solvo/state.hpp"
#include "wcsph_kernels.hpp"
#include "wcsph_views.hpp"

namespace solvo::wcsph {

class Wcsph final : public Plugin {
 public:
  static constexpr const char* doc =
      "weakly compressible SPH (Becker & Teschner 2007) with Müller 2003 kernels";

  static void declare(Schema& s) {
    s.real("rest_density", 1000.0, "kg/m^3", "rest density rho0 of the fluid").positive();
    s.real("spacing", std::nullopt, "m", "initial particle spacing d").positive();
    s.real("support_factor", 2.0, "1", "support radius h in units of the spacing").range(1.2, 4);
    s.real("speed_of_sound", 0.0, "m/s",
           "numerical speed of sound c; 0: 10 sqrt(2 |g| H) for the initial fluid height H "
           "(density errors of about 1 %)")
        .at_least(0);
    s.real("gamma", 7.0, "1", "Tait exponent").range(1, 7);
    s.choice("kernel", {"muller", "cubic_spline"}, "muller",
             "muller: poly6 density, spiky gradient (the paper's); cubic_spline: Monaghan 1992");
    s.choice("viscosity_model", {"artificial", "laminar", "morris"}, "artificial",
             "artificial: Monaghan 1992 with alpha; laminar: Müller 2003 with viscosity; "
             "morris: Morris, Fox & Zhu 1997 with viscosity, the form that converges for shear "
             "flows (channels, Poiseuille), with no slip at walls and solids");
    s.real("alpha", 0.02, "1", "artificial viscosity coefficient").range(0, 1);
    s.real("viscosity", 1e-6, "m^2/s", "kinematic viscosity nu of the laminar and morris models")
        .at_least(0);
    s.vec3("gravity", std::array<double, 3>{0, -9.81, 0}, "m/s^2", "gravitational acceleration");
    s.real("cfl", 0.4, "1", "Courant number: dt <= cfl d / (c + |v|max), d the spacing")
        .range(0.01, 1);
    s.choice("wall_pressure", {"akinci2012", "mirrored", "hydrostatic"}, "akinci2012",
             "pressure p_b of boundary neighbours in the pressure term: akinci2012: none "
             "(eq. 10 as printed, p_i / rho_i^2 alone); mirrored: p_b = p_i; hydrostatic: "
             "p_b = p_i + rho_i g . (x_b - x_i) (Adami et al. 2012)");
    s.boolean("hydrostatic_start", false,
              "start at hydrostatic density (masses from the Tait law at each depth) instead of "
              "rest density, so that a column at rest does not drop and ring");
    sph::declare_neighbour_search(s);
    s.vec3("block_min", std::nullopt, "m", "lower corner of the initial block of fluid");
    s.vec3("block_max", std::nullopt, "m", "upper corner of the initial block of fluid");
  }

  explicit Wcsph(const Parameters& p)
      : material_(sph::read_fluid_material(p, "wcsph")),
        cfl_(p.real("cfl")),
        search_(sph::read_neighbour_search(p)),
        hydrostatic_start_(p.boolean("hydrostatic_start")) {
    sph::set_fluid_parameters(material_, params_);
    params_.gamma = Real(p.real("gamma"));
    const std::string wall = p.string("wall_pressure");
    params_.wall_pressure.mode = wall == "mirrored"      ? sph::WallPressure::mirrored
                                 : wall == "hydrostatic" ? sph::WallPressure::hydrostatic
                                                         : sph::WallPressure::akinci2012;
    params_.wall_pressure.rest_density = params_.rest_density;
    params_.wall_pressure.gravity = params_.gravity;
    const double c = material_.sound_speed;
    params_.stiffness = Real(params_.rest_density * c * c / params_.gamma);
  }

  void setup(Simulation& sim) override {
    ParticleSet& ps = sim.particles();
    ps.add_field(sph::columns::mass, "kg", true, "particle mass (boundary: Akinci 2012 Psi)");
    ps.add_field(sph::columns::density, "kg/m^3", true, "SPH density");
    ps.add_field(sph::columns::pressure, "Pa", true, "Tait pressure");
    ps.add_field(sph::columns::acceleration, "m/s^2", false, "acceleration of the last step");
    ps.add_field(sph::columns::boundary_viscosity, "1", false, "Akinci 2012 friction of walls");
    if (params_.viscosity == ViscosityKind::morris)
      ps.add_field<Vec3>("wall_velocity", "m/s", false,
                         "fluid velocity extrapolated to boundary particles (Adami 2012), for "
                         "the morris viscosity's no slip");
    const std::vector<Vec3> x =
        sph::block_lattice(material_.block_min, material_.block_max, material_.spacing);
    const Index first = ps.append(Index(x.size()));
    ps.upload(columns::position, x, first);
    ps.upload(columns::phase, std::vector<std::int32_t>(x.size(), phase::fluid), first);
    // Masses: rho / lattice sum, so that summation gives rho on the lattice; rho is rho0,
    // or the hydrostatic density at each particle's depth below the block's top.
    const double g = norm(params_.gravity);
    sph::HydrostaticState hydro{g > 0 ? (Real(-1) / Real(g)) * params_.gravity : Vec3{0, 1, 0},
                                0.0,
                                double(params_.rest_density),
                                g,
                                double(params_.stiffness),
                                double(params_.gamma)};
    hydro.surface = -1e300;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 c{corner & 1 ? material_.block_max.x : material_.block_min.x,
                   corner & 2 ? material_.block_max.y : material_.block_min.y,
                   corner & 4 ? material_.block_max.z : material_.block_min.z};
      hydro.surface = std::max(hydro.surface, double(dot(c, hydro.up)));
    }
    if (!hydrostatic_start_ || g == 0) hydro.gravity = 0;
    std::vector<Real> mass(x.size()), rho(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      rho[i] = Real(hydro.density(x[i]));
      mass[i] = Real(material_.mass * double(rho[i]) / double(params_.rest_density));
    }
    ps.upload(sph::columns::mass, mass, first);
    ps.upload(sph::columns::density, rho, first);
    sim.share(hydro);
    sim.set_particle_spacing(material_.spacing);
    sim.share(sph::Settings{params_.h, params_.rest_density, params_.sound_speed, params_.kernel,
                            params_.wall_pressure});
    // The force pass can sum Akinci 2013's normals, add its forces and sum Eq. 2 for the
    // solid neighbours: one subscriber each (one set of columns per pass).
    sim.offer_extension<sph::SurfaceNormalRequest>("wcsph");
    sim.offer_extension<sph::SurfaceTensionRequest>("wcsph");
    sim.offer_extension<sph::ExcitationRequest>("wcsph");
    sph::request_neighbour_search(sim, search_, params_.h);

    // The neighbour list of this step: recorded by the density pass, read by the force pass
    // and by surface tension (sph::FluidNeighbours).
    sim.share(sph::FluidNeighbours{&list_view_});
    sim.schedule(Stage::density, "wcsph",
                 [this](Simulation& s) {
                   bool record;  // set by prepare
                   list_view_ = list_.prepare(s.backend(), s.grid(), s.particles().size(),
                                              search_.list_capacity, record);
                   FluidViews f = views(s);
                   f.neighbours = list_view_;
                   SOLVO_RUN_KERNEL(s.backend(), wcsph_density, s.grid().view(), f, params_,
                                    record);
                 },
                 {{"position", "phase", "mass"}, {"density", "pressure"}});
    sim.schedule(Stage::forces, "wcsph",
                 [this](Simulation& s) {
                   FluidViews f = views(s);
                   f.neighbours = list_view_;
                   for (const auto* normals : s.extensions<sph::SurfaceNormalRequest>())
                     f.surface_normal = s.particles().field<Vec3>(normals->column).data;
                   FluidParameters p = params_;
                   for (const auto* tension : s.extensions<sph::SurfaceTensionRequest>()) {
                     f.surface_normal = s.particles().field<Vec3>(tension->normal).data;
                     f.previous_normal = s.particles().field<Vec3>(tension->previous_normal).data;
                     p.surface_tension = tension->gamma;
                     p.adhesion = tension->beta;
                   }
                   for (const auto* excitation : s.extensions<sph::ExcitationRequest>()) {
                     f.excitation_sums = s.particles().field<Real>(excitation->sums).data;
                     f.body = s.particles().field(columns::body).data;
                     p.excitation = excitation->constants;
                     if (excitation->spin) p.spin = *excitation->spin;
                   }
                   if (params_.viscosity == ViscosityKind::morris) {
                     f.wall_velocity = s.particles().field<Vec3>("wall_velocity").data;
                     SOLVO_RUN_KERNEL(s.backend(), wcsph_wall_velocity, s.grid().view(), f, p);
                   }
                   SOLVO_RUN_KERNEL(s.backend(), wcsph_forces, s.grid().view(), f, p);
                 },
                 {{"position", "velocity", "phase", "mass", "density", "pressure",
                   "boundary_viscosity", "extensions' columns"},
                  {"acceleration", "extensions' columns"}});
    sim.schedule(Stage::integrate, "wcsph",
                 [this](Simulation& s) {
                   SOLVO_RUN_KERNEL(s.backend(), wcsph_integrate, views(s), Real(s.dt()));
                 },
                 {{"acceleration", "phase"}, {"position", "velocity"}});
    // The divergence guard runs with the time step at the start of every step (one
    // reduction, read back a step later: no wait for the GPU) and before every output
    // (waiting), so nothing diverged is ever written.
    sim.schedule(Stage::output, "wcsph", [this](Simulation& s) { check(s); },
                 {{"position", "velocity", "density"}, {}});
    checks_.resize(sim.backend(), 2);
    for (auto& r : read_backs_) r = sim.backend().read_back(sizeof(StepCheck));
    sim.limit_time_step("wcsph", [this](const Simulation& s) { return time_step(s); });
  }

  /// The time step uses the previous step's check (time_step below): a restart must see it.
  void save_state(const Simulation& sim, State& state) const override {
    state.put("checks_queued", checks_queued_);
    if (checks_queued_ == 0) return;
    StepCheck last{};
    sim.backend().copy_to_host(&last, checks_.data() + (checks_queued_ - 1) % 2, sizeof last);
    state.put("last_check/v2", std::vector<Real>{last.v2});
    state.put("last_check/a2", std::vector<Real>{last.a2});
    state.put("last_check/first_invalid",
              std::vector<std::int32_t>{std::int32_t(last.first_invalid)});
  }
  void restore_state(Simulation& sim, const State& state) override {
    checks_queued_ = state.get_one<std::int64_t>("checks_queued");
    if (checks_queued_ == 0) return;
    const StepCheck last{state.get_one<Real>("last_check/v2"), state.get_one<Real>("last_check/a2"),
                         Index(state.get_one<std::int32_t>("last_check/first_invalid"))};
    const int slot = int((checks_queued_ - 1) % 2);
    sim.backend().copy_from_host(checks_.data() + slot, &last, sizeof last);
    read_backs_[slot]->start(checks_.data() + slot);
  }

 private:
  FluidViews views(Simulation& s) const { return views_of(s.particles()); }

  /// CFL and force conditions (Monaghan 1992; Becker & Teschner 2007 sec. 4), on the
  /// particle spacing d: with Müller kernels the support h is twice the smoothing length
  /// that these conditions are stated for, and a Courant number of 0.4 on h (0.8 on d)
  /// pumps energy into a tank at rest. Checks for divergence on the way.
  ///
  /// The speeds and accelerations come one step late: this step's check is queued and read
  /// back at the next step, so the host never waits for the GPU's queue to drain (that wait
  /// cost 0.026 of 0.23 ms per step at 100k particles on an H100). The same on every backend,
  /// so they take the same steps. A Courant number of 0.4 on d leaves room for the lag. A
  /// particle found invalid one step late is looked up again in the current state, so the
  /// error names it as it is now.
  double time_step(const Simulation& s) {
    const FluidViews f = views(const_cast<Simulation&>(s));
    // Not a structured binding: clang cannot capture one in the OpenMP kernel.
    const Vec3 lo = domain(s).first, hi = domain(s).second;
    const int slot = int(checks_queued_ % 2);
    SOLVO_RUN_KERNEL(s.backend(), wcsph_check_to, f, lo, hi, checks_.data() + slot);
    read_backs_[slot]->start(checks_.data() + slot);
    const int last = checks_queued_ > 0 ? 1 - slot : slot;
    ++checks_queued_;
    StepCheck e = *static_cast<const StepCheck*>(read_backs_[last]->wait());
    if (e.first_invalid < f.n) e = check(s);  // throws when it still holds
    const double d = material_.spacing;
    const double courant = cfl_ * d / (double(params_.sound_speed) + std::sqrt(double(e.v2)));
    const bool physical = params_.viscosity != ViscosityKind::artificial;
    return sph::force_and_viscous_step(courant, d, double(e.a2), physical ? double(params_.nu) : 0);
  }

  std::pair<Vec3, Vec3> domain(const Simulation& s) const { return sph::guard_domain(s); }

  /// Divergence guard: a non-finite state or a particle outside the domain stops the run,
  /// naming the step, particle and field.
  StepCheck check(const Simulation& s) const {
    const FluidViews f = views(const_cast<Simulation&>(s));
    const Vec3 lo = domain(s).first, hi = domain(s).second;
    const StepCheck e = SOLVO_RUN_KERNEL(s.backend(), wcsph_check, f, lo, hi);
    if (e.first_invalid >= f.n) return e;
    sph::throw_divergence(s, "wcsph", e.first_invalid, lo, hi,
                          "a smaller cfl or dt_max, or a larger speed_of_sound, may help");
  }

  sph::FluidMaterial material_;
  double cfl_;
  sph::NeighbourSearch search_;
  bool hydrostatic_start_;
  NeighbourList list_;
  NeighbourListView list_view_{};  ///< this step's, from the density stage on
  FluidParameters params_{};
  Buffer<StepCheck> checks_;                 ///< two slots, alternating by step
  std::unique_ptr<ReadBack> read_backs_[2];  ///< their copies to the host
  std::int64_t checks_queued_ = 0;
};

}  // namespace solvo::wcsph

SOLVO_REGISTER_PLUGIN(fluid, wcsph, solvo::wcsph::Wcsph)
