#pragma once
// Shapes are signed distance functions on the host: negative inside, positive outside,
// |d| the distance to the surface (exact for the primitives; a bound inside CSG
// combinations, exact near their surfaces away from the seams). Samplers never call them
// directly: an SdfGrid evaluates a shape once on a grid and kernels read that.
//
// Primitives follow the closed forms collected by Quilez ("distance functions",
// iquilezles.org); every primitive is centred at the origin with its axis along y (the
// up direction of our scenes) and placed by a Transform.
#include <any>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solvo/geometry/aabb.hpp"
#include "solvo/geometry/mat3.hpp"
#include "solvo/parameters.hpp"

namespace solvo::geometry {

class Shape {
 public:
  virtual ~Shape() = default;
  /// Signed distance from p to the surface (m).
  virtual double distance(const Vec3d& p) const = 0;
  /// Distances at start + i step, i < n, into out[i]: how grids evaluate shapes, so that
  /// meshes can start each closest-point search from the previous point's answer.
  virtual void distance_along(const Vec3d& start, const Vec3d& step, int n, double* out) const {
    for (int i = 0; i < n; ++i) out[i] = distance(start + double(i) * step);
  }
  /// A box containing the whole shape.
  virtual Aabb bounds() const = 0;
  /// The enclosed volume (m^3) where it is known exactly, else nothing (an SdfGrid then
  /// integrates it).
  virtual std::optional<double> volume() const = 0;
  /// A canonical text that identifies the shape, transform included: equal keys mean equal
  /// shapes (cache keys hash it; meshes put their content hash in it).
  virtual std::string key() const = 0;
};

using ShapePtr = std::shared_ptr<const Shape>;

/// The shape a plugin declared with Schema::shape(key, ...), as the scene gave it; nullptr
/// where an optional shape was left out.
inline ShapePtr shape_parameter(const Parameters& p, const std::string& key) {
  const std::any& value = p.object(key);
  return value.has_value() ? std::any_cast<ShapePtr>(value) : nullptr;
}

ShapePtr make_sphere(double radius);
/// `size`: full edge lengths.
ShapePtr make_box(const Vec3d& size);
/// A box of full size `size` whose edges are rounded with radius `rim`.
ShapePtr make_rounded_box(const Vec3d& size, double rim);
/// Axis along y, `height` end to end.
ShapePtr make_cylinder(double radius, double height);
/// An antacid tablet: a cylinder of `radius` and `height` whose two rims are rounded with
/// radius `rim` (< min(radius, height / 2)).
ShapePtr make_pill(double radius, double height, double rim);
/// A segment of `length` along y, swept by a ball of `radius`.
ShapePtr make_capsule(double radius, double length);
/// In the xz plane: `major` from the axis to the tube's centre, `minor` the tube radius.
ShapePtr make_torus(double major, double minor);

/// Union, difference (a minus the others) and intersection.
ShapePtr make_union(std::vector<ShapePtr> parts);
ShapePtr make_difference(ShapePtr base, std::vector<ShapePtr> removed);
ShapePtr make_intersection(std::vector<ShapePtr> parts);

/// x_world = translation + rotation * (scale * x_local).
struct Transform {
  Vec3d translation{0, 0, 0};
  Mat3d rotation = Mat3d::identity();
  double scale = 1;
  bool is_identity() const;
  /// From Euler angles in degrees, applied about x, then y, then z.
  static Mat3d rotation_from_degrees(const Vec3d& degrees);
};
ShapePtr make_transformed(ShapePtr shape, const Transform& transform);

}  // namespace solvo::geometry
