// dfsph: Divergence-Free SPH (Bender & Koschier 2015, "Divergence-free smoothed particle
// hydrodynamics"; 2017, "Divergence-free SPH for incompressible and viscous fluids", IEEE
// TVCG 23(3), Algorithms 1-3): a divergence-free solve on the velocities at the start of each
// step, the non-pressure forces, a CFL-adaptive time step, and a constant-density solve on the
// predicted velocities, both Jacobi-style with Bender's factor alpha_i and warm started from
// the last step's stiffness (SPlisHSPlasH's choices). Boundary particles (phase boundary and
// solid) enter every sum through their Akinci 2012 Psi_b, stored in their `mass` column.
//
// The stages of a step (solvo's pipeline; the time step is chosen first, from the state the
// last step left):
//   density:   neighbours' density rho_i and alpha_i; the divergence-free solve on v;
//   forces:    `acceleration` = gravity + viscosity + friction (written here, then the other
//              plugins of the scene add theirs: forcing, akinci2013, ...);
//   integrate: v* = v + dt a; the constant-density solve on v*; x += dt v*.
// `pressure` holds the pressure equivalent rho_i^2 (k_i + k_v,i), the stiffness both solves
// applied in the step (k = kappa / rho of Bender & Koschier, summed over the iterations and
// the warm start): the pressure term -sum m_j (k_i + k_j) grad W_ij is the symmetric SPH
// term with p / rho^2 = k, so the walls' reaction (akinci2012) and anything reading pressure
// get the force the solver applied.
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "dfsph_kernels.hpp"
#include "solvo/buffer.hpp"
#include "solvo/phase.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"
#include "solvo/sph/divergence_guard.hpp"
#include "solvo/sph/fluid_material.hpp"
#include "solvo/sph/lattice.hpp"
#include "solvo/sph/neighbour_search.hpp"
#include "solvo/sph/settings.hpp"
#include "solvo/sph/time_step.hpp"
#include "solvo/state.hpp"

namespace solvo::dfsph {

namespace {
constexpr const char* alpha_column = "dfsph_alpha";
constexpr const char* error_column = "dfsph_error";
constexpr const char* stiffness_column = "dfsph_stiffness";
constexpr const char* kappa_column = "dfsph_kappa";
constexpr const char* kappa_v_column = "dfsph_kappa_v";
constexpr const char* count_column = "dfsph_neighbours";
}  // namespace

class Dfsph final : public Plugin {
 public:
  static constexpr const char* doc =
      "divergence-free SPH (Bender & Koschier 2015, 2017): incompressible, large time steps";

  static void declare(Schema& s) {
    s.real("rest_density", 1000.0, "kg/m^3", "rest density rho0 of the fluid").positive();
    s.real("spacing", std::nullopt, "m", "initial particle spacing d").positive();
    s.real("support_factor", 2.0, "1", "support radius h in units of the spacing").range(1.2, 4);
    s.choice("kernel", {"cubic_spline", "muller"}, "cubic_spline",
             "cubic_spline: Monaghan 1992 (SPlisHSPlasH's); muller: poly6 density with its own "
             "gradient in the density predictions, spiky gradient for pressure");
    s.choice("viscosity_model", {"artificial", "laminar", "morris"}, "artificial",
             "artificial: Monaghan 1992 with alpha (and the reference speed); laminar: Müller "
             "2003 with viscosity; morris: Morris, Fox & Zhu 1997 with viscosity");
    s.real("alpha", 0.02, "1", "artificial viscosity coefficient").range(0, 1);
    s.real("viscosity", 1e-6, "m^2/s", "kinematic viscosity nu of the laminar and morris models")
        .at_least(0);
    s.real("speed_of_sound", 0.0, "m/s",
           "reference speed c of the artificial viscosity and the walls' friction (Akinci 2012 "
           "eq. 11; no equation of state uses it); 0: 10 sqrt(2 |g| H), wcsph's default, so "
           "that alpha dissipates as it does there")
        .at_least(0);
    s.vec3("gravity", std::array<double, 3>{0, -9.81, 0}, "m/s^2", "gravitational acceleration");
    s.real("cfl", 0.4, "1",
           "Courant number: dt <= cfl d / |v|max, d the spacing (no speed of sound: the time "
           "step follows the flow)")
        .range(0.01, 1);
    s.real("dt_start", 0.0, "s",
           "a start that ramps the step up: the first step at most this long and each next "
           "one at most 5 % longer than the last, until the CFL or dt_max binds (a tall column "
           "from rest, whose hydrostatic pressure the solve cannot build in one long step); "
           "0: no ramp")
        .at_least(0);
    s.real("max_density_error", 0.001, "1",
           "constant-density solve: iterate until the average predicted compression "
           "(rho*_i - rho0)^+ / rho0 over the fluid is at most this")
        .positive();
    s.real("max_divergence_error", 0.001, "1",
           "divergence-free solve: iterate until the average compression rate over the fluid, "
           "times dt, (D rho_i / Dt)^+ dt / rho0, is at most this (SPlisHSPlasH's measure)")
        .positive();
    s.integer("max_iterations", 100, "iteration limit of the constant-density solve").at_least(1);
    s.integer("max_divergence_iterations", 100, "iteration limit of the divergence-free solve")
        .at_least(1);
    s.integer("min_iterations", 2, "iterations the constant-density solve makes at least")
        .at_least(0);
    sph::declare_neighbour_search(s);
    s.vec3("block_min", std::nullopt, "m", "lower corner of the initial block of fluid");
    s.vec3("block_max", std::nullopt, "m", "upper corner of the initial block of fluid");
  }

  explicit Dfsph(const Parameters& p)
      : material_(sph::read_fluid_material(p, "dfsph")),
        cfl_(p.real("cfl")),
        dt_start_(p.real("dt_start")),
        max_density_error_(p.real("max_density_error")),
        max_divergence_error_(p.real("max_divergence_error")),
        max_iterations_(int(p.integer("max_iterations"))),
        max_divergence_iterations_(int(p.integer("max_divergence_iterations"))),
        min_iterations_(int(p.integer("min_iterations"))),
        search_(sph::read_neighbour_search(p)) {
    if (min_iterations_ > max_iterations_)
      throw Error("dfsph: min_iterations (" + std::to_string(min_iterations_) +
                  ") exceeds max_iterations (" + std::to_string(max_iterations_) + ") (" +
                  p.location("min_iterations") + ")");
    sph::set_fluid_parameters(material_, params_);
    params_.min_neighbours = 20;
  }

  void setup(Simulation& sim) override {
    ParticleSet& ps = sim.particles();
    ps.add_field(sph::columns::mass, "kg", true, "particle mass (boundary: Akinci 2012 Psi)");
    ps.add_field(sph::columns::density, "kg/m^3", true, "SPH density");
    ps.add_field(sph::columns::pressure, "Pa", true,
                 "dfsph: pressure equivalent rho^2 (k + k_v), k = kappa / rho summed by the step's "
                 "two solves");
    ps.add_field(sph::columns::acceleration, "m/s^2", false,
                 "non-pressure acceleration of the last step");
    ps.add_field(sph::columns::boundary_viscosity, "1", false, "Akinci 2012 friction of walls");
    ps.add_field<Real>(alpha_column, "m^8/kg^2", false, "Bender's alpha_i / rho_i");
    ps.add_field<Real>(error_column, "kg/m^3", false, "density error of the last iteration");
    ps.add_field<Real>(stiffness_column, "Pa m^6/kg^2", false, "stiffness of the last iteration");
    ps.add_field<Real>(kappa_column, "m^5/kg", false,
                       "constant-density solve's stiffness kappa / rho summed over the step, "
                       "times dt^2");
    ps.add_field<Real>(kappa_v_column, "m^5/(kg s)", false,
                       "divergence-free solve's stiffness kappa_v / rho summed over the step, "
                       "times dt");
    ps.add_field<std::int32_t>(count_column, "1", false, "neighbours of the density pass");
    if (params_.viscosity == ViscosityKind::morris)
      ps.add_field<Vec3>("wall_velocity", "m/s", false,
                         "fluid velocity extrapolated to boundary particles (Adami 2012)");
    const std::vector<Vec3> x =
        sph::block_lattice(material_.block_min, material_.block_max, material_.spacing);
    const Index first = ps.append(Index(x.size()));
    ps.upload(columns::position, x, first);
    ps.upload(columns::phase, std::vector<std::int32_t>(x.size(), phase::fluid), first);
    ps.upload(sph::columns::mass, std::vector<Real>(x.size(), Real(material_.mass)), first);
    ps.upload(sph::columns::density, std::vector<Real>(x.size(), params_.rest_density), first);
    // Incompressible: rest density at every depth (the hydrostatic state of an infinitely
    // stiff fluid), so walls start at rest density too.
    const double g = norm(params_.gravity);
    sph::HydrostaticState hydro{g > 0 ? (Real(-1) / Real(g)) * params_.gravity : Vec3{0, 1, 0},
                                -1e300,
                                double(params_.rest_density),
                                0.0,
                                1e300,
                                7.0};
    sim.share(hydro);
    sim.set_particle_spacing(material_.spacing);
    sph::WallPressureModel wall;
    // Akinci 2012 eq. 10 as printed: the walls push with the fluid particle's p_i alone (the
    // reaction uses the same).
    wall.mode = sph::WallPressure::akinci2012;
    wall.rest_density = params_.rest_density;
    wall.gravity = params_.gravity;
    sim.share(
        sph::Settings{params_.h, params_.rest_density, params_.sound_speed, params_.kernel, wall});
    sph::request_neighbour_search(sim, search_, params_.h);

    sim.schedule(Stage::density, "dfsph", [this](Simulation& s) { density_stage(s); },
                 {{"position", "velocity", "phase", "mass"},
                  {"density", "velocity", "dfsph_alpha", "dfsph_kappa_v"}});
    sim.schedule(Stage::forces, "dfsph",
                 [this](Simulation& s) {
                   FluidViews f = views(s);
                   if (params_.viscosity == ViscosityKind::morris) {
                     f.wall_velocity = s.particles().field<Vec3>("wall_velocity").data;
                     SOLVO_RUN_KERNEL(s.backend(), dfsph_wall_velocity, s.grid().view(), f,
                                      params_);
                   }
                   SOLVO_RUN_KERNEL(s.backend(), dfsph_forces, s.grid().view(), f, params_);
                 },
                 {{"position", "velocity", "phase", "mass", "density", "boundary_viscosity"},
                  {"acceleration"}});
    sim.schedule(Stage::integrate, "dfsph", [this](Simulation& s) { integrate_stage(s); },
                 {{"acceleration", "phase", "mass", "density", "dfsph_alpha"},
                  {"velocity", "position", "pressure", "dfsph_kappa"}});
    sim.schedule(Stage::output, "dfsph", [this](Simulation& s) { check(s); },
                 {{"position", "velocity"}, {}});
    sim.limit_time_step("dfsph", [this](const Simulation& s) { return time_step(s); });
  }

  void save_state(const Simulation&, State& state) const override {
    state.put("warned_density", std::int32_t(warned_density_));
    state.put("warned_divergence", std::int32_t(warned_divergence_));
    state.put("growing", std::int64_t(growing_));
    state.put("last_unconverged", last_unconverged_);
    state.put("counts",
              std::vector<std::int64_t>{steps_, density_iterations_, divergence_iterations_});
    state.put("worst_density_error", worst_density_error_);
    state.put("ramp_dt", ramp_dt_);
  }
  void restore_state(Simulation&, const State& state) override {
    warned_density_ = state.get_one<std::int32_t>("warned_density") != 0;
    warned_divergence_ = state.get_one<std::int32_t>("warned_divergence") != 0;
    growing_ = int(state.get_one<std::int64_t>("growing"));
    last_unconverged_ = state.get_one<double>("last_unconverged");
    const auto counts = state.get<std::int64_t>("counts");
    if (counts.size() == 3)
      steps_ = counts[0], density_iterations_ = counts[1], divergence_iterations_ = counts[2];
    worst_density_error_ = state.get_one<double>("worst_density_error");
    if (state.has("ramp_dt")) ramp_dt_ = state.get_one<double>("ramp_dt");
  }

  /// The solver's figures: iterations and errors of the last step, and over the run.
  void measure(const Simulation&, std::map<std::string, double>& out) const override {
    out["density_iterations"] = last_.density_iterations;
    out["divergence_iterations"] = last_.divergence_iterations;
    out["density_error"] = last_.density_error;
    out["divergence_error"] = last_.divergence_error;
    out["worst_density_error"] = worst_density_error_;
    out["mean_density_iterations"] = steps_ ? double(density_iterations_) / double(steps_) : 0;
    out["mean_divergence_iterations"] =
        steps_ ? double(divergence_iterations_) / double(steps_) : 0;
  }

 private:
  struct Figures {
    int density_iterations = 0, divergence_iterations = 0;
    double density_error = 0, divergence_error = 0;
  };

  FluidViews views(Simulation& s) const {
    ParticleSet& ps = s.particles();
    return FluidViews{ps.field(columns::position).data,
                      ps.field(columns::velocity).data,
                      ps.field(sph::columns::acceleration).data,
                      ps.field(columns::phase).data,
                      ps.field(sph::columns::mass).data,
                      ps.field(sph::columns::density).data,
                      ps.field(sph::columns::pressure).data,
                      ps.field(sph::columns::boundary_viscosity).data,
                      ps.field<Real>(alpha_column).data,
                      ps.field<Real>(error_column).data,
                      ps.field<Real>(stiffness_column).data,
                      ps.field<Real>(kappa_column).data,
                      ps.field<Real>(kappa_v_column).data,
                      ps.field<std::int32_t>(count_column).data,
                      nullptr,
                      list_view_,
                      ps.size()};
  }

  /// Phases change (dissolution, melting): counted each step, by a reduction.
  Index fluid_count(Simulation& s) const {
    return SOLVO_RUN_KERNEL(s.backend(), dfsph_fluid_count, views(s));
  }

  void density_stage(Simulation& s) {
    bool record;  // set by prepare
    list_view_ =
        list_.prepare(s.backend(), s.grid(), s.particles().size(), search_.list_capacity, record);
    const FluidViews f = views(s);
    SOLVO_RUN_KERNEL(s.backend(), dfsph_density, s.grid().view(), f, params_, record);
    fluids_ = fluid_count(s);
    // Bender & Koschier 2017 Algorithm 2 (the divergence-free solve), on the velocities the
    // last step left, with this step's dt (k_v and the update scale with 1 / dt and dt: the
    // velocity change does not depend on it, only the error measure does).
    last_ = Figures{};
    const auto [iterations, error] =
        solve(s, Solve::divergence, max_divergence_error_, 0, max_divergence_iterations_);
    last_.divergence_iterations = iterations;
    last_.divergence_error = error;
    divergence_iterations_ += iterations;
    if (error > max_divergence_error_)
      warn_once(s, warned_divergence_, Solve::divergence, max_divergence_iterations_, error,
                max_divergence_error_);
  }

  void integrate_stage(Simulation& s) {
    const FluidViews f = views(s);
    const Real dt = Real(s.dt());
    SOLVO_RUN_KERNEL(s.backend(), dfsph_predict_velocity, f, dt);
    // Algorithm 3 (the constant-density solve) on the predicted velocities.
    const auto [iterations, error] =
        solve(s, Solve::density, max_density_error_, min_iterations_, max_iterations_);
    last_.density_iterations = iterations;
    last_.density_error = error;
    density_iterations_ += iterations;
    ++steps_;
    worst_density_error_ = std::max(worst_density_error_, error);
    if (!std::isfinite(error))
      throw DivergenceError("dfsph: step " + std::to_string(s.step()) +
                            ": the constant-density solve's error is not finite");
    if (error > max_density_error_) {
      warn_once(s, warned_density_, Solve::density, max_iterations_, error, max_density_error_);
      // The divergence guard: unconverged steps whose error grows step after step.
      growing_ = error > last_unconverged_ ? growing_ + 1 : 0;
      last_unconverged_ = error;
      if (growing_ >= growing_limit) {
        std::ostringstream m;
        m << "dfsph: step " << s.step() << ", t = " << s.time()
          << " s: the constant-density solve's error grew over " << growing_limit
          << " unconverged steps to " << error << " (max_density_error " << max_density_error_
          << " in " << max_iterations_
          << " iterations); a smaller cfl or dt_max, or more max_iterations, may help";
        throw DivergenceError(m.str());
      }
    } else {
      growing_ = 0;
      last_unconverged_ = 0;
    }
    SOLVO_RUN_KERNEL(s.backend(), dfsph_advect, f, dt);
  }

  /// The first solve of its kind that did not converge: a warning with the step and the
  /// error reached (through Simulation::warn), once per run.
  static void warn_once(Simulation& s, bool& warned, Solve which, int iterations, double error,
                        double tolerance) {
    if (warned) return;
    warned = true;
    const bool density = which == Solve::density;
    std::ostringstream m;
    m << "dfsph: step " << s.step() << ", t = " << s.time() << " s: the "
      << (density ? "constant-density" : "divergence-free") << " solve did not converge in "
      << iterations << " iterations (average " << (density ? "density" : "divergence") << " error "
      << error << " > " << (density ? "max_density_error " : "max_divergence_error ") << tolerance
      << "); warned once";
    s.warn(m.str());
  }

  /// One solve (Algorithms 2 and 3 with SPlisHSPlasH's warm start): returns the iterations
  /// and the average error reached, as a fraction of rho0 (divergence: times dt).
  std::pair<int, double> solve(Simulation& s, Solve which, double tolerance, int min_iterations,
                               int max_iterations) {
    const FluidViews f = views(s);
    const GridView grid = s.grid().view();
    const Real dt = Real(s.dt());
    if (fluids_ == 0) return {0, 0.0};
    const double scale = (which == Solve::density ? 1.0 : double(dt)) /
                         (double(params_.rest_density) * double(fluids_));
    // Warm start: half the stiffness of the last step where the error is positive (the
    // divergence-free solve's first errors come from the density pass).
    // The error is summed (and read back: a GPU's queue drains for it) only where it decides
    // whether to go on: not before min_iterations, unless the limit ends the solve there;
    // elsewhere predict() returns none.
    const auto predict = [&](int done) -> std::optional<double> {
      if (done < min_iterations && done < max_iterations) {
        SOLVO_RUN_KERNEL(s.backend(), dfsph_predict_only, grid, f, params_, dt, which);
        return std::nullopt;
      }
      return SOLVO_RUN_KERNEL(s.backend(), dfsph_predict, grid, f, params_, dt, which) * scale;
    };
    if (which == Solve::density)
      SOLVO_RUN_KERNEL(s.backend(), dfsph_predict_only, grid, f, params_, dt, which);
    SOLVO_RUN_KERNEL(s.backend(), dfsph_warm_start, f, dt, which);
    SOLVO_RUN_KERNEL(s.backend(), dfsph_correct, grid, f, params_, dt, which);
    std::optional<double> error = predict(0);
    int iterations = 0;
    // Not summed only before min_iterations, where the loop goes on anyway; the last error,
    // at min_iterations or more or at the limit, always is.
    while ((!error || *error > tolerance || iterations < min_iterations) &&
           iterations < max_iterations) {
      SOLVO_RUN_KERNEL(s.backend(), dfsph_correct, grid, f, params_, dt, which);
      ++iterations;
      error = predict(iterations);
    }
    return {iterations, error.value_or(0.0)};
  }

  /// CFL (Bender & Koschier 2017 sec. 4.3, on the spacing d), the force condition on the
  /// non-pressure acceleration and the viscous one; checks for divergence on the way.
  double time_step(const Simulation& s) {
    const StepCheck e = check(s);
    const double d = material_.spacing;
    const double v = std::sqrt(double(e.v2));
    const double courant = v > 0 ? cfl_ * d / v : 1e30;
    const bool physical = params_.viscosity != ViscosityKind::artificial;
    double dt =
        sph::force_and_viscous_step(courant, d, double(e.a2), physical ? double(params_.nu) : 0);
    if (dt_start_ > 0) {
      // The ramp (dt_start): from dt_start up by at most 5 % a step.
      dt = std::min(dt, ramp_dt_ > 0 ? ramp_growth * ramp_dt_ : dt_start_);
      ramp_dt_ = dt;
    }
    return dt;
  }

  std::pair<Vec3, Vec3> domain(const Simulation& s) const { return sph::guard_domain(s); }

  /// Divergence guard: a non-finite state or a particle outside the domain stops the run,
  /// naming the step, particle and field.
  StepCheck check(const Simulation& s) const {
    const FluidViews f = views(const_cast<Simulation&>(s));
    const Vec3 lo = domain(s).first, hi = domain(s).second;
    const StepCheck e = SOLVO_RUN_KERNEL(s.backend(), dfsph_check, f, lo, hi);
    if (e.first_invalid >= f.n) return e;
    sph::throw_divergence(s, "dfsph", e.first_invalid, lo, hi,
                          "a smaller cfl or dt_max, or a tighter max_density_error, may help");
  }

  static constexpr int growing_limit = 10;
  static constexpr double ramp_growth = 1.05;  ///< dt_start's ramp: the most a step grows

  sph::FluidMaterial material_;
  double cfl_;
  double dt_start_;
  double ramp_dt_ = 0;  ///< the ramp's last step (dt_start), 0 before the first
  double max_density_error_, max_divergence_error_;
  int max_iterations_, max_divergence_iterations_, min_iterations_;
  sph::NeighbourSearch search_;
  NeighbourList list_;
  NeighbourListView list_view_{};
  FluidParameters params_{};
  Index fluids_ = 0;
  Figures last_{};
  std::int64_t steps_ = 0, density_iterations_ = 0, divergence_iterations_ = 0;
  double worst_density_error_ = 0;
  bool warned_density_ = false, warned_divergence_ = false;
  int growing_ = 0;
  double last_unconverged_ = 0;
};

}  // namespace solvo::dfsph

SOLVO_REGISTER_PLUGIN(fluid, dfsph, solvo::dfsph::Dfsph)
