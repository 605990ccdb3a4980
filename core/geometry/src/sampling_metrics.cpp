#include "solvo/geometry/sampling_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "point_index.hpp"
#include "solvo/sph/kernels.hpp"

namespace solvo::geometry {

namespace {
constexpr double pi = 3.14159265358979323846;
}

std::vector<double> bond_order_q6(const std::vector<Vec3>& x) {
  // Lechner & Dellago 2008: q_lm(i) = 1/12 sum over the 12 nearest j of Y_lm(r_ij);
  // qbar_lm(i) = the mean of q_lm over i and its 12 neighbours;
  // qbar_l(i) = sqrt(4 pi / (2l + 1) sum_m |qbar_lm(i)|^2).
  // Y_l,-m = (-1)^m conj(Y_lm), so m >= 0 suffices: |q_l,-m| = |q_lm|.
  constexpr int l = 6, nb = 12;
  const std::size_t n = x.size();
  std::vector<double> out(n, 0.0);
  if (n < std::size_t(nb + 1)) return out;
  detail::PointIndex index(x);
  std::vector<std::array<int, nb>> neighbours(n);
  std::vector<std::array<std::complex<double>, l + 1>> q(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
    const auto near = index.nearest(x[std::size_t(i)], nb + 1);
    int k = 0;
    std::array<std::complex<double>, l + 1> qi{};
    for (const auto& [j, d2] : near) {
      if (j == i || k == nb) continue;
      neighbours[std::size_t(i)][std::size_t(k++)] = j;
      const Vec3 r = x[std::size_t(j)] - x[std::size_t(i)];
      const double rn = std::sqrt(double(dot(r, r)));
      const double theta = std::acos(std::clamp(double(r.z) / rn, -1.0, 1.0));
      const double phi = std::atan2(double(r.y), double(r.x));
      for (int m = 0; m <= l; ++m)
        qi[std::size_t(m)] += std::sph_legendre(l, m, theta) * std::polar(1.0, m * phi);
    }
    for (auto& v : qi) v /= double(nb);
    q[std::size_t(i)] = qi;
  }
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
    std::array<std::complex<double>, l + 1> s = q[std::size_t(i)];
    for (int j : neighbours[std::size_t(i)])
      for (int m = 0; m <= l; ++m) s[std::size_t(m)] += q[std::size_t(j)][std::size_t(m)];
    double sum = std::norm(s[0]);
    for (int m = 1; m <= l; ++m) sum += 2 * std::norm(s[std::size_t(m)]);
    sum /= double((nb + 1) * (nb + 1));
    out[std::size_t(i)] = std::sqrt(4 * pi / (2 * l + 1) * sum);
  }
  return out;
}

SamplingMetrics measure_sampling(const std::vector<Vec3>& x, const SdfGrid& sdf, double volume,
                                 double support_factor) {
  SamplingMetrics m;
  const std::size_t n = x.size();
  m.count = std::int64_t(n);
  m.shape_volume = volume;
  if (n < 2) return m;
  m.spacing = std::cbrt(volume / double(n));
  m.fcc_distance = std::cbrt(std::sqrt(2.0) * volume / double(n));
  const double H = support_factor * m.spacing;
  detail::PointIndex index(x);
  const SdfView view = sdf.host_view();

  std::vector<double> nn(n), density(n), depth(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
    const Vec3 xi = x[std::size_t(i)];
    const auto near = index.nearest(xi, 2);
    double d2 = near.size() > 1 ? near[1].second : 0.0;
    for (const auto& [j, dd] : near)
      if (j != i) d2 = dd;  // the nearest other point (coincident points give 0)
    nn[std::size_t(i)] = std::sqrt(d2);
    depth[std::size_t(i)] = double(view.distance(xi));
    const sph::CubicSpline W{Real(H)};
    double rho = 0;
    for (int j : index.within(xi, H)) rho += double(W.W(norm2(xi - x[std::size_t(j)])));
    density[std::size_t(i)] = rho;
  }

  double sum_nn = 0, min_nn = nn[0], outer = -1e300, layer = 0;
  std::size_t layer_n = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum_nn += nn[i];
    if (nn[i] < min_nn || i == 0) {
      min_nn = nn[i];
      m.closest_pair_depth = depth[i];
    }
    outer = std::max(outer, depth[i]);
    if (depth[i] > -m.spacing) {
      layer += depth[i];
      ++layer_n;
    }
  }
  m.rho_avg = sum_nn / double(n) / m.fcc_distance;
  m.rho_min = min_nn / m.fcc_distance;
  m.outermost_distance = outer;
  m.surface_layer_distance = layer_n ? layer / double(layer_n) : 0.0;

  // Interior: the kernel support lies inside the shape.
  std::vector<int> interior;
  double mean = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (depth[i] < -H) {
      interior.push_back(int(i));
      mean += density[i];
    }
  m.interior_count = std::int64_t(interior.size());
  if (!interior.empty()) {
    mean /= double(interior.size());
    double var = 0;
    for (int i : interior)
      var += (density[std::size_t(i)] - mean) * (density[std::size_t(i)] - mean);
    m.density_std = std::sqrt(var / double(interior.size())) / mean;
    const std::vector<double> q6 = bond_order_q6(x);
    double s = 0;
    for (int i : interior) s += q6[std::size_t(i)];
    m.q6 = s / double(interior.size());
  }

  // Sampled volume: where the colour sum_j W / (interior mean density) reaches 1/2,
  // evaluated on the nodes of a grid of spacing/2 (splatted particle by particle).
  if (mean > 0) {
    const double cell = 0.5 * m.spacing;
    Aabb box;
    for (const Vec3& p : x) box.add(Vec3d{p.x, p.y, p.z});
    box = box.grown(H);
    int dims[3];
    for (int a = 0; a < 3; ++a) dims[a] = int(std::ceil(box.size()[a] / cell)) + 1;
    std::vector<float> colour(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2], 0.f);
    const sph::CubicSpline W{Real(H)};
    const int reach = int(std::ceil(H / cell));
    for (const Vec3& p : x) {
      const int c[3] = {int((p.x - box.lo.x) / cell), int((p.y - box.lo.y) / cell),
                        int((p.z - box.lo.z) / cell)};
      for (int k = std::max(0, c[2] - reach); k <= std::min(dims[2] - 1, c[2] + reach + 1); ++k)
        for (int j = std::max(0, c[1] - reach); j <= std::min(dims[1] - 1, c[1] + reach + 1); ++j)
          for (int i = std::max(0, c[0] - reach); i <= std::min(dims[0] - 1, c[0] + reach + 1);
               ++i) {
            const Vec3 node{Real(box.lo.x + i * cell), Real(box.lo.y + j * cell),
                            Real(box.lo.z + k * cell)};
            colour[(std::size_t(k) * dims[1] + j) * dims[0] + i] += float(W.W(norm2(node - p)));
          }
    }
    std::size_t inside = 0;
    for (float c : colour) inside += double(c) >= 0.5 * mean;
    m.sampled_volume = double(inside) * cell * cell * cell;
  }

  // Radial distribution of interior points deeper than 3 spacings, up to 3 spacings.
  m.rdf_dr = 0.05;
  const int bins = 60;
  m.rdf.assign(bins, 0.0);
  std::size_t centres = 0;
  const double rmax = 3 * m.spacing, dr = m.rdf_dr * m.spacing;
  for (std::size_t i = 0; i < n; ++i) {
    if (depth[i] >= -rmax) continue;
    ++centres;
    for (int j : index.within(x[i], rmax)) {
      if (std::size_t(j) == i) continue;
      const double r = std::sqrt(double(norm2(x[i] - x[std::size_t(j)])));
      const int b = int(r / dr);
      if (b < bins) m.rdf[std::size_t(b)] += 1;
    }
  }
  const double number_density = double(n) / volume;
  for (int b = 0; b < bins && centres; ++b) {
    const double r0 = b * dr, r1 = (b + 1) * dr;
    const double shell = 4.0 / 3.0 * pi * (r1 * r1 * r1 - r0 * r0 * r0);
    m.rdf[std::size_t(b)] /= double(centres) * number_density * shell;
  }
  return m;
}

}  // namespace solvo::geometry
