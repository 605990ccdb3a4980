// akinci2013: surface tension and adhesion (Akinci, Akinci & Teschner 2013, "Versatile
// surface tension and adhesion for SPH fluids"): cohesion between fluid particles with the
// paper's spline (eq. 1-2), a curvature term from surface normals (eq. 4-5) that minimises
// the surface, both symmetrised with K_ij = 2 rho0 / (rho_i + rho_j) (eq. 6), and adhesion
// of fluid to boundary particles (eq. 7-8). It runs in the forces stage after the fluid
// solver and adds to the fluid's accelerations; the normals are exported. A fluid solver that
// publishes sph::SurfaceNormalRequest (wcsph) sums the normals in its own force pass, from
// the gradients it computes anyway; for any other, this plugin sums them in a pass of its own.
#include "akinci2013_kernels.hpp"
#include "akinci2013_views.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"
#include "solvo/sph/surface_normal.hpp"
#include "solvo/sph/surface_tension.hpp"

namespace solvo::akinci2013 {

class Akinci2013 final : public Plugin {
 public:
  static constexpr const char* doc =
      "surface tension (cohesion + curvature) and adhesion of Akinci et al. 2013";

  static void declare(Schema& s) {
    s.real("surface_tension", 1.0, "1", "gamma: strength of cohesion and curvature (eq. 1, 4)")
        .at_least(0);
    s.real("adhesion", 0.0, "1", "beta: attraction of fluid to boundary particles (eq. 7)")
        .at_least(0);
    s.boolean("in_fluid_pass", true,
              "add the forces in the fluid solver's force pass where it can (wcsph), from the "
              "surface normals of the previous step: one neighbour pass fewer per step; "
              "false: a pass of their own after the fluid's, with this step's normals");
  }

  explicit Akinci2013(const Parameters& p)
      : gamma_(Real(p.real("surface_tension"))),
        beta_(Real(p.real("adhesion"))),
        in_fluid_pass_(p.boolean("in_fluid_pass")) {}

  void setup(Simulation& sim) override {
    const sph::Settings* sph = sim.shared<sph::Settings>();
    if (!sph)
      throw Error("akinci2013: needs a fluid plugin (fluid: {plugin: wcsph, ...}) before it");
    coefficients_ = {sph->support_radius, sph->rest_density, gamma_, beta_, sph->kernel};
    sim.particles().add_field(sph::columns::surface_normal, "1", true,
                              "Akinci 2013 surface normal h sum m/rho grad W");
    if (in_fluid_pass_ && sim.extension_offered<sph::SurfaceTensionRequest>()) {
      // The fluid's force pass reads the previous step's normals and writes this step's;
      // they are kept here for the next step (zero before the first: no curvature term).
      sim.particles().add_field(sph::columns::surface_normal_previous, "1", false,
                                "surface normal of the previous step");
      sim.extend("akinci2013", sph::SurfaceTensionRequest{
                                   "surface_normal", "surface_normal_previous", gamma_, beta_});
      sim.schedule(Stage::forces, "akinci2013",
                   [](Simulation& s) {
                     ParticleSet& ps = s.particles();
                     s.backend().copy(ps.field(sph::columns::surface_normal_previous).data,
                                      ps.field(sph::columns::surface_normal).data,
                                      sizeof(Vec3) * ps.size());
                   },
                   {{"surface_normal"}, {"surface_normal_previous"}});
      return;
    }
    fluid_sums_normals_ = sim.extension_offered<sph::SurfaceNormalRequest>();
    if (const auto* shared = sim.shared<sph::FluidNeighbours>()) fluid_neighbours_ = shared->list;
    if (fluid_sums_normals_) sim.extend("akinci2013", sph::SurfaceNormalRequest{"surface_normal"});
    sim.schedule(
        Stage::forces, "akinci2013",
        [this](Simulation& s) {
          const Views v = views_of(s.particles());
          if (!fluid_sums_normals_)
            SOLVO_RUN_KERNEL(s.backend(), akinci2013_normals, s.grid().view(), v, coefficients_);
          const NeighbourListView list =
              fluid_neighbours_ ? *fluid_neighbours_ : NeighbourListView{};
          SOLVO_RUN_KERNEL(s.backend(), akinci2013_forces, s.grid().view(), list, v, coefficients_);
        },
        {{"position", "phase", "mass", "density"}, {"surface_normal", "acceleration"}});
  }

 private:
  Real gamma_, beta_;
  bool in_fluid_pass_;
  Coefficients coefficients_{};
  bool fluid_sums_normals_ = false;  ///< the fluid's force pass fills surface_normal
  const NeighbourListView* fluid_neighbours_ = nullptr;  ///< the fluid's, if it keeps one
};

}  // namespace solvo::akinci2013

SOLVO_REGISTER_PLUGIN(phenomenon, akinci2013, solvo::akinci2013::Akinci2013)
