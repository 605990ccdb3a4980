#pragma once
// How a fluid solver searches its neighbours, the keys wcsph and dfsph declare alike: the
// grid's cells per support radius, the neighbour list's capacity and the skin that lets the
// grid and the list be reused over steps (NeighbourGrid, NeighbourList).
#include "solvo/parameters.hpp"
#include "solvo/simulation.hpp"

namespace solvo::sph {

struct NeighbourSearch {
  int cells_per_radius;  ///< 2: cells of h / 2; 1: cells of h
  int list_capacity;     ///< neighbours a particle's list holds; 0: no list
  double skin;           ///< in units of h: the grid is rebuilt when a particle moved skin h / 2
};

/// Declares grid_cells_per_radius, neighbour_list and neighbour_skin.
void declare_neighbour_search(Schema& s);
NeighbourSearch read_neighbour_search(const Parameters& p);
/// Asks the simulation for the search within the support radius h.
void request_neighbour_search(Simulation& sim, const NeighbourSearch& search, Real h);

}  // namespace solvo::sph
