// Compiled once per backend by solvo_add_kernels(); see solvo/connected_components.hpp.
#include "connected_components_kernels.hpp"
#include "solvo/atomic.hpp"
#include "solvo/functional.hpp"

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
/// end as the smallest index of their component. Returns a node of the joined set near its
/// root, a good start for the next union of the same a (ECL-CC keeps it so).
SOLVO_HD SOLVO_INLINE Index unite(Index* parent, Index a, Index b) {
  Index ra = find_root(parent, a), rb = find_root(parent, b);
  while (ra != rb) {
    if (ra > rb) {
      const Index t = ra;
      ra = rb;
      rb = t;
    }
    const Index seen = atomic_cas(parent + rb, rb, ra);
    if (seen == rb) return ra;  // hooked
    // rb was hooked by someone else meanwhile: continue from where it went.
    rb = find_root(parent, seen);
    ra = find_root(parent, ra);
  }
  return ra;
}

/// Distance along one axis from coordinate c to cell k of n (of size w from lo): 0 inside.
/// The first and last cells also hold everything beyond the grid (positions are clamped
/// into them), so they reach out to infinity.
SOLVO_HD SOLVO_INLINE Real cell_gap(Real c, Real lo, Real w, int k, int n) {
  const Real start = lo + Real(k) * w;
  const Real below = k > 0 ? start - c : Real(0);
  const Real above = k < n - 1 ? c - (start + w) : Real(0);
  return below > Real(0) ? below : (above > Real(0) ? above : Real(0));
}

/// Calls f(j) for the particles j < i closer to particle i than sqrt(link2) (at most the
/// grid's radius), until f returns false. The grid
/// sorts particles by cell, rows of cells in z-major, y, x order, so every particle of a later row
/// has a larger index: rows past i's own are skipped, half the stencil. Rows of cells farther than
/// the link radius are skipped too, and each row is cut to the x range the link sphere crosses:
/// with the link radius 1.5 spacings in a grid of 2 spacings, that visits about half the cells of
/// the full stencil. The slab of cells just below i's comes first, then those further down, then
/// i's own: union-find's sampling takes the first links, and links down a body join its layers into
/// one component. Exact only on a grid built for the positions as they are: on one reused with a
/// skin a particle may lie outside the cell it was sorted into, and the cells below miss some
/// indices below (enough for sampling, whose links are all real; the link graph scans the
/// whole stencil).
template <class F>
SOLVO_HD SOLVO_INLINE void for_each_lower_link(const GridView& g, const Vec3* x, Index i,
                                               Real link2, F&& f) {
  const Vec3 xi = x[i];
  if (g.periodic) {
    // Links across a periodic boundary join cells at both ends of the sorted order: the
    // whole stencil, each pair once from its larger index.
    bool go = true;
    for_each_neighbour(g, x, xi, [&](Index j, Vec3, Real r2) {
      if (go && j < i && r2 < link2) go = f(j);
    });
    return;
  }
  const Real cell_y = Real(1) / g.inv_cell.y, cell_z = Real(1) / g.inv_cell.z;
  const int cy = GridView::axis_cell(xi.y, g.origin.y, g.inv_cell.y, g.ny);
  const int cz = GridView::axis_cell(xi.z, g.origin.z, g.inv_cell.z, g.nz);
  const int R = g.reach;
  const int y0 = cy > R ? cy - R : 0, y1 = cy + R < g.ny ? cy + R : g.ny - 1;
  const int z0 = cz > R ? cz - R : 0;
  for (int k = 0; k <= cz - z0; ++k) {
    const int z = k < cz - z0 ? cz - 1 - k : cz;
    const Real dz = cell_gap(xi.z, g.origin.z, cell_z, z, g.nz);
    if (dz * dz >= link2) continue;
    const int ylast = z == cz ? cy : y1;
    for (int y = y0; y <= ylast; ++y) {
      const Real dy = cell_gap(xi.y, g.origin.y, cell_y, y, g.ny);
      const Real rest = link2 - dz * dz - dy * dy;
      if (rest <= Real(0)) continue;
      const Real rx = std::sqrt(rest);
      const int x0 = GridView::axis_cell(xi.x - rx, g.origin.x, g.inv_cell.x, g.nx);
      const int x1 = GridView::axis_cell(xi.x + rx, g.origin.x, g.inv_cell.x, g.nx);
      const std::uint32_t row =
          (std::uint32_t(z) * std::uint32_t(g.ny) + std::uint32_t(y)) * std::uint32_t(g.nx);
      Index end = g.cell_start[row + x1 + 1];
      if (end > i) end = i;
      for (Index j = g.cell_start[row + x0]; j < end; ++j) {
        const Vec3 r = xi - x[j];
        if (dot(r, r) < link2 && !f(j)) return;
      }
    }
  }
}

/// Afforest's sampling: links each member makes before the rest (Sutton et al. 2018 take 2).
constexpr int union_find_sampled_links = 2;
/// Every this many-th member votes for its component's root.
constexpr Index union_find_vote_stride = 64;

/// Whether root r of a member of group gv (of `count` groups counted) lies in the group's
/// largest component by the vote, as that component is now (the root of the winner's root).
SOLVO_HD SOLVO_INLINE bool in_largest(const unsigned long long* largest, std::int32_t gv,
                                      Index count, Index* parent, Index r) {
  if (gv >= count) return false;
  const unsigned long long key = largest[gv];
  return (key >> 32) != 0 && r == find_root(parent, Index(key & 0xffffffffull));
}

/// Afforest's vote tallies in the backend's scratch memory, for `count` members: per root
/// a count, per group the largest key votes << 32 | root (0: none). Cleared by the caller's
/// first pass.
struct VoteTallies {
  unsigned long long* largest;
  Index* votes;
  VoteTallies(Backend& b, Index count) {
    const std::size_t key_bytes = std::size_t(count) * sizeof(unsigned long long);
    auto* scratch =
        static_cast<unsigned char*>(b.scratch(key_bytes + std::size_t(count) * sizeof(Index)));
    largest = reinterpret_cast<unsigned long long*>(scratch);
    votes = reinterpret_cast<Index*>(scratch + key_bytes);
  }
};

}  // namespace

/// Afforest's vote for each group's largest component: every union_find_vote_stride-th
/// member v of `count` (group[v] >= 0, parent[v] its root) votes for its root; largest[g]
/// ends as votes << 32 | root of group g's most voted root (a root's last voter has its
/// full count), 0 for a group without votes. Groups from `count` on are not counted.
void vote_for_largest(Backend& b, Index count, const std::int32_t* group, const Index* parent,
                      Index* votes, unsigned long long* largest) {
  parallel_for(
      b, (count + union_find_vote_stride - 1) / union_find_vote_stride, SOLVO_LAMBDA(Index k) {
        const Index v = k * union_find_vote_stride;
        const std::int32_t gv = group[v];
        if (gv < 0 || gv >= count) return;
        const Index r = parent[v];
        const Index votes_now = atomic_add(votes + r, 1) + 1;
        atomic_max(largest + gv, (static_cast<unsigned long long>(votes_now) << 32) |
                                     static_cast<unsigned long long>(r));
      });
}

/// Every member v of `count` (group[v] >= 0) pointed straight at its root.
void point_at_roots(Backend& b, Index count, const std::int32_t* group, Index* parent) {
  parallel_for(
      b, count, SOLVO_LAMBDA(Index v) {
        if (group[v] >= 0) atomic_store(parent + v, find_root(parent, v));
      });
}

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
  const Index n = x.size;
  if (n == 0) return;
  const VoteTallies tallies(b, n);
  unsigned long long* largest = tallies.largest;
  Index* votes = tallies.votes;
  parallel_for(
      b, n, SOLVO_LAMBDA(Index i) {
        p[i] = g[i] >= 0 ? i : Index(-1);
        votes[i] = 0;
        largest[i] = 0;
      });
  // Afforest's sampling (Sutton et al. 2018): each member's first links make most of a
  // body one component, at a fraction of the cost of all its links.
  parallel_for(
      b, n, SOLVO_LAMBDA(Index i) {
        const std::int32_t gi = g[i];
        if (gi < 0) return;
        Index ri = i;
        int linked = 0;
        for_each_lower_link(grid, pos, i, link2, [&](Index j) {
          if (g[j] != gi) return true;
          ri = unite(p, ri, j);
          return ++linked < union_find_sampled_links;
        });
      });
  point_at_roots(b, n, g, p);
  vote_for_largest(b, n, g, p, votes, largest);
  // Every member outside its group's largest component links all its links, both ways.
  // The members inside skip theirs: a link between two of them joins nothing new, and a
  // link from one to a member outside is linked by that member. "Inside" is tested against
  // the component as it is now (the root of the winner's root), which only grows.
  parallel_for(
      b, n, SOLVO_LAMBDA(Index i) {
        const std::int32_t gi = g[i];
        if (gi < 0) return;
        Index ri = find_root(p, i);
        if (in_largest(largest, gi, n, p, ri)) return;
        for_each_neighbour(grid, pos, pos[i], [&](Index j, Vec3, Real r2) {
          if (r2 < link2 && j != i && g[j] == gi) ri = unite(p, ri, j);
        });
      });
  // components_count counts the roots after (folded into this pass as one reduction, it
  // measured slower on an H100).
  point_at_roots(b, n, g, p);
}

Index components_count(Backend& b, View<const Index> labels) {
  const Index* l = labels.data;
  return transform_reduce(
      b, labels.size, Index(0), SOLVO_LAMBDA(Index i)->Index { return l[i] == i ? 1 : 0; }, Plus{});
}

void links_count(Backend& b, GridView grid, View<const Vec3> x, View<const std::int32_t> group,
                 Real link2, View<Index> offset, View<Index> slot) {
  const Vec3* pos = x.data;
  const std::int32_t* g = group.data;
  Index* off = offset.data;
  Index* sl = slot.data;
  const Index n = x.size;
  parallel_for(
      b, n + 1, SOLVO_LAMBDA(Index i) {
        const std::int32_t gi = i < n ? g[i] : -1;
        Index links = 0;
        if (gi >= 0)
          for_each_neighbour(grid, pos, pos[i], [&](Index j, Vec3, Real r2) {
            links += r2 < link2 && j != i && g[j] == gi ? 1 : 0;
          });
        off[i] = links;
        sl[i] = gi >= 0 ? 1 : 0;
      });
  exclusive_scan(b, off, off, n + 1);
  exclusive_scan(b, sl, sl, n + 1);
}

void links_fill(Backend& b, GridView grid, View<const Vec3> x, View<const std::int32_t> group,
                View<const std::int32_t> id, Real link2, View<const Index> slot,
                View<const Index> offset, View<Index> slot_of_id, View<Index> row_start,
                View<Index> links) {
  const Vec3* pos = x.data;
  const std::int32_t* g = group.data;
  const std::int32_t* ids = id.data;
  const Index* sl = slot.data;
  const Index* off = offset.data;
  Index* of_id = slot_of_id.data;
  Index* rows = row_start.data;
  Index* l = links.data;
  const Index n = x.size, members = row_start.size - 1, total = links.size;
  parallel_for(
      b, slot_of_id.size, SOLVO_LAMBDA(Index k) { of_id[k] = -1; });
  parallel_for(
      b, 1, SOLVO_LAMBDA(Index) { rows[members] = total; });
  parallel_for(
      b, n, SOLVO_LAMBDA(Index i) {
        const std::int32_t gi = g[i];
        if (gi < 0) return;
        const Index s = sl[i];
        rows[s] = off[i];
        of_id[ids[i]] = s;
        Index k = off[i];
        // The links down the build's order first (union-find samples the first of a row),
        // both from the whole stencil as links_count counted them: with a grid reused over
        // steps (a skin) x_i may lie outside the cell it was sorted into, and the cells of
        // for_each_lower_link would then miss links to indices below i.
        for (int pass = 0; pass < 2; ++pass) {
          const bool lower = pass == 0;
          for_each_neighbour(grid, pos, pos[i], [&](Index j, Vec3, Real r2) {
            if (r2 < link2 && j != i && (j < i) == lower && g[j] == gi) l[k++] = sl[j];
          });
        }
      });
}

unsigned long long links_union_find(Backend& b, View<const Index> slot_of_id,
                                    View<const Index> row_start, View<const Index> links,
                                    View<const std::int32_t> group, View<const std::int32_t> id,
                                    View<std::int32_t> slot_group, View<Index> parent,
                                    View<Index> index_of, View<Index> smallest,
                                    View<Index> labels) {
  const Index* of_id = slot_of_id.data;
  const Index ids_known = slot_of_id.size;
  const Index* rows = row_start.data;
  const Index* l = links.data;
  const std::int32_t* g = group.data;
  const std::int32_t* ids = id.data;
  std::int32_t* sg = slot_group.data;
  Index* p = parent.data;
  Index* at = index_of.data;
  Index* low = smallest.data;
  Index* out = labels.data;
  const Index members = slot_group.size, n = group.size;
  if (n == 0) return 0;
  const VoteTallies tallies(b, members);
  unsigned long long* largest = tallies.largest;
  Index* votes = tallies.votes;
  parallel_for(
      b, members, SOLVO_LAMBDA(Index s) {
        sg[s] = -1;
        p[s] = -1;
        low[s] = Index(0x7fffffff);
        votes[s] = 0;
        largest[s] = 0;
      });
  // The members present now, by slot: their group and where they sit in the particle set.
  parallel_for(
      b, n, SOLVO_LAMBDA(Index i) {
        const std::int32_t k = ids[i];
        const Index s = g[i] >= 0 && k >= 0 && k < ids_known ? of_id[k] : Index(-1);
        if (s < 0) return;
        sg[s] = g[i];
        at[s] = i;
        p[s] = s;
      });
  // Afforest: each member's first two links, then every link of the members outside their
  // group's largest component (components_union_find says why that is enough).
  parallel_for(
      b, members, SOLVO_LAMBDA(Index s) {
        const std::int32_t gs = sg[s];
        if (gs < 0) return;
        Index rs = s;
        const Index end = rows[s + 1] < rows[s] + union_find_sampled_links
                              ? rows[s + 1]
                              : rows[s] + union_find_sampled_links;
        for (Index e = rows[s]; e < end; ++e)
          if (sg[l[e]] == gs) rs = unite(p, rs, l[e]);
      });
  point_at_roots(b, members, sg, p);
  vote_for_largest(b, members, sg, p, votes, largest);
  parallel_for(
      b, members, SOLVO_LAMBDA(Index s) {
        const std::int32_t gs = sg[s];
        if (gs < 0) return;
        Index rs = find_root(p, s);
        if (in_largest(largest, gs, members, p, rs)) return;
        for (Index e = rows[s]; e < rows[s + 1]; ++e)
          if (sg[l[e]] == gs) rs = unite(p, rs, l[e]);
      });
  // Each component's smallest particle index at its root.
  parallel_for(
      b, members, SOLVO_LAMBDA(Index s) {
        if (sg[s] < 0) return;
        atomic_min(low + find_root(p, s), at[s]);
      });
  // Labels, and in one sum: members the graph lacks << 32 | components (a label's own index).
  return transform_reduce(
      b, n, 0ull,
      SOLVO_LAMBDA(Index i)->unsigned long long {
        const std::int32_t k = ids[i];
        const bool member = g[i] >= 0;
        const Index s = member && k >= 0 && k < ids_known ? of_id[k] : Index(-1);
        out[i] = s >= 0 ? low[find_root(p, s)] : Index(-1);
        if (s >= 0) return out[i] == i ? 1ull : 0ull;
        return member ? 1ull << 32 : 0ull;
      },
      Plus{});
}

std::int32_t links_max_id(Backend& b, View<const std::int32_t> id) {
  const std::int32_t* ids = id.data;
  return transform_reduce(
      b, id.size, std::int32_t(-1), SOLVO_LAMBDA(Index i)->std::int32_t { return ids[i]; }, Max{});
}

SOLVO_KERNELS_END
