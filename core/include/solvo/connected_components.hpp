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
//   larger root under the smaller with compare-and-swap, finds with path halving, then one
//   pass that points every particle at its root. Near-linear work, three kernel launches.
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

}  // namespace solvo
