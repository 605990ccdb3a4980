#pragma once
// The bubbles' kernels, once for every backend (bubbles.kernels.inl), and their random
// streams: Philox4x32-10 (Salmon et al. 2011, Random123) with counter (who, step, purpose,
// draw) and key (seed), so that every number depends on those alone, not on the thread that
// draws it: a run gives the same bubbles with any thread count and on CUDA.
#include <Random123/philox.h>
#include <Random123/boxmuller.hpp>
#include <Random123/uniform.hpp>
#include <cstdint>

#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/phase.hpp"
#include "solvo/sph/kernels.hpp"

namespace solvo::bubbles {

/// What the draws are for: the third counter word.
enum Purpose : std::uint32_t { count_draw = 0, birth_draw = 1, motion_draw = 2 };

/// A counter-based stream: four 32-bit words for (who, step, purpose, draw) under key seed.
struct Stream {
  std::uint32_t key0, key1;
  SOLVO_HD r123::Philox4x32::ctr_type draw(std::uint32_t who, std::uint32_t step,
                                           std::uint32_t purpose, std::uint32_t k) const {
    const r123::Philox4x32::ctr_type c = {{who, step, purpose, k}};
    const r123::Philox4x32::key_type key = {{key0, key1}};
    return r123::Philox4x32()(c, key);
  }
};

/// Uniform in (0, 1] from one word.
SOLVO_HD inline Real uniform(std::uint32_t u) {
  return Real(r123::u01<float>(u));
}

enum class RadiusLaw : int { constant, uniform, lognormal };
enum class RiseLaw : int { none, constant, stokes, hadamard };

/// Spawning: mean count per detached particle (Poisson), birth within h, radius law.
struct Birth {
  Real h;           ///< the fluid's support radius: bubbles are born within it
  Real mean_count;  ///< lambda of the Poisson draw per detached particle
  RadiusLaw law;
  Real radius, radius_min, radius_max, spread;  ///< constant / median; uniform range; ln sigma
  double exp_minus_mean;  ///< exp(-lambda), computed on the host (the same bits everywhere)
  Stream stream;
};

/// Motion: v = v_f (Shepard-interpolated fluid velocity) + v_t(r) up, then
/// x += v dt + sqrt(2 D dt) xi; removal below the free-surface Shepard sum or outside.
struct Motion {
  Real h;
  RiseLaw law;
  Real rise_velocity;  ///< constant law: v_t
  Real rise_factor;    ///< stokes / hadamard: v_t = rise_factor r^2
  Vec3 up;             ///< against gravity
  Real diffusion;      ///< D
  Real surface;        ///< removed where fluid, walls and solids fill less of the kernel
  Vec3 lo, hi;         ///< the domain
  Stream stream;
};

/// The interpolation `nodes`: the same SPH sums at the nodes of a lattice over the domain
/// (spacing h / 2; the part of it around the bubbles), then trilinear between the 8 nodes
/// around each bubble.
/// An axis-aligned box.
struct Box {
  Vec3 lo, hi;
};
struct CombineBoxes {
  SOLVO_HD Box operator()(Box a, Box b) const {
    return {Vec3{a.lo.x < b.lo.x ? a.lo.x : b.lo.x, a.lo.y < b.lo.y ? a.lo.y : b.lo.y,
                 a.lo.z < b.lo.z ? a.lo.z : b.lo.z},
            Vec3{a.hi.x > b.hi.x ? a.hi.x : b.hi.x, a.hi.y > b.hi.y ? a.hi.y : b.hi.y,
                 a.hi.z > b.hi.z ? a.hi.z : b.hi.z}};
  }
};

/// The sums at one node, side by side: one read per node in the trilinear interpolation.
struct NodeValue {
  Vec3 v;     ///< Shepard-normalised fluid velocity (0 where no fluid)
  Real full;  ///< how full the kernel is (fluid, walls and solids)
};
struct Nodes {
  Vec3 origin;
  Real spacing;
  int nx, ny, nz;
  NodeValue* values;  ///< per node
  SOLVO_HD Index index(int i, int j, int k) const { return (Index(k) * ny + j) * nx + i; }
  SOLVO_HD Vec3 at(Index c) const {
    const int i = int(c % nx), j = int((c / nx) % ny), k = int(c / (Index(nx) * ny));
    return origin + spacing * Vec3{Real(i), Real(j), Real(k)};
  }
};

/// rho_j of a fluid particle as the bubbles read it: its density column, or the rest density
/// where that is not above 0. The bubbles run at the start of a step, before the fluid's density
/// pass, so they read the densities of the step before; a particle that a phase change turned
/// fluid at the end of that step (dissolution, in the phenomena stage) has never been summed and
/// still holds the solid's 0. The rest density gives it the volume m_j / rho0 that walls and
/// solids have, where m_j / 0 was infinite (and made the sums around it NaN). The gather (its
/// volume) and the two-way push (its velocity change) use the same value, so that each bubble's
/// weights still sum to 1.
SOLVO_HD inline Real fluid_density(Real rho, Real rest_density) {
  return rho > Real(0) ? rho : rest_density;
}

/// The columns the bubbles read and write.
struct Views {
  Vec3* x;
  Vec3* v;
  std::int32_t* phase;
  const std::int32_t* id;
  Real* radius;
  Real* age;
  std::int32_t* seen;  ///< 1 once a detached particle fed bubbles (or is a bubble)
  const Real* mass;
  const Real* density;
  Index n;
};

/// The fluid, walls and solids without the bubbles, in a set and grid of the bubbles' own: the
/// bubbles' neighbour loops meet no bubble, however many share the fluid's cells.
struct FluidViews {
  Vec3* x;
  Vec3* v;
  Real* volume;         ///< fluid: m / rho; walls and solids: Psi / rho0 (Akinci 2012)
  std::int32_t* phase;  ///< fluid, boundary or solid
  Index n;
};

/// Up to four detaching phase changes' changed_at columns (sph::Detachments).
struct Detached {
  Real* changed_at[4];
  int count;
};

/// The SPH sums at x: the fluid's velocity
///   v_f = sum_j (m_j / rho_j) v_j W_j / S_f,  S_f = sum_j (m_j / rho_j) W_j over fluid j,
/// and how full the kernel is, S = S_f + sum_b (Psi_b / rho0) W_b over walls and solids b.
struct Sums {
  Vec3 v;
  Real full;
  Real fluid;  ///< S_f
};
SOLVO_HD inline Sums sph_sums(const GridView& grid, const FluidViews& f, Real h, Vec3 x) {
  const sph::Poly6 W(h);
  Real shepard = 0, full = 0;
  Vec3 sum{0, 0, 0};
  for_each_neighbour(grid, f.x, x, [&](Index j, Vec3, Real r2) {
    const Real w = f.volume[j] * W.W(r2);
    full += w;
    if (f.phase[j] != phase::fluid) return;
    shepard += w;
    sum += w * f.v[j];
  });
  return {shepard > Real(0) ? (Real(1) / shepard) * sum : Vec3{0, 0, 0}, full, shepard};
}

/// Trilinear interpolation of the node values at x (clamped to the lattice).
SOLVO_HD inline Sums node_sums(const Nodes& n, Vec3 x) {
  const Vec3 q = (Real(1) / n.spacing) * (x - n.origin);
  const Real c[3] = {q.x, q.y, q.z};
  const int dims[3] = {n.nx, n.ny, n.nz};
  int i0[3];
  Real t[3];
  for (int a = 0; a < 3; ++a) {
    Real f = c[a] > Real(0) ? c[a] : Real(0);
    f = f < Real(dims[a] - 1) ? f : Real(dims[a] - 1);
    int i = int(f);
    i = i < dims[a] - 2 ? i : dims[a] - 2;
    i0[a] = i;
    t[a] = f - Real(i);
  }
  Sums s{{0, 0, 0}, 0, 0};
  for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di) {
        const Real w = (di ? t[0] : Real(1) - t[0]) * (dj ? t[1] : Real(1) - t[1]) *
                       (dk ? t[2] : Real(1) - t[2]);
        const Index k = n.index(i0[0] + di, i0[1] + dj, i0[2] + dk);
        const NodeValue value = n.values[k];
        s.v += w * value.v;
        s.full += w * value.full;  // (S_f is not kept at the nodes)
      }
  return s;
}

/// v_t of a bubble of radius r.
SOLVO_HD inline Real rise_speed(const Motion& m, Real r) {
  if (m.law == RiseLaw::constant) return m.rise_velocity;
  if (m.law == RiseLaw::none) return Real(0);
  return m.rise_factor * r * r;
}

}  // namespace solvo::bubbles

/// counts[i] = the Poisson draw of bubbles for each fluid particle that detached since the last
/// call (a time >= 0 in a changed_at column, not yet seen; marks it seen), 0 for the others;
/// counts[n] = 0; offsets = their exclusive scan (n + 1 entries). Returns the total.
SOLVO_DECLARE_KERNEL(Index, bubbles_count,
                     (Backend & b, bubbles::Views v, bubbles::Detached d, bubbles::Birth birth,
                      std::uint32_t step, Index* counts, Index* offsets))
/// The new bubbles of particle i at first + offsets[i] + k, k < counts[i], i < n_old: uniform in
/// the ball of radius h around it, its velocity, phase bubble, the radius law, age 0, and -1 in
/// the changed_at columns (appended particles start at 0: "changed at t = 0"); keys[j - first]
/// = (parent id << 24) + k of new bubble j, the k-th of its parent, which orders the births
/// whatever order the particles are in (bubbles.cpp gives the ids in that order).
SOLVO_DECLARE_KERNEL(void, bubbles_birth,
                     (Backend & b, bubbles::Views v, bubbles::Detached d, const Index* counts,
                      const Index* offsets, Index n_old, Index first, bubbles::Birth birth,
                      std::uint32_t step, std::uint64_t* keys))
/// The number of bubbles in the set.
SOLVO_DECLARE_KERNEL(Index, bubbles_present, (Backend & b, bubbles::Views v))
/// The box around every bubble (lo > hi where there is none).
SOLVO_DECLARE_KERNEL(bubbles::Box, bubbles_box, (Backend & b, bubbles::Views v))
/// What the bubbles see: flags[i] = 1 for fluid, wall and solid particles, offsets = their
/// exclusive scan (n + 1 entries); returns their count.
SOLVO_DECLARE_KERNEL(Index, bubbles_fluid_offsets,
                     (Backend & b, bubbles::Views v, Index* flags, Index* offsets))
/// Copies their position, velocity, phase and volume (fluid m / bubbles::fluid_density, else
/// m / rest_density) to slot offsets[i] of `fluid`.
SOLVO_DECLARE_KERNEL(void, bubbles_gather_fluid,
                     (Backend & b, bubbles::Views v, const Index* flags, const Index* offsets,
                      bubbles::FluidViews fluid, Real rest_density))
/// Two-way coupling, the share of each bubble: share[i] = F_b / S_f(b), with the buoyancy
/// F_b = (rho_l - rho_g) 4/3 pi r^3 |g| up = force_per_volume 4/3 pi r^3 and S_f its fluid
/// Shepard sum (0 for other particles and for bubbles with no fluid around).
SOLVO_DECLARE_KERNEL(void, bubbles_buoyancy_share,
                     (Backend & b, GridView grid, bubbles::FluidViews fluid, bubbles::Views v,
                      Real h, Vec3 force_per_volume, Vec3* share))
/// Two-way coupling, the push: every fluid particle j gets
///   v_j += dt / rho_j sum_b share_b W(x_j - x_b, h)
/// over the bubbles b of `grid` (the simulation's grid), i.e. F_b spread over the fluid around
/// each bubble with the weights (m_j / rho_j) W_jb / S_f(b), which sum to 1: the fluid gains
/// dt sum_b F_b of momentum. rho_j is bubbles::fluid_density (the rest density for a particle
/// not summed yet), as in the gather's volumes.
SOLVO_DECLARE_KERNEL(void, bubbles_push_fluid,
                     (Backend & b, GridView grid, bubbles::Views v, const Vec3* share, Real h,
                      Real dt, Real rest_density))
/// The SPH sums at every node of `nodes` (its v and full).
SOLVO_DECLARE_KERNEL(void, bubbles_nodes,
                     (Backend & b, GridView grid, bubbles::FluidViews fluid, bubbles::Nodes nodes,
                      Real h))
/// Moves every bubble over dt with the fluid of `fluid` (sorted into `grid`), or with the
/// node values of `nodes` where nodes.values is not null, and flags
/// (remove[i] = 1) those at or above the free surface or outside the domain; returns how many
/// are flagged.
SOLVO_DECLARE_KERNEL(Index, bubbles_move,
                     (Backend & b, GridView grid, bubbles::FluidViews fluid, bubbles::Nodes nodes,
                      bubbles::Views v, bubbles::Motion m, std::uint32_t step, Real dt,
                      std::int32_t* remove))
