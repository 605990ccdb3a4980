#include "solvo/geometry/sdf_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "solvo/error.hpp"

namespace solvo::geometry {

namespace {

std::string grid_key(const Shape& shape, double cell, double margin) {
  std::ostringstream s;
  s.precision(17);
  s << shape.key() << "|cell=" << cell << "|margin=" << margin << "|real=" << sizeof(Real);
  return s.str();
}

}  // namespace

SdfGrid SdfGrid::evaluate(const Shape& shape, double cell, double margin) {
  if (!(cell > 0) || !std::isfinite(cell)) throw Error("sdf grid: the cell size must be positive");
  const Aabb box = shape.bounds().grown(margin);
  SdfGrid g;
  g.cell_ = cell;
  g.origin_ = box.lo;
  std::int64_t total = 1;
  for (int a = 0; a < 3; ++a) {
    g.n_[a] = std::max(3, int(std::ceil(box.size()[a] / cell)) + 1);
    g.n_[a] += 1 - g.n_[a] % 2;  // odd, so that every other node forms the coarse grid
    total *= g.n_[a];
  }
  if (total > (std::int64_t(1) << 31))
    throw Error("sdf grid: " + std::to_string(total) +
                " nodes is too many; use a coarser particle spacing");
  g.values_.resize(std::size_t(total));
  const int nx = g.n_[0], ny = g.n_[1], nz = g.n_[2];
  const int cx = nx / 2 + 1, cy = ny / 2 + 1, cz = nz / 2 + 1;

  // Narrow band: the shape is evaluated exactly on a grid of twice the cell, and on the
  // fine nodes only where that coarse field says the surface may be near. Far from it the
  // trilinear coarse value stands: a distance is 1-Lipschitz, so it is off by less than a
  // coarse cell diagonal and has the right sign beyond twice that. Far closest-point
  // queries are the costly ones for meshes (their search ball holds many triangles).
  // Host-side preprocessing: the shape is host code (CGAL for meshes), so these loops are
  // OpenMP on the host whatever backend the simulation runs on.
  std::vector<double> coarse(std::size_t(cx) * cy * cz);
#pragma omp parallel for schedule(dynamic, 4)
  for (std::int64_t r = 0; r < std::int64_t(cy) * cz; ++r) {
    const std::int64_t j = r % cy, k = r / cy;
    const Vec3d start = g.origin_ + Vec3d{0, double(2 * j) * cell, double(2 * k) * cell};
    shape.distance_along(start, {2 * cell, 0, 0}, cx, coarse.data() + r * cx);
  }
  const double band = 2 * std::sqrt(3.0) * 2 * cell;
#pragma omp parallel
  {
    std::vector<double> approx(static_cast<std::size_t>(nx)), exact(static_cast<std::size_t>(nx));
#pragma omp for schedule(dynamic, 4)
    for (std::int64_t r = 0; r < std::int64_t(ny) * nz; ++r) {
      const int j = int(r % ny), k = int(r / ny);
      const int j0 = std::min(j / 2, cy - 2), k0 = std::min(k / 2, cz - 2);
      const double wy = 0.5 * (j - 2 * j0), wz = 0.5 * (k - 2 * k0);
      for (int i = 0; i < nx; ++i) {
        const int i0 = std::min(i / 2, cx - 2);
        const double wx = 0.5 * (i - 2 * i0);
        auto c = [&](int a, int b, int e) {
          return coarse[(std::size_t(k0 + e) * cy + std::size_t(j0 + b)) * cx +
                        std::size_t(i0 + a)];
        };
        const double y0 = (c(0, 0, 0) * (1 - wx) + c(1, 0, 0) * wx) * (1 - wy) +
                          (c(0, 1, 0) * (1 - wx) + c(1, 1, 0) * wx) * wy;
        const double y1 = (c(0, 0, 1) * (1 - wx) + c(1, 0, 1) * wx) * (1 - wy) +
                          (c(0, 1, 1) * (1 - wx) + c(1, 1, 1) * wx) * wy;
        approx[std::size_t(i)] = y0 * (1 - wz) + y1 * wz;
      }
      Real* out = g.values_.data() + r * nx;
      // Exact values on the runs of nodes inside the band, a run per search chain.
      for (int i = 0; i < nx;) {
        if (std::fabs(approx[std::size_t(i)]) > band) {
          out[i] = Real(approx[std::size_t(i)]);
          ++i;
          continue;
        }
        int e = i;
        while (e < nx && std::fabs(approx[std::size_t(e)]) <= band) ++e;
        const Vec3d start = g.origin_ + Vec3d{double(i) * cell, double(j) * cell, double(k) * cell};
        shape.distance_along(start, {cell, 0, 0}, e - i, exact.data());
        for (int q = i; q < e; ++q) out[q] = Real(exact[std::size_t(q - i)]);
        i = e;
      }
    }
  }
  return g;
}

std::string SdfGrid::serialise() const {
  std::string out;
  auto put = [&out](const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); };
  put(&origin_, sizeof origin_);
  put(&cell_, sizeof cell_);
  put(n_, sizeof n_);
  put(values_.data(), values_.size() * sizeof(Real));
  return out;
}

bool SdfGrid::deserialise(const std::string& bytes) {
  constexpr std::size_t head = sizeof origin_ + sizeof cell_ + sizeof n_;
  if (bytes.size() < head) return false;
  std::memcpy(&origin_, bytes.data(), sizeof origin_);
  std::memcpy(&cell_, bytes.data() + sizeof origin_, sizeof cell_);
  std::memcpy(n_, bytes.data() + sizeof origin_ + sizeof cell_, sizeof n_);
  if (n_[0] < 2 || n_[1] < 2 || n_[2] < 2) return false;
  const std::size_t total = std::size_t(n_[0]) * std::size_t(n_[1]) * std::size_t(n_[2]);
  if (bytes.size() != head + total * sizeof(Real)) return false;
  values_.resize(total);
  std::memcpy(values_.data(), bytes.data() + head, total * sizeof(Real));
  return true;
}

SdfGrid SdfGrid::cached(const Shape& shape, double cell, double margin, const Cache& cache,
                        bool* from_cache) {
  if (from_cache) *from_cache = false;
  const std::string key = grid_key(shape, cell, margin);
  // Only meshes are worth caching: analytic shapes evaluate faster than a file reads.
  if (key.find("mesh(") == std::string::npos) return evaluate(shape, cell, margin);
  if (auto bytes = cache.read("sdf", key)) {
    SdfGrid g;
    if (g.deserialise(*bytes)) {
      if (from_cache) *from_cache = true;
      return g;
    }
  }
  SdfGrid g = evaluate(shape, cell, margin);
  cache.write("sdf", key, g.serialise());
  return g;
}

SdfView SdfGrid::host_view() const {
  SdfView v;
  v.origin = {Real(origin_.x), Real(origin_.y), Real(origin_.z)};
  v.cell = Real(cell_);
  v.inv_cell = Real(1 / cell_);
  v.nx = n_[0];
  v.ny = n_[1];
  v.nz = n_[2];
  v.values = values_.data();
  return v;
}

double SdfGrid::distance(const Vec3d& p) const {
  return double(host_view().distance({Real(p.x), Real(p.y), Real(p.z)}));
}

double SdfGrid::min_value() const {
  return values_.empty() ? 0.0 : double(*std::min_element(values_.begin(), values_.end()));
}

double SdfGrid::volume() const {
  double v = 0;
  for (Real d : values_) v += std::clamp(0.5 - double(d) / cell_, 0.0, 1.0);
  return v * cell_ * cell_ * cell_;
}

DeviceSdf::DeviceSdf(Backend& backend, const SdfGrid& grid)
    : values_(backend, grid.values()), view_(grid.host_view()) {
  view_.values = values_.data();
}

}  // namespace solvo::geometry
