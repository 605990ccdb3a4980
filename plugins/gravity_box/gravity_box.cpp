// gravity_box: particles under gravity in a box container, bouncing off its walls with a
// coefficient of restitution. The first physics plugin; it proves the pipeline (scene ->
// plugin -> kernel on every backend -> output) against the analytic free-fall trajectory.
//
// | key              | type | default        | unit   | doc                                  |
// |------------------|------|----------------|--------|--------------------------------------|
// | gravity          | vec3 | [0, -9.81, 0]  | m/s^2  | gravitational acceleration           |
// | box_min, box_max | vec3 | [0,0,0],[1,1,1]| m      | container corners                    |
// | restitution      | real | 1              | 1      | wall restitution, 0 (inelastic)..1   |
// | block_min/max    | vec3 | required       | m      | block of particles placed at start   |
// | spacing          | real | required       | m      | lattice spacing of the block         |
// | initial_velocity | vec3 | [0, 0, 0]      | m/s    | velocity of the block at start       |
#include <algorithm>
#include <cmath>
#include <vector>

#include "gravity_box_kernels.hpp"
#include "solvo/columns.hpp"
#include "solvo/phase.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"

namespace solvo::gravity_box {

class GravityBox final : public Plugin {
 public:
  static constexpr const char* doc =
      "particles under gravity in a box, bouncing off the walls (exact ballistic steps)";

  static void declare(Schema& s) {
    s.vec3("gravity", std::array<double, 3>{0, -9.81, 0}, "m/s^2", "gravitational acceleration");
    s.vec3("box_min", std::array<double, 3>{0, 0, 0}, "m", "lower corner of the container");
    s.vec3("box_max", std::array<double, 3>{1, 1, 1}, "m", "upper corner of the container");
    s.real("restitution", 1.0, "1", "normal restitution at the walls: 1 elastic, 0 inelastic")
        .range(0, 1);
    s.vec3("block_min", std::nullopt, "m", "lower corner of the block of particles at start");
    s.vec3("block_max", std::nullopt, "m", "upper corner of the block of particles at start");
    s.real("spacing", std::nullopt, "m", "lattice spacing of the block").positive();
    s.vec3("initial_velocity", std::array<double, 3>{0, 0, 0}, "m/s", "velocity of the block");
  }

  explicit GravityBox(const Parameters& p)
      : motion_{p.vec3("gravity"), p.vec3("box_min"), p.vec3("box_max"),
                Real(p.real("restitution"))},
        block_min_(p.vec3("block_min")),
        block_max_(p.vec3("block_max")),
        spacing_(p.real("spacing")),
        velocity_(p.vec3("initial_velocity")) {
    for (int a = 0; a < 3; ++a) {
      if (!(at(motion_.box_min, a) < at(motion_.box_max, a)))
        throw Error("gravity_box: box_min must lie below box_max on every axis (" +
                    p.location("box_min") + ")");
      if (!(at(block_min_, a) <= at(block_max_, a)))
        throw Error("gravity_box: block_min must not exceed block_max (" + p.location("block_min") +
                    ")");
      if (at(block_min_, a) < at(motion_.box_min, a) || at(block_max_, a) > at(motion_.box_max, a))
        throw Error("gravity_box: the block [block_min, block_max] must lie inside the box (" +
                    p.location("block_min") + ")");
    }
    double count = 1;
    for (int a = 0; a < 3; ++a) count *= double(lattice_count(a));
    if (count > double(max_particles))
      throw Error("gravity_box: the block holds " + std::to_string(count) +
                  " particles at this spacing, more than " + std::to_string(max_particles) + " (" +
                  p.location("spacing") + ")");
  }

  void setup(Simulation& sim) override {
    ParticleSet& particles = sim.particles();
    const std::int64_t nx = lattice_count(0), ny = lattice_count(1), nz = lattice_count(2);
    const Index first = particles.append(nx * ny * nz);
    std::vector<Vec3> x;
    x.reserve(std::size_t(nx * ny * nz));
    for (std::int64_t k = 0; k < nz; ++k)
      for (std::int64_t j = 0; j < ny; ++j)
        for (std::int64_t i = 0; i < nx; ++i)
          x.push_back(block_min_ +
                      Vec3{Real(i * spacing_), Real(j * spacing_), Real(k * spacing_)});
    particles.upload(columns::position, x, first);
    particles.upload(columns::velocity, std::vector<Vec3>(x.size(), velocity_), first);
    particles.upload(columns::phase, std::vector<std::int32_t>(x.size(), phase::fluid), first);

    sim.schedule(Stage::integrate, "gravity_box",
                 [this](Simulation& s) {
                   ParticleSet& ps = s.particles();
                   SOLVO_RUN_KERNEL(s.backend(), gravity_box_step, ps.field(columns::position),
                                    ps.field(columns::velocity), motion_, s.dt());
                 },
                 {{"position", "velocity"}, {"position", "velocity"}});
  }

 private:
  /// Lattice points along an axis; the block corners are single precision, so a corner
  /// within 1e-4 spacings of a lattice point counts as on it.
  std::int64_t lattice_count(int axis) const {
    const double extent = double(at(block_max_, axis)) - double(at(block_min_, axis));
    return std::int64_t(std::min(std::floor(extent / spacing_ + 1e-4), 4e9)) + 1;
  }

  BoxMotion motion_;
  Vec3 block_min_, block_max_;
  double spacing_;
  Vec3 velocity_;
};

}  // namespace solvo::gravity_box

SOLVO_REGISTER_PLUGIN(phenomenon, gravity_box, solvo::gravity_box::GravityBox)
