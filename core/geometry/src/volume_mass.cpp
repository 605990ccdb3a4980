#include "solvo/geometry/volume_mass.hpp"

#include "point_index.hpp"
#include "solvo/error.hpp"
#include "solvo/sph/kernels.hpp"

namespace solvo::geometry {

VolumeMass compute_volume_mass(const std::vector<Vec3>& x, const SdfGrid& sdf, double volume,
                               double density, double support) {
  if (x.empty()) throw Error("volume mass: the solid has no particles");
  if (!(volume > 0) || !(density > 0) || !(support > 0))
    throw Error("volume mass: volume, density and support radius must be positive");
  const std::size_t n = x.size();
  VolumeMass out;
  out.particle_mass = density * volume / double(n);  // m_s
  const double v_s = volume / double(n);             // v_s = V / N
  out.volume_mass.assign(n, Real(out.particle_mass));
  out.surface.assign(n, 1);

  const SdfView view = sdf.host_view();
  detail::PointIndex all(x);
  const sph::Poly6 W{Real(support)};
  std::vector<int> interior;
  for (std::size_t i = 0; i < n; ++i)
    if (double(view.distance(x[i])) < -support) interior.push_back(int(i));
  out.interior = interior.size();
  if (interior.empty()) return out;

#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < std::int64_t(interior.size()); ++k) {
    const std::size_t i = std::size_t(interior[std::size_t(k)]);
    double rho = 0;  // Eq. 4: rho_s = sum_b m_s W(x_s - x_b, h)
    for (int b : all.within(x[i], support))
      rho += out.particle_mass * double(W.W(norm2(x[i] - x[std::size_t(b)])));
    out.volume_mass[i] = Real(v_s * rho);  // m_vs = v_s rho_s
    out.surface[i] = 0;
  }
  // Near the surface rho_s lacks neighbours: take the nearest interior particle's value.
  detail::PointIndex inner(x, &interior);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
    if (!out.surface[std::size_t(i)]) continue;
    const int j = inner.nearest(x[std::size_t(i)], 1).front().first;
    out.volume_mass[std::size_t(i)] = out.volume_mass[std::size_t(j)];
  }
  return out;
}

}  // namespace solvo::geometry
