#pragma once
// A plain 3-vector usable in kernels on every backend. Eigen is used on the host for
// linear algebra (rigid bodies); inside kernels a trivially copyable POD keeps the
// CUDA and OpenMP code identical and the layout of a vec3 column fixed.
#include <cmath>
#include <string>

#include "solvo/config.hpp"

namespace solvo {

struct Vec3 {
  Real x, y, z;
};

SOLVO_HD SOLVO_INLINE Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
SOLVO_HD SOLVO_INLINE Vec3 operator-(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
SOLVO_HD SOLVO_INLINE Vec3 operator-(Vec3 a) {
  return {-a.x, -a.y, -a.z};
}
SOLVO_HD SOLVO_INLINE Vec3 operator*(Real s, Vec3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
SOLVO_HD SOLVO_INLINE Vec3 operator*(Vec3 a, Real s) {
  return {s * a.x, s * a.y, s * a.z};
}
SOLVO_HD SOLVO_INLINE Vec3& operator+=(Vec3& a, Vec3 b) {
  a.x += b.x;
  a.y += b.y;
  a.z += b.z;
  return a;
}
SOLVO_HD SOLVO_INLINE Vec3& operator-=(Vec3& a, Vec3 b) {
  a.x -= b.x;
  a.y -= b.y;
  a.z -= b.z;
  return a;
}
SOLVO_HD SOLVO_INLINE Real dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
SOLVO_HD SOLVO_INLINE Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
SOLVO_HD SOLVO_INLINE Real norm2(Vec3 a) {
  return dot(a, a);
}
SOLVO_HD SOLVO_INLINE Real norm(Vec3 a) {
  return std::sqrt(dot(a, a));
}
SOLVO_HD SOLVO_INLINE bool isfinite(Vec3 a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}
/// Component access by axis 0, 1, 2.
SOLVO_HD SOLVO_INLINE Real& at(Vec3& a, int axis) {
  return axis == 0 ? a.x : axis == 1 ? a.y : a.z;
}
SOLVO_HD SOLVO_INLINE Real at(const Vec3& a, int axis) {
  return axis == 0 ? a.x : axis == 1 ? a.y : a.z;
}

/// "[x, y, z]", for messages (host only).
std::string to_string(Vec3 v);

}  // namespace solvo
