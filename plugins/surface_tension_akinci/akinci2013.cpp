// akinci2013: surface tension and adhesion (Akinci, Akinci & Teschner 2013, "Versatile
// surface tension and adhesion for SPH fluids"): cohesion between fluid particles with the
// paper's spline (eq. 1-2), a curvature term from surface normals (eq. 4-5) that minimises
// the surface, both symmetrised with K_ij = 2 rho0 / (rho_i + rho_j) (eq. 6), and adhesion
// of fluid to boundary particles (eq. 7-8). It runs in the forces stage after the fluid
// solver and adds to the fluid's accelerations; the normals are exported.
#include "akinci2013_kernels.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"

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
  }

  explicit Akinci2013(const Parameters& p)
      : gamma_(Real(p.real("surface_tension"))), beta_(Real(p.real("adhesion"))) {}

  void setup(Simulation& sim) override {
    const sph::Settings* sph = sim.shared<sph::Settings>();
    if (!sph)
      throw Error("akinci2013: needs a fluid plugin (fluid: {plugin: wcsph, ...}) before it");
    coefficients_ = {sph->support_radius, sph->rest_density, gamma_, beta_, sph->kernel};
    sim.particles().add_field<Vec3>("surface_normal", "1", true,
                                    "Akinci 2013 surface normal h sum m/rho grad W");
    sim.schedule(Stage::forces, "akinci2013", [this](Simulation& s) {
      ParticleSet& ps = s.particles();
      const Views v{ps.field<Vec3>("position").data,
                    ps.field<Vec3>("acceleration").data,
                    ps.field<std::int32_t>("phase").data,
                    ps.field<Real>("mass").data,
                    ps.field<Real>("density").data,
                    ps.field<Vec3>("surface_normal").data,
                    ps.size()};
      SOLVO_RUN_KERNEL(s.backend(), akinci2013_normals, s.grid().view(), v, coefficients_);
      SOLVO_RUN_KERNEL(s.backend(), akinci2013_forces, s.grid().view(), v, coefficients_);
    });
  }

 private:
  Real gamma_, beta_;
  Coefficients coefficients_{};
};

}  // namespace solvo::akinci2013

SOLVO_REGISTER_PLUGIN(phenomenon, akinci2013, solvo::akinci2013::Akinci2013)
