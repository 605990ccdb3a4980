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

namespace {
/// The conducting particles: fluid and solid (phase), and heaters.
SOLVO_HD SOLVO_INLINE bool conducts(const melting::ConductionViews& v, Index i) {
  return v.phase[i] == phase::fluid || v.phase[i] == phase::solid || v.heater[i];
}
SOLVO_HD SOLVO_INLINE bool receives(const melting::ConductionViews& v, Index i) {
  return v.phase[i] == phase::fluid || v.phase[i] == phase::solid;
}
SOLVO_HD SOLVO_INLINE Real volume_of(const melting::ConductionViews& v, Index i) {
  return v.phase[i] == phase::fluid ? v.mass[i] / v.density[i] : v.volume[i];
}
SOLVO_HD SOLVO_INLINE Real conductivity_of(const melting::ConductionViews& v,
                                           const melting::ConductionSettings& s, Index i) {
  return v.phase[i] == phase::fluid ? s.fluid_conductivity : v.conductivity[i];
}
}  // namespace

void melting_conduction_rate(Backend& b, GridView grid, melting::ConductionViews v,
                             melting::ConductionSettings s) {
  const sph::CubicSpline kernel(s.h);
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        const std::int32_t ph = v.phase[i];
        if (ph != phase::fluid && ph != phase::solid) return;
        const melting::ConductionViews vv = v;
        const Real ka = conductivity_of(vv, s, i), ta = vv.temperature[i];
        const Real ma = ph == phase::fluid ? vv.mass[i] : vv.solid_mass[i];
        Real sum = 0;
        for_each_neighbour(grid, vv.x, vv.x[i], [&](Index j, Vec3 r, Real r2) {
          if (j == i || !conducts(vv, j) || (s.flux && vv.heater[j])) return;
          const Real kb = conductivity_of(vv, s, j);
          const Real kab = Real(4) * ka * kb / (ka + kb);
          const Real f = dot(r, kernel.grad(r, sqrt(r2))) / (r2 + s.eta2);
          sum += volume_of(vv, j) * kab * (ta - vv.temperature[j]) * f;
        });
        v.rate[i] = volume_of(vv, i) / ma * sum;
      });
}

void melting_flux_weights(Backend& b, GridView grid, melting::ConductionViews v,
                          melting::ConductionSettings s) {
  const sph::CubicSpline kernel(s.h);
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        if (!v.heater[i]) return;
        const melting::ConductionViews vv = v;
        const std::int32_t faces = vv.heater_faces[i];
        Real sum = 0;
        if (faces)
          for_each_neighbour(grid, vv.x, vv.x[i], [&](Index j, Vec3 r, Real r2) {
            if (receives(vv, j) && melting::faces_towards(faces, -r))
              sum += volume_of(vv, j) * kernel.W(r2);
          });
        v.heater_weight[i] = sum;
      });
}

void melting_flux_source(Backend& b, GridView grid, melting::ConductionViews v,
                         melting::ConductionSettings s) {
  const sph::CubicSpline kernel(s.h);
  const Real power = s.heat_flux * s.heater_area;  // q A_h (W)
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        const std::int32_t ph = v.phase[i];
        if (ph != phase::fluid && ph != phase::solid) return;
        const melting::ConductionViews vv = v;
        Real sum = 0;
        for_each_neighbour(grid, vv.x, vv.x[i], [&](Index j, Vec3 r, Real r2) {
          if (!vv.heater[j] || !(vv.heater_weight[j] > 0)) return;
          if (!melting::faces_towards(vv.heater_faces[j], r)) return;
          sum += kernel.W(r2) / vv.heater_weight[j];
        });
        if (sum > 0) {
          const Real ma = ph == phase::fluid ? vv.mass[i] : vv.solid_mass[i];
          v.rate[i] += power * volume_of(vv, i) / ma * sum;
        }
      });
}

void melting_conduction_update(Backend& b, melting::ConductionViews v,
                               melting::ConductionSettings s, Real dt) {
  parallel_for(
      b, v.n, SOLVO_LAMBDA(Index i) {
        const std::int32_t ph = v.phase[i];
        if (ph != phase::fluid && ph != phase::solid) return;
        const Real e = v.enthalpy[i] + dt * v.rate[i];
        v.enthalpy[i] = e;
        v.temperature[i] = melting::temperature_of(e, v.heat_capacity[i], v.melting_temperature[i],
                                                   v.latent_heat[i], s.fluid_heat_capacity);
      });
}

SOLVO_KERNELS_END
