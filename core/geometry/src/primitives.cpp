// Analytic signed distance primitives (Quilez, "distance functions") with their exact
// volumes (Steiner's formula for the rounded ones).
#include <cmath>
#include <sstream>

#include "solvo/error.hpp"
#include "solvo/geometry/shape.hpp"

namespace solvo::geometry {

std::string to_string(Vec3d v) {
  std::ostringstream s;
  s.precision(17);
  s << "[" << v.x << ", " << v.y << ", " << v.z << "]";
  return s.str();
}

namespace {

constexpr double pi = 3.14159265358979323846;

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

double length2d(double a, double b) {
  return std::sqrt(a * a + b * b);
}

/// Distance to an axis-aligned box of half extents b centred at the origin.
double box_distance(const Vec3d& p, const Vec3d& b) {
  const Vec3d q = abs(p) - b;
  return norm(max(q, 0.0)) + std::fmin(std::fmax(q.x, std::fmax(q.y, q.z)), 0.0);
}

/// Distance to a capped cylinder along y of radius r and half height hh.
double cylinder_distance(const Vec3d& p, double r, double hh) {
  const double dx = length2d(p.x, p.z) - r, dy = std::fabs(p.y) - hh;
  return std::fmin(std::fmax(dx, dy), 0.0) + length2d(std::fmax(dx, 0.0), std::fmax(dy, 0.0));
}

Aabb centred_box(const Vec3d& half) {
  return {Vec3d{0, 0, 0} - half, half};
}

class Sphere final : public Shape {
 public:
  explicit Sphere(double r) : r_(r) {}
  double distance(const Vec3d& p) const override { return norm(p) - r_; }
  Aabb bounds() const override { return centred_box({r_, r_, r_}); }
  std::optional<double> volume() const override { return 4.0 / 3.0 * pi * r_ * r_ * r_; }
  std::string key() const override { return "sphere(" + number(r_) + ")"; }

 private:
  double r_;
};

class Box final : public Shape {
 public:
  Box(const Vec3d& size, double rim) : half_(0.5 * size), rim_(rim) {}
  double distance(const Vec3d& p) const override {
    return box_distance(p, half_ - Vec3d{rim_, rim_, rim_}) - rim_;
  }
  Aabb bounds() const override { return centred_box(half_); }
  std::optional<double> volume() const override {
    // Steiner: the inner box (a, b, c) swept by a ball of radius t.
    const double a = 2 * half_.x - 2 * rim_, b = 2 * half_.y - 2 * rim_, c = 2 * half_.z - 2 * rim_,
                 t = rim_;
    return a * b * c + 2 * t * (a * b + b * c + a * c) + pi * t * t * (a + b + c) +
           4.0 / 3.0 * pi * t * t * t;
  }
  std::string key() const override {
    return "box(" + to_string(2.0 * half_) + "," + number(rim_) + ")";
  }

 private:
  Vec3d half_;
  double rim_;
};

/// Cylinder, or pill when rim > 0: the inner cylinder (radius r - rim, height h - 2 rim)
/// swept by a ball of radius rim.
class Cylinder final : public Shape {
 public:
  Cylinder(double r, double h, double rim) : r_(r), h_(h), rim_(rim) {}
  double distance(const Vec3d& p) const override {
    return cylinder_distance(p, r_ - rim_, 0.5 * h_ - rim_) - rim_;
  }
  Aabb bounds() const override { return centred_box({r_, 0.5 * h_, r_}); }
  std::optional<double> volume() const override {
    const double rho = r_ - rim_, eta = h_ - 2 * rim_, t = rim_;
    // Side, two caps, two quarter-disc rims by Pappus (centroid at rho + 4t / 3pi).
    return pi * (rho + t) * (rho + t) * eta + 2 * pi * rho * rho * t + pi * pi * t * t * rho +
           4.0 / 3.0 * pi * t * t * t;
  }
  std::string key() const override {
    return "cylinder(" + number(r_) + "," + number(h_) + "," + number(rim_) + ")";
  }

 private:
  double r_, h_, rim_;
};

class Capsule final : public Shape {
 public:
  Capsule(double r, double length) : r_(r), half_(0.5 * length) {}
  double distance(const Vec3d& p) const override {
    const double y = p.y - std::fmax(-half_, std::fmin(p.y, half_));
    return norm({p.x, y, p.z}) - r_;
  }
  Aabb bounds() const override { return centred_box({r_, half_ + r_, r_}); }
  std::optional<double> volume() const override {
    return pi * r_ * r_ * 2 * half_ + 4.0 / 3.0 * pi * r_ * r_ * r_;
  }
  std::string key() const override {
    return "capsule(" + number(r_) + "," + number(2 * half_) + ")";
  }

 private:
  double r_, half_;
};

class Torus final : public Shape {
 public:
  Torus(double major, double minor) : R_(major), r_(minor) {}
  double distance(const Vec3d& p) const override {
    return length2d(length2d(p.x, p.z) - R_, p.y) - r_;
  }
  Aabb bounds() const override { return centred_box({R_ + r_, r_, R_ + r_}); }
  std::optional<double> volume() const override { return 2 * pi * pi * R_ * r_ * r_; }
  std::string key() const override { return "torus(" + number(R_) + "," + number(r_) + ")"; }

 private:
  double R_, r_;
};

void require(bool ok, const std::string& what) {
  if (!ok) throw Error(what);
}

}  // namespace

ShapePtr make_sphere(double radius) {
  require(radius > 0, "sphere: radius must be positive");
  return std::make_shared<Sphere>(radius);
}
ShapePtr make_box(const Vec3d& size) {
  require(size.x > 0 && size.y > 0 && size.z > 0, "box: every edge of size must be positive");
  return std::make_shared<Box>(size, 0.0);
}
ShapePtr make_rounded_box(const Vec3d& size, double rim) {
  require(size.x > 0 && size.y > 0 && size.z > 0, "rounded_box: size must be positive");
  require(rim >= 0 && 2 * rim <= std::fmin(size.x, std::fmin(size.y, size.z)),
          "rounded_box: rim must lie in [0, half the shortest edge]");
  return std::make_shared<Box>(size, rim);
}
ShapePtr make_cylinder(double radius, double height) {
  require(radius > 0 && height > 0, "cylinder: radius and height must be positive");
  return std::make_shared<Cylinder>(radius, height, 0.0);
}
ShapePtr make_pill(double radius, double height, double rim) {
  require(radius > 0 && height > 0, "pill: radius and height must be positive");
  require(rim >= 0 && rim <= radius && 2 * rim <= height,
          "pill: rim must lie in [0, min(radius, height / 2)]");
  return std::make_shared<Cylinder>(radius, height, rim);
}
ShapePtr make_capsule(double radius, double length) {
  require(radius > 0 && length >= 0, "capsule: radius must be positive, length not negative");
  return std::make_shared<Capsule>(radius, length);
}
ShapePtr make_torus(double major, double minor) {
  require(minor > 0 && major > minor, "torus: need 0 < minor_radius < major_radius");
  return std::make_shared<Torus>(major, minor);
}

}  // namespace solvo::geometry
