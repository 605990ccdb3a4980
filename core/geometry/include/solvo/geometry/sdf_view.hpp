#pragma once
// A signed distance field sampled on a regular grid, as kernels on every backend read it:
// trilinear interpolation of the node values and its gradient. Points outside the grid
// read the nearest border value plus their distance to the grid box, which is never
// smaller than the true distance there, so nothing outside is mistaken for inside.
#include "solvo/vec3.hpp"

namespace solvo::geometry {

struct SdfView {
  Vec3 origin;  ///< position of node (0, 0, 0)
  Real cell;    ///< node spacing
  Real inv_cell;
  int nx, ny, nz;      ///< nodes per axis (at least 2)
  const Real* values;  ///< node (i, j, k) at (k * ny + j) * nx + i, in the backend's memory

  SOLVO_HD Real node(int i, int j, int k) const {
    return values[(std::int64_t(k) * ny + j) * nx + i];
  }

  /// Signed distance at p (negative inside).
  SOLVO_HD Real distance(Vec3 p) const {
    Real w[3];
    int c[3];
    const Real outside = locate(p, c, w);
    const Real v00 = lerp(node(c[0], c[1], c[2]), node(c[0] + 1, c[1], c[2]), w[0]);
    const Real v10 = lerp(node(c[0], c[1] + 1, c[2]), node(c[0] + 1, c[1] + 1, c[2]), w[0]);
    const Real v01 = lerp(node(c[0], c[1], c[2] + 1), node(c[0] + 1, c[1], c[2] + 1), w[0]);
    const Real v11 = lerp(node(c[0], c[1] + 1, c[2] + 1), node(c[0] + 1, c[1] + 1, c[2] + 1), w[0]);
    return lerp(lerp(v00, v10, w[1]), lerp(v01, v11, w[1]), w[2]) + outside;
  }

  /// Gradient of the interpolated field (not normalised; |grad| is about 1 near the
  /// surface). Outside the grid: the gradient at the nearest border point.
  SOLVO_HD Vec3 gradient(Vec3 p) const {
    Real w[3];
    int c[3];
    locate(p, c, w);
    Real v[2][2][2];
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) v[k][j][i] = node(c[0] + i, c[1] + j, c[2] + k);
    Vec3 g{0, 0, 0};
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j) {
        const Real wy = j ? w[1] : Real(1) - w[1], wz = k ? w[2] : Real(1) - w[2];
        g.x += (v[k][j][1] - v[k][j][0]) * wy * wz;
      }
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < 2; ++i) {
        const Real wx = i ? w[0] : Real(1) - w[0], wz = k ? w[2] : Real(1) - w[2];
        g.y += (v[k][1][i] - v[k][0][i]) * wx * wz;
      }
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        const Real wx = i ? w[0] : Real(1) - w[0], wy = j ? w[1] : Real(1) - w[1];
        g.z += (v[1][j][i] - v[0][j][i]) * wx * wy;
      }
    return inv_cell * g;
  }

 private:
  SOLVO_HD static Real lerp(Real a, Real b, Real t) { return a + (b - a) * t; }

  /// The cell holding p (clamped to the grid) and p's weights in it; returns the distance
  /// from p to the grid box (0 inside it).
  SOLVO_HD Real locate(Vec3 p, int* c, Real* w) const {
    const int n[3] = {nx, ny, nz};
    Real out2 = 0;
    for (int a = 0; a < 3; ++a) {
      const Real f = (at(p, a) - at(origin, a)) * inv_cell;
      const Real top = Real(n[a] - 1);
      Real g = f;
      if (g < Real(0)) {
        out2 += g * g;
        g = 0;
      } else if (g > top) {
        out2 += (g - top) * (g - top);
        g = top;
      }
      int i = int(g);
      if (i > n[a] - 2) i = n[a] - 2;
      c[a] = i;
      w[a] = g - Real(i);
    }
    return out2 > Real(0) ? sqrt(out2) * cell : Real(0);
  }
};

}  // namespace solvo::geometry
