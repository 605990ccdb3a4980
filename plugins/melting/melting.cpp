// melting: the paper's melting (Jiang, Southern & Zhang 2018, section 8.3). Eq. 2's kinetic
// term is replaced by the temperature theta of heated particles, the particles of a pan:
//   E_s = m_vs sum_h theta_h W(x_s - x_h, h)                                  (Eq. 6)
// and a solid particle whose E_s passes its threshold melts into fluid through the shared
// phase change (sph::PhaseChange: it keeps its mass m_s = rho_s V / N, so the density ratio
// sets the volume change, e.g. ice at 934 kg/m^3 into water at 1000; the rigid bodies regrow
// and split by region growing).
//
// Eq. 6 as a rate. The paper adds its sum once per step, which ties the melting time to the
// time step. Here it is a rate, integrated over the step dt:
//   dE_s/dt = c m_vs sum_h V_h theta_h W_poly6(x_s - x_h, h)        [J/s]
// with V_h = d_h^3 the volume of a heater particle (d_h its lattice spacing), which makes the
// sum an SPH estimate of the pan's temperature over the particle's kernel (about theta times
// the share of the kernel the pan fills, independent of how finely the pan is sampled), and
// c = heat_rate in J / (kg K s): a kilogram of solid entirely within a pan of theta K would
// gather c theta J per second. m_vs in kg, theta in K, W in 1/m^3, V_h in m^3.
//
// Heaters: the particles of a lattice of spacing d_h (the fluid's by default) inside the
// `heater` shape, added as boundary particles (phase boundary, column heater = 1). With
// `heater_walls` they hold the fluid as walls do (Psi = rho0 V_b, the lattice volume); without,
// they only heat (Psi = 0: a pan set into the container's floor, whose walls hold the fluid).
// theta(x, t) = theta0(t) + g . (x - c_h): theta0 the `temperature` or the `temperature_table`
// at time t, g the `temperature_gradient`, c_h the middle of the heater's bounding box.
//
// heat_model conduction (beyond the paper; docs/melting.md): temperature on fluid, solids and
// heaters, the SPH heat equation of Cleary & Monaghan 1999 with K_ab = 4 k_a k_b / (k_a + k_b),
//   de_a/dt = (V_a / m_a) sum_b V_b K_ab (T_a - T_b) r_ab . grad W_ab / (r_ab^2 + eta^2),
// heaters Dirichlet at theta(x, t), other walls adiabatic; melting by enthalpy: a solid
// particle reaches T_m, absorbs its latent heat L there, and changes phase past c T_m + L.
//
// Fixed-flux heaters (`heater_flux` q, conduction only): the heaters take no part in the sum
// above; each heater particle h of the pan's surface (a lattice neighbour across one of its
// six faces lies outside the shape) emits q A_h, A_h = d_h^2, into its receivers: the fluid
// and solid particles a within h in the pyramid of an exposed face (x_a - x_h no less along
// the face's normal than along the other axes), split by kernel weight,
//   de_a/dt += (1 / m_a) sum_h q A_h V_a W_ah / S_h,   S_h = sum_a V_a W_ah,
// so the particles touching the pan take q A in all, A = d_h^2 times the surface heaters with
// a receiver (a pan face of n x n lattice points in contact: A = n^2 d_h^2, its area).
//
// | key                     | type   | default | unit         | doc                         |
// |-------------------------|--------|---------|--------------|-----------------------------|
// | heater                  | shape  | (req.)  |              | the pan                     |
// | heater_spacing          | real   | 0       | m            | d_h; 0: the fluid's spacing |
// | heater_walls            | bool   | true    |              | heaters are walls too       |
// | temperature             | real   | 100     | K            | theta0, constant            |
// | temperature_table       | string | ""      |              | "t theta, ...": theta0(t)   |
// | temperature_gradient    | vec3   | 0 0 0   | K/m          | g                           |
// | heat_rate               | real   | 1       | J/(kg K s)   | eq6: c                      |
// | melting_energy          | real   | 0       | J            | eq6: E0 per particle        |
// | specific_melting_energy | real   | 0       | J/kg         | eq6: E0 = e0 m_vs           |
// | exposure                | real   | 2       | 1            | the phase change's rule     |
// | heat_model              | choice | eq6     |              | eq6 or conduction           |
// | melting_temperature     | real   | 273.15  | K            | conduction (error with eq6) |
// | latent_heat             | real   | 334e3   | J/kg         | conduction: L of solids     |
// | conductivity            | real   | 2.2     | W/(m K)      | conduction: k of solids     |
// | heat_capacity           | real   | 2100    | J/(kg K)     | conduction: c of solids     |
// | initial_temperature     | real   | 263.15  | K            | conduction: solids' start   |
// | fluid_conductivity      | real   | 0.6     | W/(m K)      | conduction: k_l             |
// | fluid_heat_capacity     | real   | 4186    | J/(kg K)     | conduction: c_l             |
// | fluid_temperature       | real   | 293.15  | K            | conduction: fluid's start   |
// | heater_conductivity     | real   | 50      | W/(m K)      | conduction: k of heaters    |
// | heater_flux             | real   | 0       | W/m^2        | conduction: q, fixed flux   |
// | log                     | string | melting |              | NAME.csv of the melt        |
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "heater_temperature.hpp"
#include "melting_kernels.hpp"
#include "melting_log.hpp"
#include "melting_step.hpp"
#include "solvo/atomic_file.hpp"
#include "solvo/buffer.hpp"
#include "solvo/geometry/shape.hpp"
#include "solvo/geometry/solid_set.hpp"
#include "solvo/phase.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"
#include "solvo/sph/lattice.hpp"
#include "solvo/sph/phase_change.hpp"
#include "solvo/sph/settings.hpp"
#include "solvo/state.hpp"

namespace solvo::melting {

namespace {
std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}
}  // namespace

class Melting final : public Plugin {
 public:
  static constexpr const char* doc =
      "melting on a heated pan (paper Eq. 6): solid particles near heater particles gather "
      "m_vs sum theta W and melt into fluid past their threshold";
  static void declare(Schema& s) {
    s.shape("heater", true,
            "the pan: a shape (any shape or CSG a solid takes) filled with heater particles on "
            "a lattice of spacing heater_spacing");
    s.real("heater_spacing", 0.0, "m",
           "lattice spacing d_h of the heater particles; 0: the "
           "fluid's spacing")
        .at_least(0);
    s.boolean("heater_walls", true,
              "heater particles hold the fluid as walls (Psi = rho0 times their lattice "
              "volume); false: they only heat (a pan set into the container's floor, whose "
              "walls already hold the fluid)");
    s.real("temperature", 100.0, "K",
           "theta0: the pan's temperature at the middle of its bounding box (Eq. 6's theta, "
           "measured above the solid's, so at least 0)")
        .at_least(0);
    s.string("temperature_table", "",
             "theta0 over time instead of a constant: \"t0 theta0, t1 theta1, ...\" (s K), "
             "times strictly increasing, interpolated linearly, held before the first and "
             "after the last entry; empty: the constant temperature");
    s.vec3("temperature_gradient", std::array<double, 3>{0, 0, 0}, "K/m",
           "g: theta(x) = theta0 + g . (x - middle of the heater), a pan hotter on one side; "
           "theta must stay at least 0 on every heater particle");
    s.real("heat_rate", 1.0, "J/(kg K s)",
           "c of Eq. 6 as a rate, dE_s/dt = c m_vs sum_h V_h theta_h W (docs/melting.md): the "
           "energy per second a kilogram of solid gathers per kelvin of the pan around it")
        .positive();
    s.real("melting_energy", 0.0, "J",
           "threshold E0 of a particle, for the solids that do not set their own; give this "
           "or specific_melting_energy")
        .at_least(0);
    s.real("specific_melting_energy", 0.0, "J/kg",
           "threshold per kilogram of volume mass, E0 = e0 m_vs: the same melting time at any "
           "sampling resolution")
        .at_least(0);
    s.real("exposure", 2.0, "1",
           "the phase change's exposure rule: melt only where solids and walls fill at most "
           "this fraction of the particle's kernel; above 1.5 off (the default: a solid melts "
           "where it touches the pan, where walls and the solid fill its kernel)")
        .range(0.05, 2);
    s.choice("heat_model", {"eq6", "conduction"}, "eq6",
             "eq6: the paper's model, heat only from the pan, no temperature in the solid; "
             "conduction: temperature on fluid, solids and heaters, the SPH heat equation "
             "(Cleary & Monaghan 1999), melting by enthalpy (docs/melting.md)");
    s.real("melting_temperature", 273.15, "K",
           "conduction: T_m of the solids that do not set their own; meaningless for eq6, "
           "which melts by energy threshold (an error there)")
        .at_least(0);
    s.real("latent_heat", 334e3, "J/kg",
           "conduction: latent heat L of the solids that do not set their own (ice: 334 kJ/kg)")
        .at_least(0);
    s.real("conductivity", 2.2, "W/(m K)",
           "conduction: thermal conductivity k of the solids that do not set their own (ice)")
        .positive();
    s.real("heat_capacity", 2100.0, "J/(kg K)",
           "conduction: specific heat capacity c of the solids that do not set their own (ice)")
        .positive();
    s.real("initial_temperature", 263.15, "K",
           "conduction: start temperature of the solids that do not set their own, at most "
           "their melting temperature")
        .at_least(0);
    s.real("fluid_conductivity", 0.6, "W/(m K)", "conduction: k of the fluid (water)").positive();
    s.real("fluid_heat_capacity", 4186.0, "J/(kg K)", "conduction: c of the fluid (water)")
        .positive();
    s.real("fluid_temperature", 293.15, "K", "conduction: start temperature of the fluid")
        .at_least(0);
    s.real("heater_conductivity", 50.0, "W/(m K)",
           "conduction: k of the heater particles, in the harmonic mean with their neighbours' "
           "(a steel pan: about 50)")
        .positive();
    s.real("heater_flux", 0.0, "W/m^2",
           "conduction: given, the heaters are fixed-flux instead of fixed-temperature: each "
           "surface heater particle emits q d_h^2 into the fluid and solid particles it touches "
           "(docs/melting.md); no temperature, temperature_table or temperature_gradient then; "
           "meaningless for eq6 (an error there)")
        .at_least(0);
    s.string("log", "melting",
             "file name (no folder) of the melt log: NAME.csv in the output folder, one row per "
             "output time (solid left, melted, centroid of the melting places); empty: none");
  }
  /// Material data of each solid (its `solids:` entry).
  static void declare_solid(Schema& s) {
    s.real("melting_energy", 0.0, "J",
           "eq6: threshold E0 of this solid's particles; 0: the melting plugin's")
        .at_least(0);
    s.real("specific_melting_energy", 0.0, "J/kg",
           "eq6: threshold of this solid per kilogram of volume mass, E0 = e0 m_vs; 0: the "
           "melting plugin's")
        .at_least(0);
    s.real("melting_temperature", 0.0, "K", "conduction: T_m of this solid; 0: the plugin's")
        .at_least(0);
    s.real("latent_heat", 0.0, "J/kg", "conduction: L of this solid; 0: the plugin's").at_least(0);
    s.real("conductivity", 0.0, "W/(m K)", "conduction: k of this solid; 0: the plugin's")
        .at_least(0);
    s.real("heat_capacity", 0.0, "J/(kg K)", "conduction: c of this solid; 0: the plugin's")
        .at_least(0);
    s.real("initial_temperature", 0.0, "K",
           "conduction: start temperature of this solid; 0: the plugin's")
        .at_least(0);
  }

  explicit Melting(const Parameters& p)
      : shape_(geometry::shape_parameter(p, "heater")),
        heater_where_(p.location("heater")),
        spacing_(p.real("heater_spacing")),
        walls_(p.boolean("heater_walls")),
        table_(p.real("temperature")),
        gradient_(p.vec3("temperature_gradient")),
        rate_(p.real("heat_rate")),
        energy_(p.real("melting_energy")),
        specific_(p.real("specific_melting_energy")),
        exposure_(p.real("exposure")),
        conduction_(p.string("heat_model") == "conduction"),
        material_{p.real("conductivity"), p.real("heat_capacity"), p.real("latent_heat"),
                  p.real("melting_temperature"), p.real("initial_temperature")},
        fluid_k_(p.real("fluid_conductivity")),
        fluid_c_(p.real("fluid_heat_capacity")),
        fluid_t_(p.real("fluid_temperature")),
        heater_k_(p.real("heater_conductivity")),
        flux_(p.location("heater_flux") != "default"),
        heat_flux_(p.real("heater_flux")),
        gradient_where_(p.location("temperature_gradient")),
        log_name_(p.string("log").empty() ? "" : plain_file_name(p, "log") + ".csv") {
    if (p.location("melting_temperature") != "default" && p.string("heat_model") == "eq6")
      throw Error(
          "melting: melting_temperature has no meaning with heat_model eq6, which melts a "
          "particle when its energy passes melting_energy (" +
          p.location("melting_temperature") + ")");
    if (flux_ && !conduction_)
      throw Error(
          "melting: heater_flux has no meaning with heat_model eq6, whose heaters are "
          "temperatures (Eq. 6's theta); fixed-flux heaters need heat_model: conduction (" +
          p.location("heater_flux") + ")");
    if (flux_)
      for (const char* key : {"temperature", "temperature_table", "temperature_gradient"})
        if (p.location(key) != "default")
          throw Error(std::string("melting: ") + key +
                      " has no meaning with heater_flux: a fixed-flux heater has no set "
                      "temperature (" +
                      p.location(key) + ")");
    if (!p.string("temperature_table").empty()) {
      if (p.location("temperature") != "default")
        throw Error("melting: give temperature or temperature_table, not both (" +
                    p.location("temperature_table") + ")");
      table_ =
          TemperatureTable::parse(p.string("temperature_table"), p.location("temperature_table"));
    }
    if (conduction_ && material_.initial_temperature > material_.melting_temperature)
      throw Error(
          "melting: initial_temperature lies above melting_temperature: the solid "
          "would start melted (" +
          p.location("initial_temperature") + ")");
    if (!conduction_ && (energy_ > 0) == (specific_ > 0))
      throw Error(
          "melting: give exactly one of melting_energy (J per particle) and "
          "specific_melting_energy (J/kg) (" +
          p.location("melting_energy") + ")");
  }

  void setup(Simulation& sim) override {
    const auto* fluid = sim.shared<sph::Settings>();
    if (!fluid) throw Error("melting: needs a fluid (fluid: {plugin: wcsph, ...})");
    const auto* solids = sim.shared<geometry::SolidSet>();
    if (!solids || solids->solids.empty())
      throw Error("melting: the scene has no solids to melt (add a 'solids:' section)");
    const double d = spacing_ > 0 ? spacing_ : sim.particle_spacing();
    if (!(d > 0)) throw Error("melting: no heater_spacing given and no fluid spacing set");
    settings_ = {fluid->support_radius, Real(d * d * d), Real(rate_)};
    const std::vector<Vec3> heaters = sample_heater(d);
    if (heaters.empty())
      throw Error("melting: the heater shape holds no heater particle on a lattice of spacing " +
                  number(d) + " m (a shape thinner than the spacing?) (" + heater_where_ + ")");
    if (sim.has_domain())
      for (const Vec3& x : heaters)
        for (int a = 0; a < 3; ++a)
          if (at(x, a) < at(sim.domain_min(), a) || at(x, a) > at(sim.domain_max(), a))
            throw Error("melting: the heater reaches outside the simulation domain (" +
                        heater_where_ + ")");
    // theta >= 0 on every heater particle at every time (Eq. 6's theta is a heat input).
    const geometry::Aabb box = shape_->bounds();
    centre_ = Vec3{Real(0.5 * (box.lo.x + box.hi.x)), Real(0.5 * (box.lo.y + box.hi.y)),
                   Real(0.5 * (box.lo.z + box.hi.z))};
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vec3& x : heaters) lowest = std::min(lowest, double(dot(gradient_, x - centre_)));
    if (table_.min() + lowest < 0)
      throw Error("melting: with this temperature_gradient the pan's temperature falls to " +
                  number(table_.min() + lowest) +
                  " K on its cold side; theta must be at least 0 on every heater particle (" +
                  gradient_where_ + ")");

    ParticleSet& ps = sim.particles();
    ps.add_field<std::int32_t>("heater", "1", true, "1: a heater particle (the pan)");
    ps.add_field<Real>("temperature", "K", true,
                       "eq6: theta of a heater particle, 0 elsewhere; conduction: T");
    const Index first = ps.append(Index(heaters.size()));
    const std::size_t n = heaters.size();
    ps.upload(columns::position, heaters, first);
    ps.upload(columns::phase, std::vector<std::int32_t>(n, phase::boundary), first);
    ps.upload("heater", std::vector<std::int32_t>(n, 1), first);
    const double volume = 1.0 / sph::lattice_sum(fluid->kernel, d, double(fluid->support_radius));
    ps.upload(sph::columns::mass,
              std::vector<Real>(n, walls_ ? Real(volume * double(fluid->rest_density)) : Real(0)),
              first);
    if (ps.has_field(sph::columns::boundary_viscosity.name))
      ps.upload(sph::columns::boundary_viscosity, std::vector<Real>(n, 0), first);

    if (conduction_) {
      ps.add_field<std::int32_t>("heater_faces", "1", false,
                                 "fixed-flux heaters: bits of the faces that emit (+x -x +y -y "
                                 "+z -z); 0 elsewhere");
      ps.upload("heater_faces", flux_ ? exposed_faces(heaters, d) : std::vector<std::int32_t>(n, 0),
                first);
      setup_conduction(sim, *fluid, *solids, d);
    } else {
      setup_eq6(sim, *solids);
    }
    log_ = MeltingLog(
        log_name_.empty()
            ? ""
            : (std::filesystem::path(sim.run_info().output_folder) / log_name_).string());
    sim.schedule(Stage::output, "melting",
                 [this](Simulation& s) {
                   phase_change_.update_solid_fraction(s);
                   // The heaters' temperature at the output time, for the exported column
                   // (fixed-flux heaters have none: 0).
                   if (!flux_)
                     SOLVO_RUN_KERNEL(s.backend(), melting_heater_temperature, views(s.particles()),
                                      field(s.time()));
                   log_.record(s.particles(), s.time());
                 },
                 {{"position", "phase", "melted_at", "heater"}, {"solid_fraction", "temperature"}});
  }

 private:
  void setup_eq6(Simulation& sim, const geometry::SolidSet& solids) {
    ParticleSet& ps = sim.particles();
    ps.add_field<Real>("heat_energy", "J", true, "heat energy E_s of a solid particle (Eq. 6)");
    ps.add_field<Real>("melting_energy", "J", true, "threshold E0 of a solid particle");
    const auto body = ps.download(columns::body);
    const auto volume_mass = ps.download(sph::columns::volume_mass);
    const auto phase = ps.download(columns::phase);
    std::vector<Real> e0(body.size(), std::numeric_limits<Real>::infinity());
    for (std::size_t i = 0; i < body.size(); ++i) {
      if (phase[i] != phase::solid || body[i] < 0) continue;
      const Parameters* m = solids.solids[std::size_t(body[i])].material_of("melting");
      const double own = m ? m->real("melting_energy") : 0;
      const double own_specific = m ? m->real("specific_melting_energy") : 0;
      e0[i] = Real(own > 0            ? own
                   : own_specific > 0 ? own_specific * double(volume_mass[i])
                   : specific_ > 0    ? specific_ * double(volume_mass[i])
                                      : energy_);
    }
    ps.upload("melting_energy", e0);
    // The shared path: E_s past E0 -> fluid (solvo/sph/phase_change.hpp).
    phase_change_.setup(sim, {"heat_energy", "melting_energy", "melted_at",
                              "time a particle melted; -1: never", exposure_, 0});
    sim.schedule(
        Stage::phenomena, "melting", [this](Simulation& s) { step(s); },
        {{"position", "phase", "heater", "volume_mass", "body", "mass", "solid_mass",
          "melting_energy"},
         {"temperature", "heat_energy", "phase", "body", "mass", "melted_at", "solid_fraction"}});
  }

  /// heat_model conduction: each particle's material, its start enthalpy and temperature.
  void setup_conduction(Simulation& sim, const sph::Settings& fluid,
                        const geometry::SolidSet& solids, double d) {
    ParticleSet& ps = sim.particles();
    ps.add_field<Real>("enthalpy", "J/kg", true, "specific enthalpy e (from 0 K)");
    ps.add_field<Real>("melting_enthalpy", "J/kg", false,
                       "e at which a solid particle has melted: c T_m + L");
    ps.add_field<Real>("thermal_volume", "m^3", false, "V of a solid or heater particle");
    ps.add_field<Real>("conductivity", "W/(m K)", false, "k of a solid or heater particle");
    ps.add_field<Real>("heat_capacity", "J/(kg K)", false, "c of the particle's material");
    ps.add_field<Real>("melting_temperature", "K", false, "T_m of the particle's material");
    ps.add_field<Real>("latent_heat", "J/kg", false, "L of the particle's material");
    ps.add_field<Real>("conduction_rate", "W/kg", false, "de/dt of the step");
    ps.add_field<Real>("heater_weight", "1", false,
                       "fixed-flux heaters: S_h = sum_a V_a W_ah over their receivers");
    const auto phase = ps.download(columns::phase);
    const auto body = ps.download(columns::body);
    const auto heater = ps.download<std::int32_t>("heater");
    const std::size_t n = phase.size();
    std::vector<Real> e(n, 0), t(n, 0), e_melt(n, std::numeric_limits<Real>::infinity()),
        volume(n, 0), k(n, Real(heater_k_)), c(n, Real(fluid_c_)), tm(n, 0), latent(n, 0);
    const Real vh = Real(d * d * d);
    // The most restrictive rho c / k for the time-step limit.
    min_rho_c_over_k_ = double(fluid.rest_density) * fluid_c_ / fluid_k_;
    for (std::size_t i = 0; i < n; ++i) {
      if (heater[i]) {
        volume[i] = vh;
      } else if (phase[i] == phase::fluid) {
        t[i] = Real(fluid_t_);
        e[i] = Real(fluid_c_ * fluid_t_);
      } else if (phase[i] == phase::solid && body[i] >= 0) {
        const geometry::SolidInfo& solid = solids.solids[std::size_t(body[i])];
        const Material m = material_of(solid);
        volume[i] = Real(solid.volume / double(solid.count));
        k[i] = Real(m.conductivity);
        c[i] = Real(m.heat_capacity);
        tm[i] = Real(m.melting_temperature);
        latent[i] = Real(m.latent_heat);
        t[i] = Real(m.initial_temperature);
        e[i] = Real(m.heat_capacity * m.initial_temperature);
        e_melt[i] = Real(m.heat_capacity * m.melting_temperature + m.latent_heat);
        min_rho_c_over_k_ =
            std::min(min_rho_c_over_k_, solid.density * m.heat_capacity / m.conductivity);
      }
    }
    ps.upload("enthalpy", e);
    ps.upload("temperature", t);
    ps.upload("melting_enthalpy", e_melt);
    ps.upload("thermal_volume", volume);
    ps.upload("conductivity", k);
    ps.upload("heat_capacity", c);
    ps.upload("melting_temperature", tm);
    ps.upload("latent_heat", latent);
    conduction_settings_ = {
        fluid.support_radius, Real(0.01) * fluid.support_radius * fluid.support_radius,
        Real(fluid_k_),       Real(fluid_c_),
        flux_ ? 1 : 0,        Real(heat_flux_),
        Real(d * d)};
    // Melting by enthalpy: a solid particle past c T_m + L has absorbed its latent heat.
    phase_change_.setup(sim, {"enthalpy", "melting_enthalpy", "melted_at",
                              "time a particle melted; -1: never", exposure_, 0});
    sim.schedule(Stage::phenomena, "melting", [this](Simulation& s) { step(s); },
                 {{"position", "phase", "heater", "mass", "density", "solid_mass", "thermal_volume",
                   "conductivity", "heat_capacity", "melting_temperature", "latent_heat",
                   "melting_enthalpy", "heater_faces"},
                  {"temperature", "enthalpy", "conduction_rate", "heater_weight", "phase", "body",
                   "mass", "melted_at", "solid_fraction"}});
    // Explicit integration of the heat equation: dt <= 0.025 rho c h^2 / k (a tenth of
    // rho c d^2 / k at h = 2 d; Cleary & Monaghan 1999 use 0.15 rho c h^2 / k).
    const double h = double(fluid.support_radius);
    sim.limit_time_step("melting conduction",
                        [this, h](const Simulation&) { return 0.025 * min_rho_c_over_k_ * h * h; });
  }

  struct Material {
    double conductivity, heat_capacity, latent_heat, melting_temperature, initial_temperature;
  };
  /// A solid's material: its own keys (declare_solid), else the plugin's.
  Material material_of(const geometry::SolidInfo& solid) const {
    Material m = material_;
    if (const Parameters* p = solid.material_of("melting")) {
      auto own = [&](const char* key, double& value) {
        if (p->real(key) > 0) value = p->real(key);
      };
      own("conductivity", m.conductivity);
      own("heat_capacity", m.heat_capacity);
      own("latent_heat", m.latent_heat);
      own("melting_temperature", m.melting_temperature);
      own("initial_temperature", m.initial_temperature);
    }
    if (m.initial_temperature > m.melting_temperature)
      throw Error("melting: solid '" + solid.name + "' starts at " + number(m.initial_temperature) +
                  " K, above its melting temperature " + number(m.melting_temperature) + " K");
    return m;
  }

 public:
  void save_state(const Simulation& sim, State& state) const override {
    sph::save_phenomenon_state(sim, phase_change_, log_, state);
  }
  void measure(const Simulation& sim, std::map<std::string, double>& out) const override {
    out["remaining_fraction"] = phase_change_.remaining_solid_fraction(sim);
  }
  void restore_state(Simulation& sim, const State& state) override {
    sph::restore_phenomenon_state(sim, phase_change_, log_, state);
  }

 private:
  Views views(ParticleSet& ps) const {
    return {ps.field(columns::position).data,
            ps.field(columns::phase).data,
            ps.field<std::int32_t>("heater").data,
            conduction_ ? nullptr : ps.field(sph::columns::volume_mass).data,
            ps.field<Real>("temperature").data,
            conduction_ ? nullptr : ps.field<Real>("heat_energy").data,
            ps.size()};
  }
  HeaterField field(double t) const { return {Real(table_.at(t)), gradient_, centre_}; }

  /// The lattice points (i + 1/2) d inside the heater shape.
  std::vector<Vec3> sample_heater(double d) const {
    const geometry::Aabb box = shape_->bounds();
    std::vector<Vec3> out;
    if (box.empty()) return out;
    int n[3];
    // Shapes hold their sizes in single precision: a size that is a multiple of d may come
    // out a few ulp short of it, and must not lose a row for that.
    for (int a = 0; a < 3; ++a) n[a] = int(std::floor((box.hi[a] - box.lo[a]) / d * (1 + 1e-6)));
    // The lattice centred in the box, so that a symmetric pan gets symmetric heaters.
    double start[3];
    for (int a = 0; a < 3; ++a) start[a] = 0.5 * (box.lo[a] + box.hi[a]) - 0.5 * (n[a] - 1) * d;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const geometry::Vec3d p{start[0] + i * d, start[1] + j * d, start[2] + k * d};
          if (shape_->distance(p) < 0) out.push_back(Vec3{Real(p.x), Real(p.y), Real(p.z)});
        }
    return out;
  }

  /// Per heater lattice point the bits of its six faces whose lattice neighbour lies outside
  /// the heater shape (bit 2 a: +e_a, 2 a + 1: -e_a): the pan's surface, where a fixed-flux
  /// heater emits.
  std::vector<std::int32_t> exposed_faces(const std::vector<Vec3>& heaters, double d) const {
    std::vector<std::int32_t> out;
    out.reserve(heaters.size());
    for (const Vec3& x : heaters) {
      std::int32_t bits = 0;
      for (int a = 0; a < 3; ++a)
        for (int sign = 0; sign < 2; ++sign) {
          geometry::Vec3d p{double(x.x), double(x.y), double(x.z)};
          const double step = sign == 0 ? d : -d;
          (a == 0 ? p.x : a == 1 ? p.y : p.z) += step;
          if (shape_->distance(p) >= 0) bits |= 1 << (2 * a + sign);
        }
      out.push_back(bits);
    }
    return out;
  }

  void step(Simulation& sim) {
    // The step's heat over [t, t + dt] at the heaters' temperature at its start (the
    // phenomena stage runs before time advances).
    ParticleSet& ps = sim.particles();
    if (conduction_)
      conduct(sim.backend(), sim.grid(), views(ps), conduction_views(ps), field(sim.time()),
              conduction_settings_, Real(sim.dt()));
    else
      heat(sim.backend(), sim.grid(), views(ps), field(sim.time()), settings_, Real(sim.dt()),
           heater_cells_);
    phase_change_.detach(sim);
  }

  geometry::ShapePtr shape_;
  std::string heater_where_;
  double spacing_;
  bool walls_;
  TemperatureTable table_;
  Vec3 gradient_;
  double rate_, energy_, specific_, exposure_;
  bool conduction_;
  Material material_;
  double fluid_k_, fluid_c_, fluid_t_, heater_k_;
  bool flux_;
  double heat_flux_;
  double min_rho_c_over_k_ = 0;
  ConductionSettings conduction_settings_{};
  std::string gradient_where_;
  std::string log_name_;
  Vec3 centre_{0, 0, 0};
  Settings settings_{};
  MeltingLog log_;
  Buffer<std::uint8_t> heater_cells_;
  sph::PhaseChange phase_change_;
};

}  // namespace solvo::melting

SOLVO_REGISTER_PLUGIN(phenomenon, melting, solvo::melting::Melting)
