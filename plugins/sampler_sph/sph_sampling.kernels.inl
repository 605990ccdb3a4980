
// Compiled once per backend by solvo_add_kernels(); the physics is in sph_sampling.hpp.
#include "sph_sampling_kernels.hpp"

SOLVO_KERNELS_BEGIN

void sph_sampling_density(Backend& b, GridView grid, View<const Vec3> x, geometry::SdfView sdf,
                          sampler_sph::RelaxSettings s, View<Real> pterm_out) {
  const Vec3* pos = x.data;
  Real* out = pterm_out.data;
  parallel_for(
      b, x.size, SOLVO_LAMBDA(Index i) {
        const sph::CubicSpline W(s.support);
        const Vec3 xi = pos[i];
        Real sum = 0;
        for_each_neighbour(grid, pos, xi, [&](Index, Vec3, Real r2) { sum += W.W(r2); });
        Real f, a;
        s.wall.lookup(-sdf.distance(xi) / s.support, f, a);
        // p / rho^2 of p = (c^2 n0 / gamma) (rho / n0)^gamma: sound speed c at rho = n0.
        const Real n = sum + s.n0 * f;
        out[i] = s.c2 / (s.gamma * n) * pow(n / s.n0, s.gamma - Real(1));
      });
}

void sph_sampling_step(Backend& b, GridView grid, View<const Vec3> x, View<Vec3> v,
                       View<const Real> rho, geometry::SdfView sdf, sampler_sph::RelaxSettings s,
                       View<Vec3> next) {
  const Vec3* pos = x.data;
  Vec3* vel = v.data;
  const Real* pterm = rho.data;
  Vec3* out = next.data;
  parallel_for(
      b, x.size, SOLVO_LAMBDA(Index i) {
        const sph::SpikyGradient W(s.support);
        const sph::CubicSpline Wd(s.support);
        const Vec3 xi = pos[i];
        const Real Pi = pterm[i];
        Vec3 acc{0, 0, 0};
        for_each_neighbour(grid, pos, xi, [&](Index j, Vec3 r, Real r2) {
          if (j == i) return;
          // Plus Monaghan's (2000) short-range repulsion eps (W_ij / W(spacing))^4.
          const Real f = Wd.W(r2) * s.inv_w_spacing;
          const Real f2 = f * f;
          acc -= ((Pi + pterm[j]) * (Real(1) + s.repulsion * f2 * f2)) * W.grad(r, sqrt(r2));
        });
        // The wall continuum, mirrored pressure: -2 (p_i / rho_i^2) n0 A(s) grad d.
        const Real d = sdf.distance(xi);
        Real f, a;
        s.wall.lookup(-d / s.support, f, a);
        Vec3 g = sdf.gradient(xi);
        const Real gn = sqrt(dot(g, g));
        if (gn > Real(0)) g = (Real(1) / gn) * g;
        acc -= (Real(2) * Pi * s.n0 * a) * g;

        Vec3 step = s.dt * (s.damping * vel[i] + s.dt * acc);
        const Real len = sqrt(dot(step, step));
        if (len > s.max_step) step = (s.max_step / len) * step;
        Vec3 p = xi + step;
        // Keep the particle at least surface_depth inside: one Newton step on d, but only
        // half of the overshoot each iteration, so that particles pressed against the
        // surface where it is concave are not stacked onto the same point.
        const Real dp = sdf.distance(p) + s.surface_depth;
        if (dp > Real(0)) {
          Vec3 gp = sdf.gradient(p);
          const Real gpn2 = dot(gp, gp);
          const Real pull = dp > s.surface_depth ? dp : Real(0.5) * dp;
          if (gpn2 > Real(0)) p -= (pull / gpn2) * gp;
        }
        // The velocity is the displacement made, so a projection also stops the motion
        // into the surface.
        vel[i] = (Real(1) / s.dt) * (p - xi);
        out[i] = p;
      });
}

SOLVO_KERNELS_END
