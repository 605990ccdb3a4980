// Union, difference, intersection and rigid transform with uniform scale. Union (min),
// difference (max(a, -b)) and intersection (max(a, b)) are exact distances outside and near the
// surface away from the seams, and bounds elsewhere, which is all an SdfGrid near the surface
// needs.
#include <cmath>
#include <sstream>

#include "solvo/error.hpp"
#include "solvo/geometry/shape.hpp"

namespace solvo::geometry {

namespace {

/// The first shape combined with the others: union min(a, b), difference max(a, -b),
/// intersection max(a, b).
class Boolean final : public Shape {
 public:
  enum Op { unite, subtract, intersect };
  Boolean(Op op, std::vector<ShapePtr> parts) : op_(op), parts_(std::move(parts)) {}
  double distance(const Vec3d& p) const override {
    double d = parts_[0]->distance(p);
    for (std::size_t i = 1; i < parts_.size(); ++i) d = combine(d, parts_[i]->distance(p));
    return d;
  }
  void distance_along(const Vec3d& start, const Vec3d& step, int n, double* out) const override {
    parts_[0]->distance_along(start, step, n, out);
    std::vector<double> other(static_cast<std::size_t>(n));
    for (std::size_t k = 1; k < parts_.size(); ++k) {
      parts_[k]->distance_along(start, step, n, other.data());
      for (int i = 0; i < n; ++i) out[i] = combine(out[i], other[std::size_t(i)]);
    }
  }
  Aabb bounds() const override {
    if (op_ == subtract) return parts_[0]->bounds();
    Aabb b = parts_[0]->bounds();
    for (std::size_t i = 1; i < parts_.size(); ++i) {
      const Aabb o = parts_[i]->bounds();
      if (op_ == unite) {
        b.add(o);
      } else {
        b.lo = {std::fmax(b.lo.x, o.lo.x), std::fmax(b.lo.y, o.lo.y), std::fmax(b.lo.z, o.lo.z)};
        b.hi = {std::fmin(b.hi.x, o.hi.x), std::fmin(b.hi.y, o.hi.y), std::fmin(b.hi.z, o.hi.z)};
      }
    }
    return b;
  }
  std::optional<double> volume() const override {
    if (parts_.size() == 1) return parts_[0]->volume();
    return std::nullopt;
  }
  std::string key() const override {
    std::string k = op_ == unite ? "union(" : op_ == subtract ? "difference(" : "intersection(";
    for (const auto& s : parts_) k += s->key() + ";";
    return k + ")";
  }

 private:
  double combine(double a, double b) const {
    return op_ == unite ? std::fmin(a, b) : op_ == subtract ? std::fmax(a, -b) : std::fmax(a, b);
  }
  Op op_;
  std::vector<ShapePtr> parts_;
};

class Transformed final : public Shape {
 public:
  Transformed(ShapePtr shape, const Transform& t)
      : shape_(std::move(shape)), t_(t), inverse_rotation_(t.rotation.transposed()) {}
  double distance(const Vec3d& p) const override {
    const Vec3d local = (1.0 / t_.scale) * (inverse_rotation_ * (p - t_.translation));
    return t_.scale * shape_->distance(local);
  }
  void distance_along(const Vec3d& start, const Vec3d& step, int n, double* out) const override {
    // An affine map takes the line to a line.
    const Vec3d local = (1.0 / t_.scale) * (inverse_rotation_ * (start - t_.translation));
    const Vec3d local_step = (1.0 / t_.scale) * (inverse_rotation_ * step);
    shape_->distance_along(local, local_step, n, out);
    for (int i = 0; i < n; ++i) out[i] *= t_.scale;
  }
  Aabb bounds() const override {
    const Aabb b = shape_->bounds();
    Aabb out;
    for (int c = 0; c < 8; ++c) {
      const Vec3d corner{c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y, c & 4 ? b.hi.z : b.lo.z};
      out.add(t_.translation + t_.rotation * (t_.scale * corner));
    }
    return out;
  }
  std::optional<double> volume() const override {
    auto v = shape_->volume();
    if (v) return *v * t_.scale * t_.scale * t_.scale;
    return std::nullopt;
  }
  std::string key() const override {
    std::ostringstream s;
    s.precision(17);
    s << "transform(" << to_string(t_.translation) << ",[";
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) s << t_.rotation.m[i][j] << ",";
    s << "]," << t_.scale << ";" << shape_->key() << ")";
    return s.str();
  }

 private:
  ShapePtr shape_;
  Transform t_;
  Mat3d inverse_rotation_;
};

}  // namespace

bool Transform::is_identity() const {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (rotation.m[i][j] != (i == j ? 1.0 : 0.0)) return false;
  return scale == 1 && translation.x == 0 && translation.y == 0 && translation.z == 0;
}

Mat3d Transform::rotation_from_degrees(const Vec3d& deg) {
  const double k = 3.14159265358979323846 / 180;
  const double cx = std::cos(deg.x * k), sx = std::sin(deg.x * k);
  const double cy = std::cos(deg.y * k), sy = std::sin(deg.y * k);
  const double cz = std::cos(deg.z * k), sz = std::sin(deg.z * k);
  const Mat3d rx{{{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}}};
  const Mat3d ry{{{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}}};
  const Mat3d rz{{{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}}};
  return rz * (ry * rx);
}

ShapePtr make_union(std::vector<ShapePtr> parts) {
  if (parts.empty()) throw Error("union: needs at least one shape");
  return std::make_shared<Boolean>(Boolean::unite, std::move(parts));
}

ShapePtr make_difference(ShapePtr base, std::vector<ShapePtr> removed) {
  removed.insert(removed.begin(), std::move(base));
  return std::make_shared<Boolean>(Boolean::subtract, std::move(removed));
}

ShapePtr make_intersection(std::vector<ShapePtr> parts) {
  if (parts.empty()) throw Error("intersection: needs at least one shape");
  return std::make_shared<Boolean>(Boolean::intersect, std::move(parts));
}

ShapePtr make_transformed(ShapePtr shape, const Transform& t) {
  if (!(t.scale > 0)) throw Error("transform: scale must be positive");
  if (t.is_identity()) return shape;
  return std::make_shared<Transformed>(std::move(shape), t);
}

}  // namespace solvo::geometry
