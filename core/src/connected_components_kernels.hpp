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
/// Union-find hooking of every link, then every member pointed at its root.
SOLVO_DECLARE_KERNEL(void, components_union_find,
                     (Backend & b, GridView grid, View<const Vec3> x,
                      View<const std::int32_t> group, Real link2, View<Index> parent))
/// Members whose label is their own index: one per component.
SOLVO_DECLARE_KERNEL(Index, components_count, (Backend & b, View<const Index> labels))
