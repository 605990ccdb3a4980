// dissolution: the paper's energy-based dissolution (Jiang, Southern & Zhang 2018, section 3).
// Every step each solid particle s gathers excitation from the fluid around it,
//   E_s += 1/2 m_vs sum_f (m_f / rho_f) (|v_l| + |v_w| + eps)^2 W_poly6(x_s - x_f, h)  (Eq. 2)
// with |v_l| = max((v_f - v_s) . (x_s - x_f), 0) (Eq. 3), v_w = omega x r the body's spin at
// the particle and m_vs its volume mass (Eq. 4, from the sampling); once E_s exceeds the
// activation energy E0 the particle detaches: it becomes fluid, keeping its velocity and its
// mass m_s = rho_s V / N, so the density ratio rho_s / rho0 sets the volume change (6.2).
//
// Eq. 3 as printed multiplies the velocity by the distance |x_s - x_f| (units m^2/s), which
// makes the energy depend on the particle spacing; by default the direction is normalised
// (`direction: unit`), so |v_l| is the approach speed. `direction: as_printed` keeps the
// paper's form.
//
// | key               | type   | default | unit | doc                                    |
// |-------------------|--------|---------|------|----------------------------------------|
// | activation_energy | real   | 0       | J    | E0 per particle (the paper's form)     |
// | specific_activation_energy | real | 0 | J/kg | E0_s = e0 m_vs: per amount of solute |
// | epsilon           | real   | 1e-5    | m/s  | thermal motion term of Eq. 2           |
// | direction         | choice | unit    |      | Eq. 3 with the unit direction or as printed |
// | spin              | bool   | true    |      | include v_w = omega x r (Eq. 2)        |
// | exposure          | real   | 0.9     | 1    | detach only where phi_s <= this (surface) |
// | exposure_support  | real   | 0       | 1    | phi_s's kernel in solid spacings; 0: fluid h |
// | log               | string | dissolution | | NAME.csv: solid left per output; empty: none |
// | excitation_pass   | choice | auto    |      | Eq. 2 by the fluid's force pass or our own |
//
// Only exposed particles detach: phi_s = sum over the solids and walls around of V_b W_sb
// (V_b = Psi_b / rho0 from the Akinci volumes) is about 1 inside a solid; the outermost
// layer of an sph-sampled sphere (half a spacing deep, h = 2.6 solid spacings) measured
// 0.87 to 0.95. Particles deeper than the surface still gather energy from fluid within h, but
// turn fluid only once the layer above them has gone; converted inside the solid, a fluid
// particle would be crushed by the boundary pressure and shot out.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "dissolution_kernels.hpp"
#include "dissolution_log.hpp"
#include "dissolution_step.hpp"
#include "dissolution_views.hpp"
#include "solvo/atomic_file.hpp"
#include "solvo/buffer.hpp"
#include "solvo/geometry/solid_set.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/phase.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"
#include "solvo/sph/excitation.hpp"
#include "solvo/sph/phase_change.hpp"
#include "solvo/sph/rigid_contracts.hpp"
#include "solvo/sph/settings.hpp"

namespace solvo::dissolution {

class Dissolution final : public Plugin {
 public:
  static constexpr const char* doc =
      "energy-based dissolution (paper Eq. 2-4): solid particles excited past E0 become fluid";
  static void declare(Schema& s) {
    s.real("activation_energy", 0.0, "J",
           "activation energy E0 of a particle, for the solids that do not set their own "
           "(the paper's form); give this or specific_activation_energy")
        .at_least(0);
    s.real("specific_activation_energy", 0.0, "J/kg",
           "activation energy per kilogram of volume mass, E0_s = e0 m_vs: the same energy "
           "per amount of solute at any sampling resolution (see docs/dissolution.md)")
        .at_least(0);
    s.real("epsilon", 1e-5, "m/s", "thermal motion term of Eq. 2").at_least(0);
    s.choice("direction", {"unit", "as_printed"}, "unit",
             "Eq. 3: project the relative velocity on the unit vector from fluid to solid "
             "particle (a speed), or on the unnormalised vector as printed (speed x distance)");
    s.boolean("spin", true, "include the body's spin v_w = omega x r (Eq. 2)");
    s.real("exposure", 0.9, "1",
           "a particle detaches only where solids and walls fill at most this fraction of its "
           "kernel (phi_s, about 1 inside, 0.85 in the outermost layer of an sph-sampled solid): "
           "dissolution proceeds from "
           "the surface in, not inside the solid where the new fluid would be crushed")
        .range(0.05, 1.5);
    s.real("exposure_support", 0.0, "1",
           "support of phi_s's kernel in units of each solid's sampling spacing (V / N)^(1/3), "
           "with volumes normalised over the solids at that support, so that the exposure "
           "rule meets the same share of a solid's layers at any resolution (at most the "
           "fluid's h, the neighbour grid's reach); 0: the fluid's h and the Akinci volumes")
        .range(0, 4);
    s.string("log", "dissolution",
             "file name (no folder) of the remaining-solid log: NAME.csv in the output folder, "
             "one row per output time with each solid's particles and volume fraction left; "
             "empty: no log");
    s.choice("excitation_pass", {"auto", "fluid", "own"}, "auto",
             "who sums Eq. 2: fluid, the fluid solver's force pass where it can (wcsph), "
             "which visits the same fluid-solid pairs from the fluid's side, on the state "
             "before the step's integration, and adds them atomically (no neighbour pass of "
             "the dissolution's own; the order of the additions varies from run to run); own, "
             "a pass over the solid after the integration (the same bits every run on "
             "OpenMP); auto, fluid on CUDA and own on OpenMP");
  }
  /// Material data of each solid (its `solids:` entry).
  static void declare_solid(Schema& s) {
    s.real("activation_energy", 0.0, "J",
           "activation energy E0 of this solid's particles; 0: the dissolution plugin's "
           "activation_energy or specific_activation_energy")
        .at_least(0);
    s.blocks("layers", layer_schema(),
             "strata (paper section 8.2): regions of the solid with their own E0, each "
             "{name, one region (shape, height or depth), activation_energy or "
             "specific_activation_energy}; particles in no layer keep the solid's E0, a "
             "particle in several takes the last one's (docs/erosion.md)");
  }
  /// One item of a solid's `layers:`.
  static Schema layer_schema() {
    Schema l;
    l.string("name", std::nullopt, "name of the layer, for messages");
    l.shape("shape", false,
            "region: the particles inside this shape (any shape or CSG a solid takes, in the "
            "scene's coordinates)");
    l.interval("height", "m", "region: the particles whose world y lies in [lo, hi]");
    l.interval("depth", "m",
               "region: the particles whose depth below the solid's own surface (minus its "
               "signed distance: positive inside) lies in [lo, hi]");
    l.real("activation_energy", 0.0, "J", "E0 of the layer's particles").at_least(0);
    l.real("specific_activation_energy", 0.0, "J/kg",
           "E0 per kilogram of volume mass, E0_s = e0 m_vs, of the layer's particles")
        .at_least(0);
    l.check([](const Parameters& p, Diagnostics& errors) {
      const std::string name = "layer '" + p.string("name") + "': ";
      const int regions = int(geometry::shape_parameter(p, "shape") != nullptr) +
                          int(p.interval("height").has_value()) +
                          int(p.interval("depth").has_value());
      if (regions != 1)
        errors.error(p.where(), p.owner() + ": " + name +
                                    "give exactly one region: shape, height or depth (got " +
                                    std::to_string(regions) + ")");
      if (p.given("activation_energy") == p.given("specific_activation_energy"))
        errors.error(p.where(), p.owner() + ": " + name +
                                    "give exactly one of activation_energy (J) and "
                                    "specific_activation_energy (J/kg)");
    });
    return l;
  }
  explicit Dissolution(const Parameters& p)
      : activation_(p.real("activation_energy")),
        specific_(p.real("specific_activation_energy")),
        settings_{0,
                  {Real(p.real("epsilon")), p.string("direction") == "unit"},
                  0,
                  Real(p.real("exposure")),
                  p.real("exposure_support") > 0},
        exposure_support_(p.real("exposure_support")),
        spin_(p.boolean("spin")),
        excitation_pass_(p.string("excitation_pass")),
        log_name_(p.string("log").empty() ? "" : plain_file_name(p, "log") + ".csv") {
    if ((activation_ > 0) == (specific_ > 0))
      throw Error(
          "dissolution: give exactly one of activation_energy (J per particle) and "
          "specific_activation_energy (J/kg) (" +
          p.location("activation_energy") + ")");
    if (exposure_support_ > 0 && exposure_support_ < 1)
      throw Error(
          "dissolution: exposure_support must be 0 (the fluid's h) or at least 1 solid "
          "spacing, a kernel that reaches the particle's neighbours (" +
          p.location("exposure_support") + ")");
  }

  void setup(Simulation& sim) override {
    const auto* fluid = sim.shared<sph::Settings>();
    if (!fluid) throw Error("dissolution: needs a fluid (fluid: {plugin: wcsph, ...})");
    const auto* solids = sim.shared<geometry::SolidSet>();
    if (!solids || solids->solids.empty())
      throw Error("dissolution: the scene has no solids to dissolve (add a 'solids:' section)");
    settings_.h = fluid->support_radius;
    settings_.rest_density = fluid->rest_density;
    ParticleSet& ps = sim.particles();
    ps.add_field<Real>("excitation", "J", true, "excitation energy E_s (Eq. 2)");
    ps.add_field<Real>("activation_energy", "J", true, "activation energy E0");
    const auto body = ps.download(columns::body);
    const auto volume_mass = ps.download(sph::columns::volume_mass);
    const auto phase = ps.download(columns::phase);
    std::vector<Real> e0(body.size(), std::numeric_limits<Real>::infinity());
    for (std::size_t i = 0; i < body.size(); ++i) {
      if (phase[i] != phase::solid || body[i] < 0) continue;
      const double own = solid_activation_energy(solids->solids[std::size_t(body[i])]);
      e0[i] = Real(own > 0         ? own
                   : specific_ > 0 ? specific_ * double(volume_mass[i])
                                   : activation_);
    }
    apply_layers(sim, *solids, body, phase, volume_mass, e0);
    ps.upload("activation_energy", e0);
    // The shared path: E_s past E0 at the surface -> fluid (solvo/sph/phase_change.hpp).
    phase_change_.setup(
        sim, {"excitation", "activation_energy", "dissolved_at",
              "time a particle dissolved; -1: never", settings_.exposure, exposure_support_});
    const bool in_fluid = excitation_pass_ == "fluid" ||
                          (excitation_pass_ == "auto" && sim.backend().kind() == BackendKind::cuda);
    if (in_fluid && sim.extension_offered<sph::ExcitationRequest>()) {
      ps.add_field<Real>("excitation_sum", "J/kg", false,
                         "Eq. 2's sum over the fluid of this step, from the fluid's force pass");
      sim.extend("dissolution",
                 sph::ExcitationRequest{"excitation_sum", settings_.excitation, &motion_});
      fluid_sums_ = true;
    }
    sim.schedule(
        Stage::phenomena, "dissolution", [this](Simulation& s) { step(s); },
        {fluid_sums_
             ? std::vector<std::string>{"phase", "volume_mass", "excitation_sum", "position",
                                        "mass", "body", "solid_mass", "activation_energy"}
             : std::vector<std::string>{"position", "velocity", "phase", "body", "mass", "density",
                                        "volume_mass", "solid_mass", "activation_energy"},
         {"excitation", "phase", "body", "mass", "dissolved_at", "solid_fraction"}});
    std::vector<std::string> names;
    for (const auto& s : solids->solids) names.push_back(s.name);
    log_ = DissolutionLog(
        log_name_.empty()
            ? ""
            : (std::filesystem::path(sim.run_info().output_folder) / log_name_).string(),
        names);
    sim.schedule(Stage::output, "dissolution",
                 [this](Simulation& s) {
                   // phi_s of every solid particle for the exported column (the steps compute it
                   // only where the exposure rule asks).
                   phase_change_.update_solid_fraction(s);
                   log_.record(s.particles(), s.time());
                 },
                 {{"position", "phase", "mass", "body"}, {"solid_fraction"}});
  }

  void save_state(const Simulation& sim, State& state) const override {
    sph::save_phenomenon_state(sim, phase_change_, log_, state);
  }
  void measure(const Simulation& sim, std::map<std::string, double>& out) const override {
    out["remaining_fraction"] = phase_change_.remaining_solid_fraction(sim);
  }
  void restore_state(Simulation& sim, const State& state) override {
    sph::restore_phenomenon_state(sim, phase_change_, log_, state);
    update_motion(sim);  // the next force pass sees the bodies' spin, as it would have
  }

 private:
  /// The solid's own E0 (its `activation_energy` key), 0 when it sets none.
  static double solid_activation_energy(const geometry::SolidInfo& solid) {
    const Parameters* m = solid.material_of("dissolution");
    return m ? m->real("activation_energy") : 0.0;
  }
  /// Strata: each solid's `layers`, in order, set E0 of the particles in their region (the
  /// later layer wins where regions overlap); a layer whose region holds no particle of its
  /// solid is a warning naming it. Regions are tested at the particles' start positions.
  static void apply_layers(Simulation& sim, const geometry::SolidSet& solids,
                           const std::vector<std::int32_t>& body,
                           const std::vector<std::int32_t>& phase,
                           const std::vector<Real>& volume_mass, std::vector<Real>& e0) {
    bool any = false;
    for (const auto& solid : solids.solids)
      if (const Parameters* m = solid.material_of("dissolution"); m && !m->blocks("layers").empty())
        any = true;
    if (!any) return;
    const auto position = sim.particles().download(columns::position);
    for (const geometry::SolidInfo& solid : solids.solids) {
      const Parameters* m = solid.material_of("dissolution");
      if (!m) continue;
      for (const Parameters& layer : m->blocks("layers")) {
        const geometry::ShapePtr shape = geometry::shape_parameter(layer, "shape");
        const auto height = layer.interval("height");
        const auto depth = layer.interval("depth");
        const double absolute = layer.real("activation_energy");
        const double specific = layer.real("specific_activation_energy");
        const bool is_specific = layer.given("specific_activation_energy");
        std::int64_t inside = 0;
        for (std::size_t i = 0; i < body.size(); ++i) {
          if (phase[i] != phase::solid || body[i] != solid.body) continue;
          const geometry::Vec3d x{double(position[i].x), double(position[i].y),
                                  double(position[i].z)};
          bool in = false;
          if (shape) {
            in = shape->distance(x) <= 0;
          } else if (height) {
            in = (*height)[0] <= x.y && x.y <= (*height)[1];
          } else if (depth) {
            const double d = -solid.shape->distance(x);
            in = (*depth)[0] <= d && d <= (*depth)[1];
          }
          if (!in) continue;
          ++inside;
          e0[i] = Real(is_specific ? specific * double(volume_mass[i]) : absolute);
        }
        if (inside == 0)
          sim.warn(layer.where() + ": dissolution: layer '" + layer.string("name") +
                   "' of solid '" + solid.name + "' contains no particle of its solid");
      }
    }
  }
  void step(Simulation& sim) {
    ParticleSet& ps = sim.particles();
    const Views v = views_of(ps);
    update_motion(sim);
    if (fluid_sums_)
      SOLVO_RUN_KERNEL(sim.backend(), dissolution_fold_sums, v,
                       ps.field<Real>("excitation_sum").data);
    else
      gather_excitation(sim.backend(), sim.grid(), v, settings_, motion_, fluid_cells_);
    phase_change_.detach(sim);
  }
  /// The bodies' spin after this step's integration: for this step's own pass, or for the
  /// next step's force pass, which sees the state this step's integration left. Spinning
  /// bodies publish omega and centre; fixed ones have none.
  void update_motion(Simulation& sim) {
    motion_ = {nullptr, nullptr, 0};
    if (!spin_) return;
    if (const auto* m = sim.shared<sph::BodyMotionSet>(); m && !m->omega.empty()) {
      omega_.upload(sim.backend(), m->omega);  // no allocation once large enough
      centre_.upload(sim.backend(), m->centre);
      motion_ = {omega_.data(), centre_.data(), int(m->omega.size())};
    }
  }

  double activation_, specific_;
  Settings settings_;
  double exposure_support_;
  bool spin_;
  std::string excitation_pass_;  ///< auto, fluid or own
  bool fluid_sums_ = false;      ///< the fluid's force pass sums Eq. 2 (sph::ExcitationRequest)
  BodyMotion motion_{nullptr, nullptr, 0};
  std::string log_name_;
  DissolutionLog log_{"", {}};
  Buffer<Vec3> omega_, centre_;
  Buffer<std::uint8_t> fluid_cells_;  ///< per grid cell: does it hold fluid (excitation pass)
  sph::PhaseChange phase_change_;
};

}  // namespace solvo::dissolution

SOLVO_REGISTER_PLUGIN(phenomenon, dissolution, solvo::dissolution::Dissolution)
