// Compiled once per backend by solvo_add_kernels(); see solvo/connected_components.hpp.
#include "connected_components_kernels.hpp"
#include "solvo/atomic.hpp"

SOLVO_KERNELS_BEGIN

namespace {

/// The root of v, halving the path on the way (each node is pointed at its grandparent).
SOLVO_HD SOLVO_INLINE Index find_root(Index* parent, Index v) {
  Index next = atomic_load(parent + v);
  while (next != v) {
    const Index grand = atomic_load(parent + next);
    if (grand != next) atomic_cas(parent + v, next, grand);
    v = next;
    next = grand;
  }
  return v;
}

/// Joins the sets of a and b: the larger root is hooked under the smaller, so that roots
/// end as the smallest index of their component.
SOLVO_HD SOLVO_INLINE void unite(Index* parent, Index a, Index b) {
  Index ra = find_root(parent, a), rb = find_root(parent, b);
  while (ra != rb) {
    if (ra > rb) {
      const Index t = ra;
      ra = rb;
      rb = t;
    }
    const Index seen = atomic_cas(parent + rb, rb, ra);
    if (seen == rb) return;  // hooked
    // rb was hooked by someone else meanwhile: continue from where it went.
    rb = find_root(parent, seen);
    ra = find_root(parent, ra);
  }
}

/// Calls f(j, r2) for the particles j < i within the grid's reach of particle i. The grid
/// sorts particles by cell, rows of cells in z-major, y, x order, so every particle of a
/// later row has a larger index: rows past i's own are skipped, half the stencil.
template <class F>
SOLVO_HD SOLVO_INLINE void for_each_lower_neighbour(const GridView& g, const Vec3* x, Index i,
                                                    F&& f) {
  const Vec3 xi = x[i];
  const int cx = GridView::axis_cell(xi.x, g.origin.x, g.inv_cell, g.nx);
  const int cy = GridView::axis_cell(xi.y, g.origin.y, g.inv_cell, g.ny);
  const int cz = GridView::axis_cell(xi.z, g.origin.z, g.inv_cell, g.nz);
  const int R = g.reach;
  const int x0 = cx > R ? cx - R : 0, x1 = cx + R < g.nx ? cx + R : g.nx - 1;
  const int y0 = cy > R ? cy - R : 0, y1 = cy + R < g.ny ? cy + R : g.ny - 1;
  const int z0 = cz > R ? cz - R : 0;
  for (int z = z0; z <= cz; ++z) {
    const int ylast = z == cz ? cy : y1;
    for (int y = y0; y <= ylast; ++y) {
      const std::uint32_t row =
          (std::uint32_t(z) * std::uint32_t(g.ny) + std::uint32_t(y)) * std::uint32_t(g.nx);
      Index end = g.cell_start[row + x1 + 1];
      if (end > i) end = i;
      for (Index j = g.cell_start[row + x0]; j < end; ++j) {
        const Vec3 r = xi - x[j];
        const Real r2 = dot(r, r);
        if (r2 < g.radius2) f(j, r2);
      }
    }
  }
}

}  // namespace

void components_init(Backend& b, View<const std::int32_t> group, View<Index> labels) {
  const std::int32_t* g = group.data;
  Index* out = labels.data;
  parallel_for(
      b, labels.size, SOLVO_LAMBDA(Index i) { out[i] = g[i] >= 0 ? i : Index(-1); });
}

Index components_propagate(Backend& b, GridView grid, View<const Vec3> x,
                           View<const std::int32_t> group, Real link2, View<const Index> in,
                           View<Index> out) {
  const Vec3* pos = x.data;
  const std::int32_t* g = group.data;
  const Index* lin = in.data;
  Index* lout = out.data;
  return transform_reduce(
      b, x.size, Index(0),
      SOLVO_LAMBDA(Index i)->Index {
        const std::int32_t gi = g[i];
        if (gi < 0) {
          lout[i] = -1;
          return 0;
        }
        Index best = lin[i];
        for_each_neighbour(grid, pos, pos[i], [&](Index j, Vec3, Real r2) {
          if (r2 < link2 && g[j] == gi && lin[j] < best) best = lin[j];
        });
        lout[i] = best;
        return best != lin[i] ? 1 : 0;
      },
      Plus{});
}

void components_union_find(Backend& b, GridView grid, View<const Vec3> x,
                           View<const std::int32_t> group, Real link2, View<Index> parent) {
  const Vec3* pos = x.data;
  const std::int32_t* g = group.data;
  Index* p = parent.data;
  parallel_for(
      b, x.size, SOLVO_LAMBDA(Index i) { p[i] = g[i] >= 0 ? i : Index(-1); });
  parallel_for(
      b, x.size, SOLVO_LAMBDA(Index i) {
        const std::int32_t gi = g[i];
        if (gi < 0) return;
        // Each link once: from the larger index to the smaller.
        for_each_lower_neighbour(grid, pos, i, [&](Index j, Real r2) {
          if (r2 < link2 && g[j] == gi) unite(p, i, j);
        });
      });
  parallel_for(
      b, x.size, SOLVO_LAMBDA(Index i) {
        if (g[i] >= 0) p[i] = find_root(p, i);
      });
}

Index components_count(Backend& b, View<const Index> labels) {
  const Index* l = labels.data;
  return transform_reduce(
      b, labels.size, Index(0), SOLVO_LAMBDA(Index i)->Index { return l[i] == i ? 1 : 0; }, Plus{});
}

SOLVO_KERNELS_END
