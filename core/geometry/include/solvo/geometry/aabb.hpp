#pragma once
#include <algorithm>
#include <limits>

#include "solvo/geometry/mat3.hpp"

namespace solvo::geometry {

/// Axis-aligned box [lo, hi].
struct Aabb {
  Vec3d lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity()};
  Vec3d hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity()};

  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  Vec3d size() const { return hi - lo; }
  void add(const Vec3d& p) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  void add(const Aabb& b) {
    if (b.empty()) return;
    add(b.lo);
    add(b.hi);
  }
  Aabb grown(double margin) const {
    return {lo - Vec3d{margin, margin, margin}, hi + Vec3d{margin, margin, margin}};
  }
};

}  // namespace solvo::geometry
