#pragma once
// Quality figures of a set of samples inside a shape (`solvo sample` prints them, tests
// assert the goals for the sph sampler). Distances are normalised by the nearest-neighbour
// distance of the face-centred cubic packing of the same number density,
// d_fcc = (sqrt(2) V / N)^(1/3), as in the blue-noise literature.
#include <cstdint>
#include <string>
#include <vector>

#include "solvo/geometry/sdf_grid.hpp"
#include "solvo/vec3.hpp"

namespace solvo::geometry {

struct SamplingMetrics {
  std::int64_t count = 0;
  double shape_volume = 0;            ///< m^3
  double spacing = 0;                 ///< (V / N)^(1/3), m
  double fcc_distance = 0;            ///< (sqrt(2) V / N)^(1/3), m
  double rho_min = 0;                 ///< smallest nearest-neighbour distance / d_fcc
  double rho_avg = 0;                 ///< mean nearest-neighbour distance / d_fcc
  double closest_pair_depth = 0;      ///< signed distance of a sample of the closest pair (m)
  std::int64_t interior_count = 0;    ///< samples deeper than the kernel support
  double density_std = 0;             ///< relative standard deviation of the SPH density, interior
  double outermost_distance = 0;      ///< largest signed distance of a sample (m, <= 0 inside)
  double surface_layer_distance = 0;  ///< mean signed distance of samples within one spacing
  double sampled_volume = 0;          ///< volume where the samples' SPH colour is >= 1/2, m^3
  double q6 = 0;  ///< averaged bond order q6-bar (Lechner & Dellago 2008), interior
  /// Radial distribution function of interior samples: g at r = (i + 1/2) dr.
  double rdf_dr = 0;  ///< bin width in units of `spacing`
  std::vector<double> rdf;
};

/// Measures `x` (samples inside the shape given by `sdf`, of volume `volume`). The SPH
/// density uses the cubic spline with support `support_factor` spacings.
SamplingMetrics measure_sampling(const std::vector<Vec3>& x, const SdfGrid& sdf, double volume,
                                 double support_factor = 2.0);

/// The averaged bond-orientational order q6-bar of each point (12 nearest neighbours).
std::vector<double> bond_order_q6(const std::vector<Vec3>& x);

}  // namespace solvo::geometry
