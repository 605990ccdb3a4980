// Compiled once per backend by solvo_add_kernels(); see bubbles_kernels.hpp.
#include "bubbles_kernels.hpp"
#include "solvo/functional.hpp"
#include "solvo/phase.hpp"

SOLVO_KERNELS_BEGIN

Index bubbles_count(Backend& b, bubbles::Views v, bubbles::Detached d, bubbles::Birth birth,
                    std::uint32_t step, Index* counts, Index* offsets) {
  const double exp_minus_mean = birth.exp_minus_mean;
  parallel_for(
      b, v.n + 1, SOLVO_LAMBDA(Index i) {
        if (i == v.n) {
          counts[i] = 0;
          return;
        }
        counts[i] = 0;
        if (v.phase[i] != phase::fluid || v.seen[i]) return;
        bool detached = false;
        for (int c = 0; c < d.count; ++c) detached = detached || d.changed_at[c][i] >= Real(0);
        if (!detached) return;
        v.seen[i] = 1;
        // Poisson(lambda) by Knuth's product of uniforms: the count k with
        // u_1 ... u_k > exp(-lambda) >= u_1 ... u_{k+1}; four uniforms per Philox call.
        const std::uint32_t who = std::uint32_t(v.id[i]);
        double p = 1;
        Index k = 0;
        for (std::uint32_t call = 0; call < 1024; ++call) {
          const auto r = birth.stream.draw(who, step, bubbles::count_draw, call);
          bool done = false;
          for (int w = 0; w < 4 && !done; ++w) {
            p *= double(r123::u01<float>(r.v[w]));
            if (p <= exp_minus_mean)
              done = true;
            else
              ++k;
          }
          if (done) break;
        }
        counts[i] = k;
      });
  exclusive_scan(b, counts, offsets, v.n + 1);
  Index total = 0;
  b.copy_to_host(&total, offsets + v.n, sizeof(Index));
  return total;
}

void bubbles_birth(Backend& b, bubbles::Views v, bubbles::Detached d, const Index* counts,
                   const Index* offsets, Index n_old, Index first, bubbles::Birth birth,
                   std::uint32_t step, std::uint64_t* keys) {
  parallel_for(
      b, n_old, SOLVO_LAMBDA(Index i) {
        const Index count = counts[i];
        if (count == 0) return;
        const bubbles::Birth B = birth;
        const std::uint32_t who = std::uint32_t(v.id[i]);
        const Vec3 xi = v.x[i], vi = v.v[i];
        for (Index k = 0; k < count; ++k) {
          const Index j = first + offsets[i] + k;
          keys[j - first] = (std::uint64_t(who) << 24) + std::uint64_t(k);
          const auto r = B.stream.draw(who, step, bubbles::birth_draw, 2 * std::uint32_t(k));
          // Uniform in the ball of radius h: r = h u^(1/3), cos(theta) uniform in [-1, 1].
          const Real rho = B.h * std::cbrt(bubbles::uniform(r.v[0]));
          const Real cos_t = Real(2) * bubbles::uniform(r.v[1]) - Real(1);
          const Real sin_t =
              std::sqrt(Real(1) - cos_t * cos_t > Real(0) ? Real(1) - cos_t * cos_t : Real(0));
          const Real phi = Real(2) * sph::pi * bubbles::uniform(r.v[2]);
          v.x[j] = xi + Vec3{rho * sin_t * std::cos(phi), rho * sin_t * std::sin(phi), rho * cos_t};
          v.v[j] = vi;
          v.phase[j] = phase::bubble;
          v.seen[j] = 1;
          v.age[j] = 0;
          for (int c = 0; c < d.count; ++c) d.changed_at[c][j] = Real(-1);  // never detached
          Real radius = B.radius;
          if (B.law == bubbles::RadiusLaw::uniform) {
            radius = B.radius_min + (B.radius_max - B.radius_min) * bubbles::uniform(r.v[3]);
          } else if (B.law == bubbles::RadiusLaw::lognormal) {
            const auto s = B.stream.draw(who, step, bubbles::birth_draw, 2 * std::uint32_t(k) + 1);
            const r123::float2 n = r123::boxmuller(s.v[0], s.v[1]);
            radius = B.radius * std::exp(B.spread * Real(n.x));
          }
          v.radius[j] = radius;
        }
      });
}

Index bubbles_present(Backend& b, bubbles::Views v) {
  return transform_reduce(
      b, v.n, Index(0), SOLVO_LAMBDA(Index i)->Index { return v.phase[i] == phase::bubble; },
      Plus{});
}

bubbles::Box bubbles_box(Backend& b, bubbles::Views v) {
  const Real big = Real(3.0e38);
  const bubbles::Box none{Vec3{big, big, big}, Vec3{-big, -big, -big}};
  return transform_reduce(
      b, v.n, none,
      SOLVO_LAMBDA(Index i)->bubbles::Box {
        return v.phase[i] == phase::bubble ? bubbles::Box{v.x[i], v.x[i]} : none;
      },
      bubbles::CombineBoxes{});
}

Index bubbles_fluid_offsets(Backend& b, bubbles::Views v, Index* flags, Index* offsets) {
  parallel_for(
      b, v.n + 1,
      SOLVO_LAMBDA(Index i) { flags[i] = i < v.n && phase::in_sph_sums(v.phase[i]) ? 1 : 0; });
  exclusive_scan(b, flags, offsets, v.n + 1);
  Index total = 0;
  b.copy_to_host(&total, offsets + v.n, sizeof(Index));
  return total;
}

void bubbles_gather_fluid(Backend& b, bubbles::Views v, const Index* flags, const Index* offsets,
                          bubbles::FluidViews fluid, Real rest_density) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (!flags[i]) return;
        const Index k = offsets[i];
        const std::int32_t p = v.phase[i];
        fluid.x[k] = v.x[i];
        fluid.v[k] = v.v[i];
        fluid.phase[k] = p;
        fluid.volume[k] =
            v.mass[i] /
            (p == phase::fluid ? bubbles::fluid_density(v.density[i], rest_density) : rest_density);
      });
}

void bubbles_buoyancy_share(Backend& b, GridView grid, bubbles::FluidViews fluid, bubbles::Views v,
                            Real h, Vec3 force_per_volume, Vec3* share) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        share[i] = Vec3{0, 0, 0};
        if (v.phase[i] != phase::bubble) return;
        const bubbles::Sums s = bubbles::sph_sums(grid, fluid, h, v.x[i]);
        if (!(s.fluid > Real(0))) return;
        const Real r = v.radius[i];
        const Real volume = Real(4) / Real(3) * sph::pi * r * r * r;
        share[i] = (volume / s.fluid) * force_per_volume;
      });
}

void bubbles_push_fluid(Backend& b, GridView grid, bubbles::Views v, const Vec3* share, Real h,
                        Real dt, Real rest_density) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index j) {
        if (v.phase[j] != phase::fluid) return;
        const bubbles::Views vv = v;
        const sph::Poly6 W(h);
        Vec3 sum{0, 0, 0};
        for_each_neighbour(grid, vv.x, vv.x[j], [&](Index k, Vec3, Real r2) {
          if (vv.phase[k] == phase::bubble) sum += W.W(r2) * share[k];
        });
        // The same rho_j as the volume m_j / rho_j of the gather (0 for a particle detached in
        // the step before: dt / 0 times a zero sum was NaN).
        v.v[j] += (dt / bubbles::fluid_density(vv.density[j], rest_density)) * sum;
      });
}

void bubbles_nodes(Backend& b, GridView grid, bubbles::FluidViews fluid, bubbles::Nodes nodes,
                   Real h) {
  parallel_for(
      b, Index(nodes.nx) * nodes.ny * nodes.nz, SOLVO_LAMBDA(Index c) {
        const bubbles::Sums s = bubbles::sph_sums(grid, fluid, h, nodes.at(c));
        nodes.values[c] = bubbles::NodeValue{s.v, s.full};
      });
}

Index bubbles_move(Backend& b, GridView grid, bubbles::FluidViews fluid, bubbles::Nodes nodes,
                   bubbles::Views v, bubbles::Motion m, std::uint32_t step, Real dt,
                   std::int32_t* remove) {
  const Real brownian = std::sqrt(Real(2) * m.diffusion * dt);  // sqrt(2 D dt)
  // The move has side effects, so it is a parallel_for (a reduction may evaluate its map more
  // than once per element); the count of flagged bubbles is a reduction after it.
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        remove[i] = 0;
        if (v.phase[i] != phase::bubble) return;
        const bubbles::Views vv = v;
        const Vec3 xi = vv.x[i];
        // The fluid's velocity at the bubble and how full its kernel is (bubbles_kernels.hpp).
        const bubbles::Sums s =
            nodes.values ? bubbles::node_sums(nodes, xi) : bubbles::sph_sums(grid, fluid, m.h, xi);
        if (!(s.full >= m.surface)) {  // at or above the free surface, or out of the fluid
          remove[i] = 1;
          return;
        }
        const Vec3 u = s.v + bubbles::rise_speed(m, vv.radius[i]) * m.up;
        const auto r = m.stream.draw(std::uint32_t(vv.id[i]), step, bubbles::motion_draw, 0);
        const r123::float2 n01 = r123::boxmuller(r.v[0], r.v[1]);
        const r123::float2 n23 = r123::boxmuller(r.v[2], r.v[3]);
        const Vec3 xi_n{Real(n01.x), Real(n01.y), Real(n23.x)};
        const Vec3 x = xi + dt * u + brownian * xi_n;
        vv.v[i] = u;
        vv.x[i] = x;
        vv.age[i] += dt;
        const bool inside = x.x >= m.lo.x && x.y >= m.lo.y && x.z >= m.lo.z && x.x <= m.hi.x &&
                            x.y <= m.hi.y && x.z <= m.hi.z;
        if (!inside) remove[i] = 1;
      });
  return transform_reduce(
      b, v.n, Index(0), SOLVO_LAMBDA(Index i)->Index { return remove[i]; }, Plus{});
}

SOLVO_KERNELS_END
