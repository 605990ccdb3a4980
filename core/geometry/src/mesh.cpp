// TriangleMesh measures and the spiky cube.
#include <cmath>
#include <cstring>

#include "solvo/error.hpp"
#include "solvo/geometry/hash.hpp"
#include "solvo/geometry/mesh.hpp"

namespace solvo::geometry {

Aabb TriangleMesh::bounds() const {
  Aabb b;
  for (const auto& v : vertices) b.add(v);
  return b;
}

double TriangleMesh::signed_volume() const {
  double v = 0;
  for (const auto& f : faces) v += dot(vertices[f[0]], cross(vertices[f[1]], vertices[f[2]]));
  return v / 6;
}

double TriangleMesh::area() const {
  double a = 0;
  for (const auto& f : faces)
    a += 0.5 * norm(cross(vertices[f[1]] - vertices[f[0]], vertices[f[2]] - vertices[f[0]]));
  return a;
}

std::uint64_t TriangleMesh::content_hash() const {
  return fnv1a(faces.data(), faces.size() * sizeof(faces[0]),
               fnv1a(vertices.data(), vertices.size() * sizeof(Vec3d)));
}

TriangleMesh make_spiky_cube(double volume, double area_at_unit_volume) {
  if (!(volume > 0)) throw Error("spiky_cube: volume must be positive");
  // Unit cube, pyramids of height p: V = 1 + 2p, A = 12 sqrt(p^2 + 1/4) (four triangles of
  // base 1 and slant height sqrt(p^2 + 1/4) per face). Area at unit volume
  // A / V^(2/3) grows with p from 6 (p = 0); bisect for the target.
  auto area_at_unit = [](double p) {
    return 12 * std::sqrt(p * p + 0.25) / std::pow(1 + 2 * p, 2.0 / 3.0);
  };
  if (!(area_at_unit_volume > 6.0) || area_at_unit(1e3) < area_at_unit_volume)
    throw Error("spiky_cube: the area at unit volume must exceed 6 (the plain cube)");
  double lo = 0, hi = 1e3;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (area_at_unit(mid) < area_at_unit_volume ? lo : hi) = mid;
  }
  const double p = 0.5 * (lo + hi);
  const double s = std::cbrt(volume / (1 + 2 * p));  // edge of the cube after scaling

  TriangleMesh m;
  for (int c = 0; c < 8; ++c)
    m.vertices.push_back(
        {s * ((c & 1) - 0.5), s * (((c >> 1) & 1) - 0.5), s * (((c >> 2) & 1) - 0.5)});
  // For each axis and side: the four corners of the face in counter-clockwise order seen
  // from outside, then the apex.
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      auto corner = [&](int a, int b) {
        int idx = side << axis;
        idx |= a << u;
        idx |= b << w;
        return idx;
      };
      int quad[4] = {corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
      if (side == 0) std::swap(quad[1], quad[3]);
      Vec3d apex{0, 0, 0};
      apex[axis] = (side ? 1 : -1) * s * (0.5 + p);
      const int a = int(m.vertices.size());
      m.vertices.push_back(apex);
      for (int k = 0; k < 4; ++k) m.faces.push_back({quad[k], quad[(k + 1) % 4], a});
    }
  }
  return m;
}

}  // namespace solvo::geometry
