// sph: SPH-based blue-noise sampling (Jiang, Zhou, Wang, Southern & Zhang 2015, "Blue noise
// sampling using an SPH-based method"), the sampler the paper uses for solids (section 5):
// N particles start uniformly at random inside the shape and relax under an SPH pressure
// force towards uniform density, confined by the SDF (sph_sampling.hpp has the model).
// Runs on the simulation's backend with the same kernels everywhere.
//
// | key            | type    | default | unit | doc                                         |
// |----------------|---------|---------|------|---------------------------------------------|
// | seed           | integer | 1       |      | seed of the initial random positions        |
// | iterations     | integer | 80      |      | relaxation steps                            |
// | support_factor | real    | 1.8     | 1    | kernel support in spacings                  |
// | time_step      | real    | 0.8     | 1    | pseudo time step, in spacing / c            |
// | damping        | real    | 0.8     | 1    | velocity kept per step                      |
// | gamma          | real    | 7       | 1    | exponent of the equation of state           |
// | repulsion      | real    | 0.2     | 1    | short-range anti-clumping term (Monaghan)   |
// | surface_depth  | real    | 0.5     | 1    | least depth of a particle, in spacings      |
//
// Defaults measured on the Stanford bunny at 22 000 samples (docs/sampling.md).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "solvo/geometry/sampler.hpp"
#include "solvo/geometry/uniform_points.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/particle_set.hpp"
#include "solvo/registry.hpp"
#include "solvo/sph/columns.hpp"
#include "sph_sampling_kernels.hpp"

namespace solvo::sampler_sph {

WallTable make_wall_table(double H) {
  // A(s) = integral over the plane z = s of W(|y|): rings of radius q around the foot.
  const sph::CubicSpline W{Real(H)};
  WallTable t{};
  const int rings = 400;
  for (int i = 0; i < WallTable::bins; ++i) {
    const double s = H * i / (WallTable::bins - 1);
    const double qmax = std::sqrt(std::max(0.0, H * H - s * s));
    double a = 0;
    for (int k = 0; k < rings; ++k) {
      const double q = (k + 0.5) * qmax / rings;
      a += double(W.W(Real(s * s + q * q))) * 2 * 3.14159265358979323846 * q * (qmax / rings);
    }
    t.A[i] = Real(a);
  }
  // F(s) = integral from s to H of A (trapezoid rule, from the far end).
  t.F[WallTable::bins - 1] = 0;
  const double ds = H / (WallTable::bins - 1);
  for (int i = WallTable::bins - 2; i >= 0; --i)
    t.F[i] = Real(double(t.F[i + 1]) + 0.5 * ds * (double(t.A[i]) + double(t.A[i + 1])));
  return t;
}

class SphSampler final : public geometry::Sampler {
 public:
  static constexpr const char* doc =
      "SPH blue-noise sampling (Jiang et al. 2015): random start relaxed to uniform density";
  static void declare(Schema& s) {
    s.integer("seed", 1, "seed of the initial random positions").at_least(0);
    s.integer("iterations", 80, "relaxation steps").range(0, 100000);
    s.real("support_factor", 1.8, "1", "kernel support radius in particle spacings").range(1.5, 4);
    s.real("time_step", 0.8, "1", "pseudo time step in units of spacing / c").positive();
    s.real("damping", 0.8, "1", "fraction of the velocity kept each step").range(0, 0.99);
    s.real("gamma", 7.0, "1",
           "exponent of the equation of state p ~ rho^gamma: 1 an ideal gas, larger values "
           "penalise density deviations more")
        .range(1, 7);
    s.real("repulsion", 0.2, "1",
           "strength of the short-range repulsion against clumping (Monaghan 2000), "
           "relative to the pressure")
        .range(0, 10);
    s.real("surface_depth", 0.5, "1",
           "least depth of a particle below the surface, in spacings (0.5: the outermost "
           "layer of a packing whose cells end at the surface)")
        .range(0, 2);
  }
  explicit SphSampler(const Parameters& p)
      : seed_(std::uint64_t(p.integer("seed"))),
        iterations_(int(p.integer("iterations"))),
        support_factor_(p.real("support_factor")),
        time_step_(p.real("time_step")),
        damping_(p.real("damping")),
        surface_depth_(p.real("surface_depth")),
        repulsion_(p.real("repulsion")),
        gamma_(p.real("gamma")) {}

  std::vector<Vec3> sample(const geometry::SamplingTask& task) override {
    Backend& backend = *task.backend;
    const geometry::SdfGrid& sdf = *task.sdf;
    // The spacing the count implies, so that a given count fills the volume.
    const double a = std::cbrt(task.volume / double(task.count));
    const double H = support_factor_ * a;

    RelaxSettings s{};
    s.support = Real(H);
    s.n0 = Real(double(task.count) / task.volume);
    s.c2 = Real(a * a);  // c = one spacing per unit of pseudo time
    s.gamma = Real(gamma_);
    s.dt = Real(time_step_);
    s.damping = Real(damping_);
    s.max_step = Real(0.1 * a);
    s.surface_depth = Real(surface_depth_ * a);
    s.wall = make_wall_table(H);
    s.repulsion = Real(repulsion_);
    s.inv_w_spacing = Real(1) / sph::CubicSpline(Real(H)).W(Real(a * a));

    ParticleSet particles(backend);
    particles.append(task.count);
    particles.upload(columns::position, geometry::stratified_points_inside(sdf, task.count, seed_,
                                                                           -surface_depth_ * a));
    particles.add_field(sph::columns::density, "1/m^3", false);
    Buffer<Vec3> next(backend, particles.size());

    const geometry::DeviceSdf field(backend, sdf);
    const geometry::Vec3d lo = sdf.origin();
    const Vec3 box_lo{Real(lo.x), Real(lo.y), Real(lo.z)};
    const Vec3 box_hi{Real(lo.x + sdf.cell() * (sdf.nodes(0) - 1)),
                      Real(lo.y + sdf.cell() * (sdf.nodes(1) - 1)),
                      Real(lo.z + sdf.cell() * (sdf.nodes(2) - 1))};
    NeighbourGrid grid(backend, box_lo, box_hi, Real(H), 2);
    for (int it = 0; it < iterations_; ++it) {
      // Annealing: the step shrinks linearly to half, and the last fifth forgets its
      // velocity (steepest descent), so that the particles come to rest, not mid-swing.
      s.dt = Real(time_step_ * (1.0 - 0.5 * it / std::max(1, iterations_ - 1)));
      s.damping = it < iterations_ - iterations_ / 5 ? Real(damping_) : Real(0);
      // The short-range repulsion parts clumps first; it fades out over the second half,
      // where the pressure alone evens out the density.
      const double fade = std::clamp(2.0 - 2.0 * it / std::max(1, iterations_ - 1), 0.0, 1.0);
      s.repulsion = Real(repulsion_ * fade);
      grid.build(particles);
      const View<Vec3> x = particles.field(columns::position);
      const View<Real> rho = particles.field(sph::columns::density);
      SOLVO_RUN_KERNEL(backend, sph_sampling_density, grid.view(), x, field.view(), s, rho);
      SOLVO_RUN_KERNEL(backend, sph_sampling_step, grid.view(), x,
                       particles.field(columns::velocity), rho, field.view(), s, next.view());
      backend.copy(x.data, next.data(), std::size_t(x.size) * sizeof(Vec3));
    }
    return particles.download(columns::position);
  }

  std::string key() const override {
    std::ostringstream k;
    k.precision(17);
    k << "sph(" << seed_ << "," << iterations_ << "," << support_factor_ << "," << time_step_ << ","
      << damping_ << "," << surface_depth_ << "," << repulsion_ << "," << gamma_ << ")";
    return k.str();
  }

 private:
  std::uint64_t seed_;
  int iterations_;
  double support_factor_, time_step_, damping_, surface_depth_, repulsion_, gamma_;
};

}  // namespace solvo::sampler_sph

SOLVO_REGISTER_PLUGIN(sampler, sph, solvo::sampler_sph::SphSampler)
