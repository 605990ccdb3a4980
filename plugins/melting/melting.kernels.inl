// Compiled once per backend by solvo_add_kernels(); see melting_kernels.hpp.
#include "melting_kernels.hpp"
#include "solvo/phase.hpp"
#include "solvo/sph/kernels.hpp"

SOLVO_KERNELS_BEGIN

void melting_heater_temperature(Backend& b, melting::Views v, melting::HeaterField f) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (v.heater[i]) v.temperature[i] = f.theta0 + dot(f.gradient, v.x[i] - f.centre);
      });
}

void melting_heater_cells(Backend& b, GridView grid, melting::Views v, std::uint8_t* cells) {
  const std::int32_t* heater = v.heater;
  const Index* start = grid.cell_start;
  parallel_for(
      b, Index(grid.nx) * grid.ny * grid.nz, SOLVO_LAMBDA(Index c) {
        std::uint8_t any = 0;
        for (Index j = start[c]; j < start[c + 1] && !any; ++j) any = heater[j] != 0;
        cells[c] = any;
      });
}

void melting_heat(Backend& b, GridView grid, const std::uint8_t* heater_cells, melting::Views v,
                  melting::Settings s, Real dt) {
  const sph::Poly6 w(s.h);
  const Real factor = dt * s.rate * s.heater_volume;
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (v.phase[i] != phase::solid) return;
        Real sum = 0;
        const melting::Views vv = v;
        // Only cells that hold heater particles: a particle far from the pan scans none.
        for_each_neighbour_in(grid, heater_cells, vv.x, vv.x[i], [&](Index j, Vec3, Real r2) {
          if (vv.heater[j]) sum += vv.temperature[j] * w.W(r2);
        });
        if (sum > 0) v.energy[i] += factor * v.volume_mass[i] * sum;  // Eq. 6
      });
}

SOLVO_KERNELS_END
