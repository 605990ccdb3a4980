#pragma once
// Double-precision vectors and rotations for host-side geometry (shapes, meshes, SDF
// construction). Particle state stays in solvo::Vec3 (Real); only the construction of
// shapes needs double.
#include <cmath>
#include <string>

namespace solvo::geometry {

struct Vec3d {
  double x, y, z;
  double operator[](int a) const { return a == 0 ? x : a == 1 ? y : z; }
  double& operator[](int a) { return a == 0 ? x : a == 1 ? y : z; }
};
inline Vec3d operator+(Vec3d a, Vec3d b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3d operator-(Vec3d a, Vec3d b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3d operator*(double s, Vec3d a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline double dot(Vec3d a, Vec3d b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3d cross(Vec3d a, Vec3d b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(Vec3d a) {
  return std::sqrt(dot(a, a));
}
inline Vec3d abs(Vec3d a) {
  return {std::fabs(a.x), std::fabs(a.y), std::fabs(a.z)};
}
inline Vec3d max(Vec3d a, double s) {
  return {std::fmax(a.x, s), std::fmax(a.y, s), std::fmax(a.z, s)};
}
std::string to_string(Vec3d v);

/// Row-major 3x3 matrix.
struct Mat3d {
  double m[3][3];
  static Mat3d identity() { return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }
  Vec3d operator*(Vec3d v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  Mat3d operator*(const Mat3d& o) const {
    Mat3d r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) r.m[i][j] += m[i][k] * o.m[k][j];
    return r;
  }
  Mat3d transposed() const {
    Mat3d r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = m[j][i];
    return r;
  }
};

}  // namespace solvo::geometry
