// The divergence-free SPH passes (Bender & Koschier 2015, 2017), written once for every backend.
//
// Notation: k_i = kappa_i / rho_i, the stiffness of Bender & Koschier 2017 eq. 9 over rho_i,
// so that the pressure acceleration is -sum_j m_j (k_i + k_j) grad W_ij: k_i plays the part of
// p_i / rho_i^2 in the symmetric SPH pressure term, and p_i = rho_i^2 k_i is the pressure
// equivalent this plugin stores in `pressure` (for the walls' reaction, akinci2012).
#include "dfsph_kernels.hpp"
#include "solvo/phase.hpp"
#include "solvo/sph/kernels.hpp"
#include "solvo/sph/viscosity.hpp"

SOLVO_KERNELS_BEGIN

namespace {

using dfsph::FluidParameters;
using dfsph::FluidViews;
using dfsph::Solve;

/// The gradient of Müller 2003's poly6 (eq. 20): grad W = -945 / (32 pi h^9) (h^2 - r^2)^2 x,
/// the gradient of the kernel the density is summed with, for the density predictions
/// (D rho / Dt = sum m v_ij . grad W must be the rate of change of that sum).
struct Poly6Gradient {
  Real h2, factor;
  SOLVO_HD explicit Poly6Gradient(Real h)
      : h2(h * h), factor(Real(-945) / (Real(32) * sph::pi * h * h * h * h * h * h * h * h * h)) {}
  SOLVO_HD Vec3 grad(Vec3 x, Real r) const {
    const Real r2 = r * r;
    if (r2 >= h2) return {0, 0, 0};
    const Real d = h2 - r2;
    return (factor * d * d) * x;
  }
};

/// The kernel set of one `kernel` choice: W for densities, Gd (its gradient) for density
/// predictions, Gp for pressure and viscosity (Müller: spiky; cubic spline: its own gradient).
template <class W_, class Gd_, class Gp_>
struct Kernels {
  W_ W;
  Gd_ Gd;
  Gp_ Gp;
};
using MullerKernels = Kernels<sph::Poly6, Poly6Gradient, sph::SpikyGradient>;
using SplineKernels = Kernels<sph::CubicSpline, sph::CubicSpline, sph::CubicSpline>;

SOLVO_HD SOLVO_INLINE bool is_boundary(std::int32_t ph) {
  return ph != phase::fluid && ph != phase::bubble;
}

/// Density (Akinci 2012 eq. 6) and alpha_i / rho_i (Bender & Koschier 2017 eq. 11, with the
/// boundary neighbours in the gradient sums only, as SPlisHSPlasH does, and the kernel pair
/// Gd . Gp where they differ): 1 / (S_d . S_p + sum_f m_j^2 Gd_ij . Gp_ij), S_d = sum_all
/// m_j Gd_ij, S_p = sum_all m_j Gp_ij (boundary neighbours with m_j = Psi_b). In the same
/// pass, the divergence-free solve's first error, (D rho_i / Dt)^+ from the velocities the
/// last step left (what its warm start needs; Predict's divergence error, one pass fewer).
template <class K, class Neighbours>
struct Density {
  Neighbours neighbours;
  FluidViews f;
  FluidParameters p;
  K k;
  SOLVO_HD void operator()(Index i) const {
    if (f.phase[i] != phase::fluid) return;
    const FluidViews fv = f;
    const K kk = k;
    const Vec3 vi = fv.v[i];
    Real rho = 0, self = 0, rate = 0;
    Vec3 sum_d{0, 0, 0}, sum_p{0, 0, 0};
    std::int32_t count = 0;
    neighbours(fv.x, i, fv.x[i], [&](Index j, Vec3 xij, Real r2) {
      const std::int32_t ph = fv.phase[j];
      if (ph == phase::bubble) return;
      const Real mj = fv.mass[j];
      rho += mj * kk.W.W(r2);
      ++count;
      if (j == i) return;
      const Real r = sqrt(r2);
      const Vec3 gd = mj * kk.Gd.grad(xij, r), gp = mj * kk.Gp.grad(xij, r);
      sum_d += gd;
      sum_p += gp;
      rate += dot(vi - fv.v[j], gd);
      if (ph == phase::fluid) self += dot(gd, gp);
    });
    fv.density[i] = rho;
    fv.error[i] = rate > Real(0) && count >= p.min_neighbours ? rate : Real(0);
    // With Gd != Gp (muller) S_d . S_p may fall below |S_d|^2, even below 0 where the
    // neighbourhood is not symmetric, and the Jacobi step would overshoot: at least |S_d|^2.
    const Real cross = dot(sum_d, sum_p), square = dot(sum_d, sum_d);
    const Real denominator = (cross > square ? cross : square) + self;
    fv.alpha[i] =
        denominator > Real(1e-12) * rho * rho / (p.h * p.h) ? Real(1) / denominator : Real(0);
    fv.count[i] = count;
  }
};

/// Errors of one solve and the stiffness from them (Bender & Koschier 2017 eq. 9 and 12):
/// density: e_i = (rho_i + dt sum m_j v_ij . grad W_ij - rho0)^+, k_i = e_i alpha_i / dt^2;
/// divergence: e_i = (sum m_j v_ij . grad W_ij)^+ (0 with fewer than min_neighbours),
/// k_i = e_i alpha_i / dt.
template <class K, class Neighbours>
struct Predict {
  Neighbours neighbours;
  FluidViews f;
  FluidParameters p;
  K k;
  Real dt;
  Solve solve;
  SOLVO_HD void operator()(Index i) const {
    if (f.phase[i] != phase::fluid) return;
    const FluidViews fv = f;
    const K kk = k;
    const Vec3 vi = fv.v[i];
    Real rate = 0;  // D rho_i / Dt
    neighbours(fv.x, i, fv.x[i], [&](Index j, Vec3 xij, Real r2) {
      if (j == i || fv.phase[j] == phase::bubble) return;
      rate += fv.mass[j] * dot(vi - fv.v[j], kk.Gd.grad(xij, sqrt(r2)));
    });
    Real e, stiffness;
    if (solve == Solve::density) {
      e = fv.density[i] + dt * rate - p.rest_density;
      e = e > Real(0) ? e : Real(0);
      stiffness = e * fv.alpha[i] / (dt * dt);
    } else {
      e = rate > Real(0) && fv.count[i] >= p.min_neighbours ? rate : Real(0);
      stiffness = e * fv.alpha[i] / dt;
    }
    fv.error[i] = e;
    fv.stiffness[i] = stiffness;
  }
};

/// v_i -= dt (sum_f m_j (k_i + k_j) Gp_ij + sum_b Psi_b k_i Gp_ib) (Bender & Koschier 2017
/// eq. 10 and 13 with Akinci 2012's boundary term, eq. 10: the wall pushes with p_i alone,
/// as in SPlisHSPlasH; with p_b = p_i mirrored the solve is unstable next to walls), and k_i
/// added to this step's sum.
template <class K, class Neighbours>
struct Correct {
  Neighbours neighbours;
  FluidViews f;
  FluidParameters p;
  K k;
  Real dt;
  Solve solve;
  SOLVO_HD void operator()(Index i) const {
    if (f.phase[i] != phase::fluid) return;
    const FluidViews fv = f;
    const K kk = k;
    const Real ki = fv.stiffness[i];
    Vec3 dv{0, 0, 0};
    neighbours(fv.x, i, fv.x[i], [&](Index j, Vec3 xij, Real r2) {
      if (j == i) return;
      const std::int32_t ph = fv.phase[j];
      if (ph == phase::bubble) return;
      const Vec3 g = kk.Gp.grad(xij, sqrt(r2));
      if (ph == phase::fluid)
        dv += (fv.mass[j] * (ki + fv.stiffness[j])) * g;
      else
        dv += (fv.mass[j] * ki) * g;
    });
    fv.v[i] -= dt * dv;
    if (solve == Solve::density)
      fv.kappa[i] += ki * dt * dt;
    else
      fv.kappa_v[i] += ki * dt;
  }
};

/// Gravity, viscosity and wall friction; the same terms as wcsph's force pass without the
/// pressure.
template <class K, class Neighbours>
struct Forces {
  Neighbours neighbours;
  FluidViews f;
  FluidParameters p;
  K k;
  sph::ViscosityLaplacian L;
  SOLVO_HD void operator()(Index i) const {
    if (f.phase[i] != phase::fluid) return;
    const FluidViews fv = f;
    const K kk = k;
    const sph::ViscosityLaplacian lap = L;
    const FluidParameters pp = p;
    const Vec3 vi = fv.v[i];
    const Real rhoi = fv.density[i];
    const Real h = pp.h, eps = Real(0.01) * h * h;
    Vec3 a = pp.gravity;
    neighbours(fv.x, i, fv.x[i], [&](Index j, Vec3 xij, Real r2) {
      if (j == i || fv.phase[j] == phase::bubble) return;
      const Real r = sqrt(r2);
      const Vec3 grad = kk.Gp.grad(xij, r);
      const Vec3 vij = vi - fv.v[j];
      const Real vx = dot(vij, xij);
      if (fv.phase[j] == phase::fluid) {
        const Real rhoj = fv.density[j], mj = fv.mass[j];
        if (pp.viscosity == dfsph::ViscosityKind::artificial) {
          // Monaghan 1992 (Becker & Teschner 2007 eq. 11), c the reference speed.
          if (vx < 0) {
            const Real nu = Real(2) * pp.alpha * h * pp.sound_speed / (rhoi + rhoj);
            a -= (mj * (-nu * vx / (r2 + eps))) * grad;
          }
        } else if (pp.viscosity == dfsph::ViscosityKind::laminar) {
          a -= (pp.nu * mj / rhoj * lap.laplacian(r)) * vij;  // Müller 2003 eq. 14
        } else {
          a += sph::morris_fluid(pp.nu, mj, rhoi, rhoj, xij, grad, r2, eps, vij);
        }
      } else {
        const Real psi = fv.mass[j];
        if (pp.viscosity == dfsph::ViscosityKind::morris)  // no slip (Adami 2012)
          a += sph::morris_wall(pp.nu, psi, pp.rest_density, xij, grad, r2, eps, vi,
                                sph::mirrored_wall_velocity(fv.wall_velocity, fv.v, j));
        // Akinci 2012 eq. 11: friction with the boundary particle's coefficient sigma.
        const Real sigma = fv.boundary_viscosity[j];
        if (sigma > Real(0) && vx < 0) {
          const Real nu = sigma * h * pp.sound_speed / (Real(2) * rhoi);
          a -= (psi * (-nu * vx / (r2 + eps))) * grad;
        }
      }
    });
    fv.a[i] = a;
  }
};

template <class Kernel>
struct WallVelocity {
  GridView grid;
  FluidViews f;
  Kernel W;
  SOLVO_HD void operator()(Index i) const {
    if (!is_boundary(f.phase[i])) return;
    f.wall_velocity[i] = sph::wall_fluid_velocity(grid, f.x, f.v, f.phase, i, W);
  }
};

MullerKernels muller(Real h) {
  return {sph::Poly6(h), Poly6Gradient(h), sph::SpikyGradient(h)};
}
SplineKernels spline(Real h) {
  return {sph::CubicSpline(h), sph::CubicSpline(h), sph::CubicSpline(h)};
}

/// Runs Pass<Kernels, Neighbours>{neighbours, args...} over the particles, with the kernels of
/// p.kernel and the neighbours of the list where there is one (recording it when MayRecord
/// and `record`), compiled for the grid's topology (with_neighbours).
template <template <class, class> class Pass, bool MayRecord, class... Args>
void run(Backend& b, GridView grid, const FluidViews& f, const FluidParameters& p, bool record,
         Args... args) {
  const auto with = [&](auto k) {
    using K = decltype(k);
    with_neighbours<MayRecord>(
        grid, f.neighbours,
        [&](auto nb) {
          parallel_for(b, f.n, Pass<K, decltype(nb)>{nb, f, p, k, args...});
        },
        record);
  };
  if (p.kernel == dfsph::KernelKind::muller)
    with(muller(p.h));
  else
    with(spline(p.h));
}

struct FluidError {
  FluidViews f;
  SOLVO_HD double operator()(Index i) const {
    return f.phase[i] == phase::fluid ? double(f.error[i]) : 0.0;
  }
};

struct IsFluid {
  FluidViews f;
  SOLVO_HD Index operator()(Index i) const { return f.phase[i] == phase::fluid ? 1 : 0; }
};

struct Count {
  SOLVO_HD Index operator()(Index a, Index b) const { return a + b; }
};

struct Sum {
  SOLVO_HD double operator()(double a, double b) const { return a + b; }
};

struct WarmStart {
  FluidViews f;
  Real dt;
  Solve solve;
  SOLVO_HD void operator()(Index i) const {
    if (f.phase[i] != phase::fluid) return;
    Real* sum = solve == Solve::density ? f.kappa : f.kappa_v;
    // SPlisHSPlasH's warm start: half of the last step's stiffness where the error is
    // positive, brought to this step's dt (k dt^2 and k_v dt are what carry over: with the
    // last step's k a step twice as long pushed four times too far).
    const Real scale = solve == Solve::density ? Real(1) / (dt * dt) : Real(1) / dt;
    f.stiffness[i] =
        f.error[i] > Real(0) && sum[i] > Real(0) ? Real(0.5) * sum[i] * scale : Real(0);
    sum[i] = 0;
  }
};

struct PredictVelocity {
  FluidViews f;
  Real dt;
  SOLVO_HD void operator()(Index i) const {
    if (f.phase[i] == phase::fluid) f.v[i] += dt * f.a[i];
  }
};

struct Advect {
  FluidViews f;
  Real dt;
  SOLVO_HD void operator()(Index i) const {
    if (f.phase[i] != phase::fluid) return;
    f.x[i] += dt * f.v[i];
    const Real rho = f.density[i];
    f.pressure[i] = rho * rho * (f.kappa[i] / (dt * dt) + f.kappa_v[i] / dt);
  }
};

struct CheckParticle {
  FluidViews f;
  Vec3 lo, hi;
  SOLVO_HD dfsph::StepCheck operator()(Index i) const {
    const Index n = f.n;
    if (f.phase[i] != phase::fluid) return dfsph::StepCheck{0, 0, n};
    const Vec3 x = f.x[i], v = f.v[i];
    const bool inside = x.x >= lo.x && x.y >= lo.y && x.z >= lo.z && x.x <= hi.x && x.y <= hi.y &&
                        x.z <= hi.z;  // false for NaN too
    return dfsph::StepCheck{norm2(v), norm2(f.a[i]), isfinite(v) && inside ? n : i};
  }
};

struct CombineChecks {
  SOLVO_HD dfsph::StepCheck operator()(dfsph::StepCheck l, dfsph::StepCheck r) const {
    return {l.v2 > r.v2 ? l.v2 : r.v2, l.a2 > r.a2 ? l.a2 : r.a2,
            l.first_invalid < r.first_invalid ? l.first_invalid : r.first_invalid};
  }
};

template <class K, class N>
using ForcesPass = Forces<K, N>;

}  // namespace

void dfsph_density(Backend& b, GridView grid, dfsph::FluidViews f, dfsph::FluidParameters p,
                   bool record) {
  run<Density, true>(b, grid, f, p, record);
}

void dfsph_forces(Backend& b, GridView grid, dfsph::FluidViews f, dfsph::FluidParameters p) {
  run<ForcesPass, false>(b, grid, f, p, false, sph::ViscosityLaplacian(p.h));
}

void dfsph_wall_velocity(Backend& b, GridView grid, dfsph::FluidViews f, dfsph::FluidParameters p) {
  if (p.kernel == dfsph::KernelKind::muller)
    parallel_for(b, f.n, WallVelocity<sph::Poly6>{grid, f, sph::Poly6(p.h)});
  else
    parallel_for(b, f.n, WallVelocity<sph::CubicSpline>{grid, f, sph::CubicSpline(p.h)});
}

double dfsph_predict(Backend& b, GridView grid, dfsph::FluidViews f, dfsph::FluidParameters p,
                     Real dt, dfsph::Solve solve) {
  run<Predict, false>(b, grid, f, p, false, dt, solve);
  return transform_reduce(b, f.n, 0.0, FluidError{f}, Sum{});
}

void dfsph_predict_only(Backend& b, GridView grid, dfsph::FluidViews f, dfsph::FluidParameters p,
                        Real dt, dfsph::Solve solve) {
  run<Predict, false>(b, grid, f, p, false, dt, solve);
}

void dfsph_warm_start(Backend& b, dfsph::FluidViews f, Real dt, dfsph::Solve solve) {
  parallel_for(b, f.n, WarmStart{f, dt, solve});
}

void dfsph_correct(Backend& b, GridView grid, dfsph::FluidViews f, dfsph::FluidParameters p,
                   Real dt, dfsph::Solve solve) {
  run<Correct, false>(b, grid, f, p, false, dt, solve);
}

void dfsph_predict_velocity(Backend& b, dfsph::FluidViews f, Real dt) {
  parallel_for(b, f.n, PredictVelocity{f, dt});
}

void dfsph_advect(Backend& b, dfsph::FluidViews f, Real dt) {
  parallel_for(b, f.n, Advect{f, dt});
}

Index dfsph_fluid_count(Backend& b, dfsph::FluidViews f) {
  return transform_reduce(b, f.n, Index(0), IsFluid{f}, Count{});
}

dfsph::StepCheck dfsph_check(Backend& b, dfsph::FluidViews f, Vec3 lo, Vec3 hi) {
  return transform_reduce(b, f.n, dfsph::StepCheck{0, 0, f.n}, CheckParticle{f, lo, hi},
                          CombineChecks{});
}

SOLVO_KERNELS_END
