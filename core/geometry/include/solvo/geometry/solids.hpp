#pragma once
// Solids in a scene: each is a shape sampled by a sampler plugin into particles of phase
// solid, with its own body id and volume mass (Eq. 4). The scene's `solids:` section makes
// one SolidSpec per entry; the Solids plugin samples them all at setup (after the fluid, so
// that a solid may take the fluid's spacing), removes the fluid particles they displace,
// and publishes a SolidSet for the plugins that move and dissolve them.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "solvo/geometry/sampler.hpp"
#include "solvo/geometry/shape.hpp"
#include "solvo/parameters.hpp"
#include "solvo/plugin.hpp"

namespace solvo::geometry {

struct SolidSpec {
  std::string name;
  std::string location;  ///< where the solid is declared ("scene.yaml:12:5"), for errors
  ShapePtr shape;
  std::string sampler_name;
  std::shared_ptr<Sampler> sampler;
  double spacing = 0;  ///< 0: the fluid's particle spacing
  std::int64_t count = 0;
  double density = 1000;
  double activation_energy = 0;  ///< E0 for dissolution; 0: the dissolution plugin's
  Vec3 velocity{0, 0, 0};
  std::string motion = "fixed";  ///< fixed, kinematic or dynamic (a rigid-body plugin moves it)
  Vec3 angular_velocity{0, 0, 0};
  bool cache = true;
  ShapePtr refine;            ///< non-homogeneous sampling: this part at refine_spacing
  double refine_spacing = 0;  ///< m
};

/// The scalar keys of a `solids:` entry (shape and sampler are blocks of their own).
const Schema& solid_schema();
/// The keys of a solid's `refine:` block besides its shape (non-homogeneous sampling).
const Schema& refine_schema();
/// Reads those keys into `spec` (shape and sampler are set by the caller).
void read_solid_keys(const Parameters& p, SolidSpec& spec);

/// What other plugins learn about the solids (Simulation::shared<SolidSet>()).
struct SolidInfo {
  std::string name;
  int body = 0;                  ///< the `body` column value of its particles
  std::int64_t count = 0;        ///< particles at start
  double volume = 0;             ///< m^3
  double density = 0;            ///< kg/m^3
  double spacing = 0;            ///< (V / N)^(1/3)
  double activation_energy = 0;  ///< J; 0: the dissolution plugin's
  ShapePtr shape;
  std::string motion = "fixed";
  Vec3 velocity{0, 0, 0}, angular_velocity{0, 0, 0};
};
struct SolidSet {
  std::vector<SolidInfo> solids;
};
/// The container's inner box, published by the boundary plugin (contact for rigid bodies).
struct ContainerBox {
  Vec3 lo, hi;
  bool open_top = true;
};
/// Published by a rigid-body plugin: the boundary plugin then computes the fluid's force on
/// every solid particle each step (`boundary_force`), not only at output times.
struct ReactionForcesWanted {};

/// A flag in device memory, published by the boundary plugin: a plugin that changes which
/// particles are solid or which body they belong to (dissolution, region growing) sets
/// *flag = 1, on the device or from the host; the boundary plugin then recomputes the solids'
/// volumes Psi in its next neighbours stage and clears it. Bodies are rigid, so nothing else
/// changes a solid particle's Psi, and unchanged solids cost no neighbour pass.
struct SolidsChanged {
  Index* flag = nullptr;
};

/// Rigid motion of the bodies, published by a rigid-body plugin for those that need a
/// body's spin (the v_w term of Eq. 2): omega and centre of mass, by body id.
struct BodyMotionSet {
  std::vector<Vec3> omega, centre;
};

class Solids final : public Plugin {
 public:
  using Log = std::function<void(const std::string&)>;
  /// `log` receives one line per solid (sampler, count, times, cache use).
  explicit Solids(std::vector<SolidSpec> specs, Log log = {})
      : specs_(std::move(specs)), log_(std::move(log)) {}
  void setup(Simulation& sim) override;

 private:
  std::vector<SolidSpec> specs_;
  Log log_;
};

}  // namespace solvo::geometry
