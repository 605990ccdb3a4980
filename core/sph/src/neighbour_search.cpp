#include "solvo/sph/neighbour_search.hpp"

namespace solvo::sph {

void declare_neighbour_search(Schema& s) {
  s.integer("grid_cells_per_radius", 2,
            "neighbour grid cells per support radius: 2 (cells of h/2, about 30 % faster SPH sums "
            "on the CPU) or 1 (cells of h, a cheaper grid build)")
      .range(1, 2);
  s.integer("neighbour_list", 96,
            "capacity of the neighbour list: the density pass records each fluid particle's "
            "neighbours (up to this many; beyond, the grid is scanned again) for the passes after "
            "it; 0: every pass scans the grid")
      .range(0, 1024);
  s.real("neighbour_skin", 0.0, "1",
         "extra search radius, in units of the support radius h, that lets the neighbour grid "
         "and list be reused over steps: they are rebuilt when some particle has moved skin h / 2 "
         "since the last build (Verlet's list; on a GPU each step then waits for the one before "
         "to finish); 0: rebuilt every step")
      .range(0, 1);
}

NeighbourSearch read_neighbour_search(const Parameters& p) {
  return {int(p.integer("grid_cells_per_radius")), int(p.integer("neighbour_list")),
          p.real("neighbour_skin")};
}

void request_neighbour_search(Simulation& sim, const NeighbourSearch& search, Real h) {
  sim.request_neighbours(h, search.cells_per_radius, Real(search.skin) * h);
}

}  // namespace solvo::sph
