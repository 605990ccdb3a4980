#pragma once
// Connected components of particles (the paper's region growing, section 6.1): particles
// of the same group (a solid's body id) closer than a link radius are connected; each
// component is labelled with the smallest particle index in it, so that every algorithm and
// backend gives the same labels.
//
// Two algorithms on every backend:
// - label_propagation, the paper's parallel region growing: every particle takes the lowest
//   label among its linked neighbours and itself, until no label changes (Jacobi sweeps,
//   double-buffered); sweeps grow with the component's diameter in particles.
// - union_find, the fast path: ECL-CC style (Jaiganesh & Burtscher 2018) hooking of the
//   larger root under the smaller with compare-and-swap, finds with path halving, and
//   Afforest's sampling (Sutton et al. 2018): each member first hooks only its first two
//   links (down the grid's order), which makes nearly every body one component; a vote of
//   every 64th member finds each group's largest component, and only the members outside
//   it go through all their links (a link from a member inside to one outside is linked by
//   the one outside). A last pass points every member at its root. On the paper's test
//   bodies (bench_components; counted on the CPU) no member is left outside, so the work is
//   two links a member: 0.12 / 0.14 ms on an H100 for 2 x 70 000 / 4 x 35 000 particles,
//   half the time of hooking every link.
//
// A LinkGraph does the neighbour search once and keeps the links by stable particle id
// (both directions, for the sampling's second phase); labelling on it then reads the links
// only, the same way. That is right for rigid bodies, whose particles keep their
// distances: while members only leave (dissolve) or split off into new groups, the links
// among the members of a group stay exactly the grid's. The paper's region growing likewise
// reuses "the same neighbouring information" (section 6.1).
#include "solvo/backend.hpp"
#include "solvo/buffer.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/view.hpp"

namespace solvo {

enum class ComponentAlgorithm { label_propagation, union_find };
const char* to_string(ComponentAlgorithm a);

struct ComponentsResult {
  Index components = 0;  ///< distinct labels among the members
  int sweeps = 0;        ///< label propagation: sweeps until stable (union find: 0)
};

/// Labels the components among particles with group[i] >= 0 (others get -1), linking
/// particles of equal group within `link_radius` (at most the grid's support radius).
/// `grid` must be built for the current order of `x`. `labels` has one entry per particle.
ComponentsResult connected_components(Backend& backend, const GridView& grid, View<const Vec3> x,
                                      View<const std::int32_t> group, Real link_radius,
                                      View<Index> labels, ComponentAlgorithm algorithm);

/// The links between members (group >= 0) of equal group within a link radius, found once
/// with the grid and kept by the particles' stable ids: for every member, the members it
/// links to, those before it in the build's order first (a compressed row each).
class LinkGraph {
 public:
  /// `id` is the particle set's "id" column (unique, non-negative); `grid` must be built
  /// for the current order of `x`.
  LinkGraph(Backend& backend, const GridView& grid, View<const Vec3> x,
            View<const std::int32_t> group, View<const std::int32_t> id, Real link_radius);
  Index members() const { return members_; }
  std::int64_t links() const { return links_.size(); }
  Real link_radius() const { return link_radius_; }

 private:
  friend ComponentsResult connected_components(Backend&, const LinkGraph&, View<const std::int32_t>,
                                               View<const std::int32_t>, View<Index>);
  Index members_ = 0;
  Real link_radius_ = 0;
  Buffer<Index> slot_of_id_;  ///< member slot of each id, -1 for non-members
  Buffer<Index> row_start_;   ///< members + 1 offsets into links_
  Buffer<Index> links_;       ///< per member slot, the slots it links to (lower ones first)
  // Labelling's work space, by slot.
  mutable Buffer<std::int32_t> slot_group_;
  mutable Buffer<Index> parent_, index_of_, smallest_;
};

/// Labels as above (the smallest particle index of each component, -1 for non-members),
/// linking members of equal group that `graph` links: particles of the same group now
/// must have been members of one group when the graph was built (bodies split, never
/// merge). A member the graph does not know (it joined later) is an error.
ComponentsResult connected_components(Backend& backend, const LinkGraph& graph,
                                      View<const std::int32_t> group, View<const std::int32_t> id,
                                      View<Index> labels);

}  // namespace solvo
