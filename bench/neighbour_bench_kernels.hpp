#pragma once
#include "solvo/kernel.hpp"
#include "solvo/neighbour_grid.hpp"

/// density[i] = sum_j (h^2 - r^2)^3 over neighbours: the shape of a poly6 density sum.
SOLVO_DECLARE_KERNEL(void, bench_density_pass,
                     (Backend & b, GridView grid, View<const Vec3> x, Real* density))
