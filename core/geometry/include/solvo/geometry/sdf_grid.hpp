#pragma once
// A shape's signed distance evaluated once on the nodes of a regular grid (host), kept for
// trilinear lookups on any backend (DeviceSdf). Mesh distances are costly, so grids of
// shapes holding a mesh are cached on disk, keyed by the shape (mesh content hash and
// transform included) and the grid.
#include <cstdint>
#include <string>
#include <vector>

#include "solvo/backend.hpp"
#include "solvo/buffer.hpp"
#include "solvo/geometry/cache.hpp"
#include "solvo/geometry/sdf_view.hpp"
#include "solvo/geometry/shape.hpp"

namespace solvo::geometry {

class SdfGrid {
 public:
  SdfGrid() = default;
  /// Evaluates `shape` at the nodes of a grid of spacing `cell` covering its bounds grown
  /// by `margin` (in parallel on the host).
  static SdfGrid evaluate(const Shape& shape, double cell, double margin);

  /// evaluate(), or for shapes holding a mesh the grid `cache` kept from an earlier
  /// evaluation of the same shape and grid. `from_cache` says which happened.
  static SdfGrid cached(const Shape& shape, double cell, double margin, const Cache& cache,
                        bool* from_cache = nullptr);

  /// The grid as bytes, and back (false when the bytes are not a grid).
  std::string serialise() const;
  bool deserialise(const std::string& bytes);

  /// Trilinear lookup on the host, the same arithmetic as SdfView::distance.
  double distance(const Vec3d& p) const;
  SdfView host_view() const;

  Vec3d origin() const { return origin_; }
  double cell() const { return cell_; }
  int nodes(int axis) const { return n_[axis]; }
  const std::vector<Real>& values() const { return values_; }
  /// The smallest node value: minus the radius of the largest inscribed ball, roughly.
  double min_value() const;
  /// Volume where the field is negative, each node weighing cell^3 times a linear ramp
  /// across the surface: second-order accurate for smooth shapes.
  double volume() const;

 private:
  Vec3d origin_{0, 0, 0};
  double cell_ = 0;
  int n_[3] = {0, 0, 0};
  std::vector<Real> values_;
};

/// An SdfGrid copied to a backend.
class DeviceSdf {
 public:
  DeviceSdf(Backend& backend, const SdfGrid& grid);
  const SdfView& view() const { return view_; }

 private:
  Buffer<Real> values_;
  SdfView view_;
};

}  // namespace solvo::geometry
