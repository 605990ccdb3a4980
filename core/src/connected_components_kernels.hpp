#pragma once
// Entry points of connected_components.kernels.inl, compiled once per backend.
#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"

/// labels[i] = i for members (group >= 0), -1 otherwise.
SOLVO_DECLARE_KERNEL(void, components_init,
                     (Backend & b, View<const std::int32_t> group, View<Index> labels))
/// One Jacobi sweep of min-label propagation from `in` to `out`; returns how many changed.
SOLVO_DECLARE_KERNEL(Index, components_propagate,
                     (Backend & b, GridView grid, View<const Vec3> x,
                      View<const std::int32_t> group, Real link2, View<const Index> in,
                      View<Index> out))
/// Union-find: the links sampled, then those of the members outside each group's largest
/// component (Afforest); every member pointed at its root. Uses the backend's scratch memory.
SOLVO_DECLARE_KERNEL(void, components_union_find,
                     (Backend & b, GridView grid, View<const Vec3> x,
                      View<const std::int32_t> group, Real link2, View<Index> parent))
/// Both union-finds' shared passes (see the .inl): Afforest's vote for each group's largest
/// component, and every member pointed at its root.
SOLVO_DECLARE_KERNEL(void, vote_for_largest,
                     (Backend & b, Index count, const std::int32_t* group, const Index* parent,
                      Index* votes, unsigned long long* largest))
SOLVO_DECLARE_KERNEL(void, point_at_roots,
                     (Backend & b, Index count, const std::int32_t* group, Index* parent))
/// Members whose label is their own index: one per component.
SOLVO_DECLARE_KERNEL(Index, components_count, (Backend & b, View<const Index> labels))

/// For a LinkGraph: offset = exclusive scan of each particle's links, slot = of the
/// member flags (group >= 0); both n + 1 long, ending with the totals.
SOLVO_DECLARE_KERNEL(void, links_count,
                     (Backend & b, GridView grid, View<const Vec3> x,
                      View<const std::int32_t> group, Real link2, View<Index> offset,
                      View<Index> slot))
/// Fills a LinkGraph from links_count's scans.
SOLVO_DECLARE_KERNEL(void, links_fill,
                     (Backend & b, GridView grid, View<const Vec3> x,
                      View<const std::int32_t> group, View<const std::int32_t> id, Real link2,
                      View<const Index> slot, View<const Index> offset, View<Index> slot_of_id,
                      View<Index> row_start, View<Index> links))
/// Union-find over a LinkGraph (Afforest, as components_union_find); writes labels and
/// returns (members the graph lacks) << 32 | (components). Uses the backend's scratch memory.
SOLVO_DECLARE_KERNEL(unsigned long long, links_union_find,
                     (Backend & b, View<const Index> slot_of_id, View<const Index> row_start,
                      View<const Index> links, View<const std::int32_t> group,
                      View<const std::int32_t> id, View<std::int32_t> slot_group,
                      View<Index> parent, View<Index> index_of, View<Index> smallest,
                      View<Index> labels))
/// The largest id, -1 when there are none.
SOLVO_DECLARE_KERNEL(std::int32_t, links_max_id, (Backend & b, View<const std::int32_t> id))
