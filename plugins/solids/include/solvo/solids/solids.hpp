#pragma once
// Solids in a scene: each is a shape sampled by a sampler plugin into particles of phase
// solid, with its own body id and volume mass (Eq. 4). The scene's `solids:` section makes
// one SolidSpec per entry; the Solids plugin samples them all at setup (after the fluid, so
// that a solid may take the fluid's spacing), removes the fluid particles they displace,
// and publishes a geometry::SolidSet for the plugins that move and dissolve them.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "solvo/geometry/sampler.hpp"
#include "solvo/geometry/shape.hpp"
#include "solvo/geometry/solid_set.hpp"
#include "solvo/parameters.hpp"
#include "solvo/plugin.hpp"

namespace solvo::solids {

using geometry::Sampler;
using geometry::ShapePtr;

struct SolidSpec {
  std::string name;
  std::string location;  ///< where the solid is declared ("scene.yaml:12:5"), for errors
  ShapePtr shape;
  std::string sampler_name;
  std::shared_ptr<Sampler> sampler;
  double spacing = 0;  ///< 0: the fluid's particle spacing
  std::int64_t count = 0;
  double density = 1000;
  Vec3 velocity{0, 0, 0};
  std::string motion = "fixed";  ///< fixed, kinematic or dynamic (a rigid-body plugin moves it)
  Vec3 angular_velocity{0, 0, 0};
  bool cache = true;
  ShapePtr refine;            ///< non-homogeneous sampling: this part at refine_spacing
  double refine_spacing = 0;  ///< m
  /// Keys that plugins declared for solids (Plugin::declare_solid), by plugin name.
  std::map<std::string, Parameters> material;
};

/// The scalar keys of a `solids:` entry (shape and sampler are blocks of their own).
const Schema& solid_schema();
/// The keys of a solid's `refine:` block besides its shape (non-homogeneous sampling).
const Schema& refine_schema();
/// Reads those keys into `spec` (shape and sampler are set by the caller).
void read_solid_keys(const Parameters& p, SolidSpec& spec);

class Solids final : public Plugin {
 public:
  using Log = std::function<void(const std::string&)>;
  /// `log` receives one line per solid (sampler, count, times, cache use).
  explicit Solids(std::vector<SolidSpec> specs, Log log = {})
      : specs_(std::move(specs)), log_(std::move(log)) {}
  void setup(Simulation& sim) override;
  /// The solids as the scene declared them (solvo sweep measures their surface areas).
  const std::vector<SolidSpec>& specs() const { return specs_; }

 private:
  std::vector<SolidSpec> specs_;
  Log log_;
};

}  // namespace solvo::solids
