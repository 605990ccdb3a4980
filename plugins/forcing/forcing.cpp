// forcing: a body acceleration on the fluid, to keep it moving (the paper's section 8.2,
// Fig. 16: "Forces are added to the fluid to keep the fluid active"): everywhere or only
// inside a region, constant, or driving the region's mean fluid velocity towards a target,
// a' = a + (u_target - <v>) / tau, where <v> is the mean velocity of the fluid in the region
// at the start of the step.
//
// | key               | type  | default | unit   | doc                                       |
// |-------------------|-------|---------|--------|-------------------------------------------|
// | acceleration      | vec3  | 0 0 0   | m/s^2  | constant body acceleration                |
// | region            | shape | none    |        | where it acts (any shape or CSG); none:
// everywhere | | target_velocity   | vec3  | 0 0 0   | m/s    | mean velocity to drive the region's
// fluid to | | relaxation_time   | real  | 0       | s      | tau of the drive; 0: no drive |
#include <algorithm>
#include <memory>

#include "forcing_kernels.hpp"
#include "solvo/error.hpp"
#include "solvo/geometry/sdf_grid.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"
#include "solvo/sph/settings.hpp"

namespace solvo::forcing {

class Forcing final : public Plugin {
 public:
  static constexpr const char* doc =
      "a body acceleration on the fluid, everywhere or in a region, constant or driving the "
      "region's mean velocity to a target (keeps a river or agitated water moving)";
  static void declare(Schema& s) {
    s.vec3("acceleration", std::array<double, 3>{0, 0, 0}, "m/s^2",
           "constant body acceleration added to the fluid's");
    s.shape("region", false,
            "where the forcing acts, any shape or CSG a solid takes; left out: everywhere");
    s.vec3("target_velocity", std::array<double, 3>{0, 0, 0}, "m/s",
           "mean velocity of the fluid in the region that the drive keeps (with "
           "relaxation_time)");
    s.real("relaxation_time", 0.0, "s",
           "tau of the drive a = (target_velocity - mean velocity) / tau; 0: no drive")
        .at_least(0);
  }
  explicit Forcing(const Parameters& p)
      : acceleration_(p.vec3("acceleration")),
        target_(p.vec3("target_velocity")),
        tau_(p.real("relaxation_time")),
        shape_(geometry::shape_parameter(p, "region")) {
    if (tau_ == 0 && norm(target_) > 0)
      throw Error("forcing: a target_velocity needs a relaxation_time > 0 (" +
                  p.location("target_velocity") + ")");
  }

  void setup(Simulation& sim) override {
    const auto* fluid = sim.shared<sph::Settings>();
    if (!fluid) throw Error("forcing: needs a fluid (fluid: {plugin: wcsph, ...}) before it");
    if (shape_) {
      // The region's SDF on a grid of half the fluid's spacing: its boundary is placed to
      // well within a particle.
      const double cell = 0.5 * std::max(sim.particle_spacing(), 1e-6);
      sdf_ = std::make_unique<geometry::DeviceSdf>(
          sim.backend(), geometry::SdfGrid::evaluate(*shape_, cell, 2 * cell));
      region_ = {false, sdf_->view()};
    }
    sim.schedule(Stage::forces, "forcing", [this](Simulation& s) { step(s); },
                 {{"position", "velocity", "phase"}, {"acceleration"}});
  }

 private:
  void step(Simulation& sim) {
    ParticleSet& ps = sim.particles();
    const Views v{ps.field(columns::position).data, ps.field(columns::velocity).data,
                  ps.field(sph::columns::acceleration).data, ps.field(columns::phase).data,
                  ps.size()};
    Vec3 a = acceleration_;
    if (tau_ > 0) {
      const Index count = SOLVO_RUN_KERNEL(sim.backend(), forcing_count, v, region_);
      if (count > 0) {
        const Vec3 mean = Real(1) / Real(count) *
                          SOLVO_RUN_KERNEL(sim.backend(), forcing_velocity_sum, v, region_);
        a += Real(1 / tau_) * (target_ - mean);
      }
    }
    SOLVO_RUN_KERNEL(sim.backend(), forcing_accelerate, v, region_, a);
  }

  Vec3 acceleration_, target_;
  double tau_;
  geometry::ShapePtr shape_;
  std::unique_ptr<geometry::DeviceSdf> sdf_;
  Region region_{};
};

}  // namespace solvo::forcing

SOLVO_REGISTER_PLUGIN(phenomenon, forcing, solvo::forcing::Forcing)
