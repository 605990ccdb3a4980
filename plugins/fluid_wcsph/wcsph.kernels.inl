// The weakly compressible SPH passes, written once for every backend.
#include "solvo/atomic.hpp"
#include "solvo/phase.hpp"
#include "solvo/sph/excitation.hpp"
#include "solvo/sph/kernels.hpp"
#include "solvo/sph/surface_normal.hpp"
#include "solvo/sph/surface_tension.hpp"
#include "solvo/sph/viscosity.hpp"
#include "wcsph_kernels.hpp"

SOLVO_KERNELS_BEGIN

namespace {

using wcsph::FluidParameters;
using wcsph::FluidViews;

/// Tait equation of state (Becker & Teschner 2007, eq. 7), negative pressures clamped to
/// zero so that the free surface does not clump (tensile instability).
SOLVO_HD SOLVO_INLINE Real tait(Real rho, const FluidParameters& p) {
  const Real ratio = rho / p.rest_density;
  Real r2 = ratio * ratio, r4 = r2 * r2;
  const Real powered = p.gamma == Real(7) ? r4 * r2 * ratio : pow(ratio, p.gamma);
  const Real pressure = p.stiffness * (powered - Real(1));
  return pressure > Real(0) ? pressure : Real(0);
}

template <class Kernel, class Neighbours>
struct Density {
  Neighbours neighbours;
  FluidViews f;
  FluidParameters p;
  Kernel W;
  SOLVO_HD void operator()(Index i) const {
    if (f.phase[i] != phase::fluid) return;
    Real rho = 0;
    const Real* mass = f.mass;
    const std::int32_t* ph = f.phase;
    const Kernel w = W;
    // Bubbles and sediment are dispersed phases, not part of the fluid's sums.
    neighbours(f.x, i, f.x[i], [&](Index j, Vec3, Real r2) {
      if (phase::in_sph_sums(ph[j])) rho += mass[j] * w.W(r2);
    });
    f.density[i] = rho;
    f.pressure[i] = tait(rho, p);
  }
};

/// With SurfaceNormals, the pass also sums Akinci 2013's surface normals (eq. 5) from the
/// same gradients, so that surface tension needs no neighbour pass of its own for them. With
/// SurfaceTension (and SurfaceNormals) it adds Akinci 2013's forces too, from the normals of
/// the previous step: surface tension then needs no neighbour pass at all. With
/// f.excitation_sums it adds Eq. 2's term of each solid neighbour to that neighbour's sum, so
/// that dissolution needs no neighbour pass of its own either.
template <class Gradient, bool SurfaceNormals, bool SurfaceTension, class Neighbours>
struct Forces {
  Neighbours neighbours;
  FluidViews f;
  FluidParameters p;
  Gradient G;
  sph::ViscosityLaplacian L;
  sph::SurfaceTension S;
  sph::Excitation E;
  SOLVO_HD void operator()(Index i) const {
    if (f.phase[i] != phase::fluid) return;
    const Vec3 xi = f.x[i], vi = f.v[i];
    const Real rhoi = f.density[i], p_i = f.pressure[i], pi_rho2 = p_i / (rhoi * rhoi);
    const Real h = p.h, eps = Real(0.01) * h * h;
    Vec3 a = p.gravity;
    const FluidViews fv = f;
    const Gradient g = G;
    const sph::ViscosityLaplacian lap = L;
    const FluidParameters pp = p;
    const sph::WallPressureModel::ForParticle wall = p.wall_pressure.at(p_i, rhoi);
    sph::SurfaceNormalSum normal;
    const sph::SurfaceTension st = S;
    sph::SurfaceTensionSum tension;
    Vec3 ni{0, 0, 0};
    if constexpr (SurfaceTension) ni = fv.previous_normal[i];
    const sph::Excitation excitation = E;
    const Real mi_rhoi = fv.excitation_sums ? fv.mass[i] / rhoi : Real(0);  // Eq. 2's m_f / rho_f
    neighbours(fv.x, i, xi, [&](Index j, Vec3 xij, Real r2) {
      if (j == i || !phase::in_sph_sums(fv.phase[j])) return;  // bubbles, sediment: not in it
      const Real r = sqrt(r2);
      const Vec3 grad = g.grad(xij, r);
      const Vec3 vij = vi - fv.v[j];
      const Real vx = dot(vij, xij);
      if (fv.phase[j] == phase::fluid) {
        const Real rhoj = fv.density[j];
        const Real mj = fv.mass[j];
        if constexpr (SurfaceNormals) normal.add(mj, rhoj, grad);
        if constexpr (SurfaceTension)
          if (r > Real(0)) tension.add_fluid(st, rhoi, rhoj, mj, xij, r, ni, fv.previous_normal[j]);
        // Symmetric pressure term (momentum conserving).
        a -= (mj * (pi_rho2 + fv.pressure[j] / (rhoj * rhoj))) * grad;
        if (pp.viscosity == wcsph::ViscosityKind::artificial) {
          // Monaghan 1992 artificial viscosity, as in Becker & Teschner 2007 eq. 11.
          if (vx < 0) {
            const Real nu = Real(2) * pp.alpha * h * pp.sound_speed / (rhoi + rhoj);
            const Real Pi = -nu * vx / (r2 + eps);
            a -= (mj * Pi) * grad;
          }
        } else if (pp.viscosity == wcsph::ViscosityKind::laminar) {
          // Laminar viscosity with the viscosity kernel's Laplacian (Müller 2003 eq. 14).
          a -= (pp.nu * mj / rhoj * lap.laplacian(r)) * vij;
        } else {
          a += sph::morris_fluid(pp.nu, mj, rhoi, rhoj, xij, grad, r2, eps, vij);
        }
      } else {
        // Akinci 2012: boundary neighbours contribute with Psi_b (stored as their mass).
        // Pressure: eq. 10 as printed (p_i / rho_i^2), or with a wall pressure p_b, mirrored
        // or extrapolated hydrostatically from the fluid particle (sph::WallPressureModel;
        // measured in docs/validation.md).
        const Real psi = fv.mass[j];
        a -= (psi * (pi_rho2 + wall.term(xij))) * grad;
        if constexpr (SurfaceTension)
          if (st.beta > Real(0) && r > Real(0)) tension.add_boundary(st, psi, xij, r);
        // Eq. 2 for solid j from fluid i: x_s - x_f = -x_ij, v_f - v_s = v_ij.
        if (fv.excitation_sums && fv.phase[j] == phase::solid)
          atomic_add(fv.excitation_sums + j,
                     excitation.term(-xij, r2, vij, pp.spin.speed(fv.body[j], fv.x[j]), mi_rhoi));
        // Morris 1997 against walls and solids: no slip (Adami et al. 2012).
        if (pp.viscosity == wcsph::ViscosityKind::morris)
          a += sph::morris_wall(pp.nu, psi, pp.rest_density, xij, grad, r2, eps, vi,
                                sph::mirrored_wall_velocity(fv.wall_velocity, fv.v, j));
        // ... and friction (eq. 11) with the boundary particle's coefficient sigma.
        const Real sigma = fv.boundary_viscosity[j];
        if (sigma > Real(0) && vx < 0) {
          const Real nu = sigma * h * pp.sound_speed / (Real(2) * rhoi);
          const Real Pi = -nu * vx / (r2 + eps);
          a -= (psi * Pi) * grad;
        }
      }
    });
    if constexpr (SurfaceTension) a += tension.acceleration(st);
    f.a[i] = a;
    if constexpr (SurfaceNormals) f.surface_normal[i] = normal.normal(h);
  }
};

}  // namespace

void wcsph_density(Backend& b, GridView grid, wcsph::FluidViews f, wcsph::FluidParameters p,
                   bool record) {
  // Recording the neighbours for the force passes when there is a list and the grid was
  // built since it was recorded; reading it on the steps the grid is reused (a skin).
  // Compiled per grid topology (with_neighbours): a closed box's kernel has no periodic loop.
  const auto run = [&](auto W) {
    using Kernel = decltype(W);
    with_neighbours<true>(
        grid, f.neighbours,
        [&](auto nb) {
          parallel_for(b, f.n, Density<Kernel, decltype(nb)>{nb, f, p, W});
        },
        record);
  };
  if (p.kernel == wcsph::KernelKind::muller)
    run(sph::Poly6(p.h));
  else
    run(sph::CubicSpline(p.h));
}

namespace {
template <class Gradient, bool SurfaceNormals, bool SurfaceTension>
void run_forces_with(Backend& b, GridView grid, wcsph::FluidViews f, wcsph::FluidParameters p,
                     Gradient g) {
  const sph::ViscosityLaplacian lap(p.h);
  const sph::SurfaceTension st(p.h, p.rest_density, p.surface_tension, p.adhesion);
  const sph::Excitation ex{sph::Poly6(p.h), p.excitation};
  with_neighbours<false>(grid, f.neighbours, [&](auto nb) {
    parallel_for(
        b, f.n,
        Forces<Gradient, SurfaceNormals, SurfaceTension, decltype(nb)>{nb, f, p, g, lap, st, ex});
  });
}

template <class Gradient>
void run_forces(Backend& b, GridView grid, wcsph::FluidViews f, wcsph::FluidParameters p,
                Gradient g) {
  if (f.surface_normal && f.previous_normal)
    run_forces_with<Gradient, true, true>(b, grid, f, p, g);
  else if (f.surface_normal)
    run_forces_with<Gradient, true, false>(b, grid, f, p, g);
  else
    run_forces_with<Gradient, false, false>(b, grid, f, p, g);
}
}  // namespace

void wcsph_forces(Backend& b, GridView grid, wcsph::FluidViews f, wcsph::FluidParameters p) {
  if (p.kernel == wcsph::KernelKind::muller)
    run_forces(b, grid, f, p, sph::SpikyGradient(p.h));
  else
    run_forces(b, grid, f, p, sph::CubicSpline(p.h));
}

namespace {
/// Adami 2012 eq. 22 at boundary particle i (wcsph_wall_velocity).
template <class Kernel>
struct WallVelocity {
  GridView grid;
  FluidViews f;
  Kernel W;
  SOLVO_HD void operator()(Index i) const {
    const std::int32_t ph = f.phase[i];
    if (ph != phase::boundary && ph != phase::solid) return;
    f.wall_velocity[i] = sph::wall_fluid_velocity(grid, f.x, f.v, f.phase, i, W);
  }
};
}  // namespace

void wcsph_wall_velocity(Backend& b, GridView grid, wcsph::FluidViews f, wcsph::FluidParameters p) {
  if (p.kernel == wcsph::KernelKind::muller)
    parallel_for(b, f.n, WallVelocity<sph::Poly6>{grid, f, sph::Poly6(p.h)});
  else
    parallel_for(b, f.n, WallVelocity<sph::CubicSpline>{grid, f, sph::CubicSpline(p.h)});
}

void wcsph_integrate(Backend& b, wcsph::FluidViews f, Real dt) {
  parallel_for(
      b, f.n, SOLVO_LAMBDA(Index i) {
        if (f.phase[i] != phase::fluid) return;
        f.v[i] += dt * f.a[i];
        f.x[i] += dt * f.v[i];
      });
}

namespace {
struct CheckParticle {
  wcsph::FluidViews f;
  Vec3 lo, hi;
  SOLVO_HD wcsph::StepCheck operator()(Index i) const {
    const Index n = f.n;
    if (f.phase[i] != phase::fluid) return wcsph::StepCheck{0, 0, n};
    const Vec3 x = f.x[i], v = f.v[i];
    const bool inside = x.x >= lo.x && x.y >= lo.y && x.z >= lo.z && x.x <= hi.x && x.y <= hi.y &&
                        x.z <= hi.z;  // false for NaN too
    return wcsph::StepCheck{norm2(v), norm2(f.a[i]), isfinite(v) && inside ? n : i};
  }
};

struct CombineChecks {
  SOLVO_HD wcsph::StepCheck operator()(wcsph::StepCheck l, wcsph::StepCheck r) const {
    return {l.v2 > r.v2 ? l.v2 : r.v2, l.a2 > r.a2 ? l.a2 : r.a2,
            l.first_invalid < r.first_invalid ? l.first_invalid : r.first_invalid};
  }
};
}  // namespace

wcsph::StepCheck wcsph_check(Backend& b, wcsph::FluidViews f, Vec3 lo, Vec3 hi) {
  return transform_reduce(b, f.n, wcsph::StepCheck{0, 0, f.n}, CheckParticle{f, lo, hi},
                          CombineChecks{});
}

void wcsph_check_to(Backend& b, wcsph::FluidViews f, Vec3 lo, Vec3 hi, wcsph::StepCheck* out) {
  transform_reduce_to(b, f.n, wcsph::StepCheck{0, 0, f.n}, CheckParticle{f, lo, hi},
                      CombineChecks{}, out);
}

SOLVO_KERNELS_END
