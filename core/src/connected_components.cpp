#include "solvo/connected_components.hpp"

#include "connected_components_kernels.hpp"

namespace solvo {

const char* to_string(ComponentAlgorithm a) {
  return a == ComponentAlgorithm::label_propagation ? "label_propagation" : "union_find";
}

ComponentsResult connected_components(Backend& b, const GridView& grid, View<const Vec3> x,
                                      View<const std::int32_t> group, Real link_radius,
                                      View<Index> labels, ComponentAlgorithm algorithm) {
  if (group.size != x.size || labels.size != x.size)
    throw Error("connected components: positions, groups and labels differ in length");
  if (!(link_radius > 0) || link_radius * link_radius > grid.radius2 * Real(1.0001))
    throw Error(
        "connected components: the link radius must be positive and at most the "
        "grid's support radius");
  const Real link2 = link_radius * link_radius;
  ComponentsResult r;
  if (algorithm == ComponentAlgorithm::union_find) {
    SOLVO_RUN_KERNEL(b, components_union_find, grid, x, group, link2, labels);
  } else {
    Buffer<Index> other(b, x.size);
    SOLVO_RUN_KERNEL(b, components_init, group, labels);
    View<Index> in = labels, out = other.view();
    for (;;) {
      ++r.sweeps;
      const Index changed = SOLVO_RUN_KERNEL(b, components_propagate, grid, x, group, link2,
                                             View<const Index>(in), out);
      std::swap(in, out);
      if (changed == 0) break;
    }
    if (in.data != labels.data) b.copy(labels.data, in.data, std::size_t(x.size) * sizeof(Index));
  }
  r.components = SOLVO_RUN_KERNEL(b, components_count, View<const Index>(labels));
  return r;
}

}  // namespace solvo
