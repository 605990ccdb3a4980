#include "solvo/connected_components.hpp"

#include <string>

#include "connected_components_kernels.hpp"

namespace solvo {

const char* to_string(ComponentAlgorithm a) {
  return a == ComponentAlgorithm::label_propagation ? "label_propagation" : "union_find";
}

namespace {
void check_link_radius(const GridView& grid, Real link_radius) {
  if (!(link_radius > 0) || link_radius * link_radius > grid.radius2 * Real(1.0001))
    throw Error(
        "connected components: the link radius must be positive and at most the "
        "grid's support radius");
}
}  // namespace

ComponentsResult connected_components(Backend& b, const GridView& grid, View<const Vec3> x,
                                      View<const std::int32_t> group, Real link_radius,
                                      View<Index> labels, ComponentAlgorithm algorithm) {
  if (group.size != x.size || labels.size != x.size)
    throw Error("connected components: positions, groups and labels differ in length");
  check_link_radius(grid, link_radius);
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

LinkGraph::LinkGraph(Backend& b, const GridView& grid, View<const Vec3> x,
                     View<const std::int32_t> group, View<const std::int32_t> id, Real link_radius)
    : link_radius_(link_radius) {
  if (group.size != x.size || id.size != x.size)
    throw Error("link graph: positions, groups and ids differ in length");
  check_link_radius(grid, link_radius);
  const Real link2 = link_radius * link_radius;
  const Index n = x.size;
  Buffer<Index> offset(b, n + 1), slot(b, n + 1);  // ending with the totals
  SOLVO_RUN_KERNEL(b, links_count, grid, x, group, link2, offset.view(), slot.view());
  const Index total = offset.at(n);
  members_ = slot.at(n);
  const std::int32_t max_id = SOLVO_RUN_KERNEL(b, links_max_id, id);
  slot_of_id_.resize(b, Index(max_id) + 1);
  row_start_.resize(b, members_ + 1);
  links_.resize(b, total);
  SOLVO_RUN_KERNEL(b, links_fill, grid, x, group, id, link2, View<const Index>(slot.view()),
                   View<const Index>(offset.view()), slot_of_id_.view(), row_start_.view(),
                   links_.view());
  slot_group_.resize(b, members_);
  parent_.resize(b, members_);
  index_of_.resize(b, members_);
  smallest_.resize(b, members_);
}

ComponentsResult connected_components(Backend& b, const LinkGraph& graph,
                                      View<const std::int32_t> group, View<const std::int32_t> id,
                                      View<Index> labels) {
  if (id.size != group.size || labels.size != group.size)
    throw Error("connected components: groups, ids and labels differ in length");
  const unsigned long long counts = SOLVO_RUN_KERNEL(
      b, links_union_find, View<const Index>(graph.slot_of_id_.view()),
      View<const Index>(graph.row_start_.view()), View<const Index>(graph.links_.view()), group, id,
      graph.slot_group_.view(), graph.parent_.view(), graph.index_of_.view(),
      graph.smallest_.view(), labels);
  const auto unknown = counts >> 32;
  if (unknown > 0)
    throw Error("connected components: " + std::to_string(unknown) +
                " members joined after the link graph was built; build it again");
  ComponentsResult r;
  r.components = Index(counts & 0xffffffffull);
  return r;
}

}  // namespace solvo
