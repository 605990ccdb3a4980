// The signed distance to a triangle mesh. Distance: closest point from a CGAL AABB tree.
// Sign: the angle-weighted pseudonormal of the closest feature (face, edge or vertex),
// Baerentzen & Aanaes 2005, "Signed distance computation using the angle weighted
// pseudonormal", as the paper does; exact for closed meshes, and one closest-point query
// per point (ray casting needs several ray-triangle intersections; tests compare the two).
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <map>
#include <optional>

#include "solvo/error.hpp"
#include "solvo/geometry/mesh.hpp"

namespace solvo::geometry {

namespace {

using K = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

Vec3d unit(Vec3d v) {
  const double n = norm(v);
  return n > 0 ? (1.0 / n) * v : v;
}

class MeshShape final : public Shape {
 public:
  MeshShape(TriangleMesh mesh, std::string key) : mesh_(std::move(mesh)), key_(std::move(key)) {
    triangles_.reserve(mesh_.faces.size());
    for (const auto& f : mesh_.faces) {
      const Vec3d& a = mesh_.vertices[f[0]];
      const Vec3d& b = mesh_.vertices[f[1]];
      const Vec3d& c = mesh_.vertices[f[2]];
      triangles_.emplace_back(K::Point_3(a.x, a.y, a.z), K::Point_3(b.x, b.y, b.z),
                              K::Point_3(c.x, c.y, c.z));
    }
    tree_.insert(triangles_.begin(), triangles_.end());
    tree_.build();
    tree_.accelerate_distance_queries();  // after this, queries are const and thread-safe
    compute_pseudonormals();
    volume_ = mesh_.signed_volume();
    bounds_ = mesh_.bounds();
  }

  double distance(const Vec3d& p) const override {
    return signed_distance(p, tree_.closest_point_and_primitive(K::Point_3(p.x, p.y, p.z)));
  }
  void distance_along(const Vec3d& start, const Vec3d& step, int n, double* out) const override {
    // Neighbouring points have nearby closest points: each search starts from the last
    // answer (CGAL's hint), several times faster than searches from the tree's own hint.
    std::optional<Tree::Point_and_primitive_id> hint;
    for (int i = 0; i < n; ++i) {
      const Vec3d p = start + double(i) * step;
      const K::Point_3 q(p.x, p.y, p.z);
      const auto pp =
          hint ? tree_.closest_point_and_primitive(q, *hint) : tree_.closest_point_and_primitive(q);
      hint = pp;
      out[i] = signed_distance(p, pp);
    }
  }
  Aabb bounds() const override { return bounds_; }
  std::optional<double> volume() const override { return volume_; }
  std::string key() const override { return key_; }

 private:
  double signed_distance(const Vec3d& p, const Tree::Point_and_primitive_id& pp) const {
    const std::size_t f = std::size_t(pp.second - triangles_.begin());
    const Vec3d c{pp.first.x(), pp.first.y(), pp.first.z()};
    const Vec3d d = p - c;
    const double dist = norm(d);
    return dot(d, feature_normal(f, c)) < 0 ? -dist : dist;
  }

  /// The pseudonormal of the feature of face f that contains c.
  Vec3d feature_normal(std::size_t f, const Vec3d& c) const {
    const auto& t = mesh_.faces[f];
    const Vec3d a = mesh_.vertices[t[0]], b = mesh_.vertices[t[1]], e = mesh_.vertices[t[2]];
    // Barycentric coordinates of c.
    const Vec3d v0 = b - a, v1 = e - a, v2 = c - a;
    const double d00 = dot(v0, v0), d01 = dot(v0, v1), d11 = dot(v1, v1);
    const double d20 = dot(v2, v0), d21 = dot(v2, v1);
    const double den = d00 * d11 - d01 * d01;
    if (!(den > 0)) return face_normal_[f];
    const double w1 = (d11 * d20 - d01 * d21) / den, w2 = (d00 * d21 - d01 * d20) / den;
    const double w[3] = {1 - w1 - w2, w1, w2};
    constexpr double eps = 1e-7;
    const int zero = (w[0] < eps) + (w[1] < eps) + (w[2] < eps);
    if (zero >= 2) {  // a vertex
      const int k = w[0] >= eps ? 0 : w[1] >= eps ? 1 : 2;
      return vertex_normal_[std::size_t(t[k])];
    }
    if (zero == 1) {  // an edge: the one opposite the zero coordinate
      const int k = w[0] < eps ? 0 : w[1] < eps ? 1 : 2;
      const int u = t[(k + 1) % 3], v = t[(k + 2) % 3];
      return edge_normal_.at({std::min(u, v), std::max(u, v)});
    }
    return face_normal_[f];
  }

  void compute_pseudonormals() {
    face_normal_.resize(mesh_.faces.size());
    vertex_normal_.assign(mesh_.vertices.size(), {0, 0, 0});
    for (std::size_t f = 0; f < mesh_.faces.size(); ++f) {
      const auto& t = mesh_.faces[f];
      const Vec3d n = unit(cross(mesh_.vertices[t[1]] - mesh_.vertices[t[0]],
                                 mesh_.vertices[t[2]] - mesh_.vertices[t[0]]));
      face_normal_[f] = n;
      for (int k = 0; k < 3; ++k) {
        const Vec3d p = mesh_.vertices[t[k]];
        const Vec3d e1 = unit(mesh_.vertices[t[(k + 1) % 3]] - p);
        const Vec3d e2 = unit(mesh_.vertices[t[(k + 2) % 3]] - p);
        const double angle = std::acos(std::fmax(-1.0, std::fmin(1.0, dot(e1, e2))));
        Vec3d& vn = vertex_normal_[std::size_t(t[k])];
        vn = vn + angle * n;
        const int u = t[k], v = t[(k + 1) % 3];
        Vec3d& en = edge_normal_[{std::min(u, v), std::max(u, v)}];
        en = en + n;  // both faces weigh pi
      }
    }
  }

  TriangleMesh mesh_;
  std::string key_;
  Triangles triangles_;
  Tree tree_;
  std::vector<Vec3d> face_normal_, vertex_normal_;
  std::map<std::pair<int, int>, Vec3d> edge_normal_;
  double volume_ = 0;
  Aabb bounds_;
};

}  // namespace

ShapePtr make_mesh_shape(TriangleMesh mesh, const std::string& key) {
  return std::make_shared<MeshShape>(std::move(mesh), key);
}

ShapePtr load_mesh_shape(const std::string& path, std::vector<std::string>& notes) {
  TriangleMesh mesh = read_mesh(path);
  check_mesh(mesh, path, notes);
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(mesh.content_hash()));
  return make_mesh_shape(std::move(mesh), std::string("mesh(") + hash + ")");
}

}  // namespace solvo::geometry
