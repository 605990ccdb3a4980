// drag: linear drag towards rest, dv/dt = -v / tau, integrated exactly
// (v <- v exp(-dt / tau)) in the phenomena stage. Adds the exported column `speed`.
// A template for new phenomenon plugins: copy this folder, rename, and edit.
//
// | key             | type | default | unit | doc                              |
// |-----------------|------|---------|------|----------------------------------|
// | relaxation_time | real | 1       | s    | tau: the time to slow down by e  |
#include <cmath>

#include "drag_kernels.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"

namespace drag {

class Drag final : public solvo::Plugin {
 public:
  static constexpr const char* doc = "linear drag towards rest, dv/dt = -v / tau (template plugin)";

  static void declare(solvo::Schema& s) {
    s.real("relaxation_time", 1.0, "s", "tau: velocities shrink by a factor e in this time")
        .positive();
  }

  explicit Drag(const solvo::Parameters& p) : tau_(p.real("relaxation_time")) {}

  void setup(solvo::Simulation& sim) override {
    sim.particles().add_field<solvo::Real>("speed", "m/s", true, "particle speed |v|");
    sim.schedule(solvo::Stage::phenomena, "drag", [this](solvo::Simulation& s) {
      auto& ps = s.particles();
      SOLVO_RUN_KERNEL(s.backend(), drag_step, ps.field<solvo::Vec3>("velocity"),
                       ps.field<solvo::Real>("speed"), solvo::Real(std::exp(-s.dt() / tau_)));
    });
  }

 private:
  double tau_;
};

}  // namespace drag

SOLVO_REGISTER_PLUGIN(phenomenon, drag, drag::Drag)
