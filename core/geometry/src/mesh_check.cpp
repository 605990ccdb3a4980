// Does a mesh bound a volume? Edge incidences are counted here (to say exactly which edge
// is wrong); manifold vertices, self-intersections and orientation come from CGAL's
// Polygon Mesh Processing.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <map>
#include <utility>

#include "solvo/error.hpp"
#include "solvo/geometry/mesh.hpp"

namespace solvo::geometry {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::vector<std::array<std::size_t, 3>> soup_faces(const TriangleMesh& mesh) {
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces)
    faces.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
  return faces;
}

Surface to_surface(const TriangleMesh& mesh) {
  std::vector<Point> points;
  points.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) points.emplace_back(v.x, v.y, v.z);
  const auto faces = soup_faces(mesh);
  Surface surface;
  PMP::polygon_soup_to_polygon_mesh(points, faces, surface);
  return surface;
}

std::string edge_text(const TriangleMesh& m, int a, int b) {
  return "the edge from " + to_string(m.vertices[a]) + " to " + to_string(m.vertices[b]);
}

}  // namespace

void check_mesh(TriangleMesh& mesh, const std::string& name, std::vector<std::string>& notes) {
  // Each undirected edge of a closed, consistently oriented 2-manifold is used by exactly
  // two faces, once in each direction.
  std::map<std::pair<int, int>, int> directed;
  std::size_t degenerate = 0;
  for (const auto& f : mesh.faces) {
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
      ++degenerate;
      continue;
    }
    for (int k = 0; k < 3; ++k) ++directed[{f[k], f[(k + 1) % 3]}];
  }
  if (degenerate)
    throw Error(name + ": " + std::to_string(degenerate) +
                " faces repeat a vertex (degenerate triangles); repair the mesh");
  std::size_t open = 0, flipped = 0, non_manifold = 0;
  std::string open_example, flipped_example, non_manifold_example;
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    const int back = reverse == directed.end() ? 0 : reverse->second;
    if (count > 1 || back > 1) {
      if (count + back > 2) {
        if (!non_manifold++) non_manifold_example = edge_text(mesh, edge.first, edge.second);
      } else if (!flipped++) {
        flipped_example = edge_text(mesh, edge.first, edge.second);
      }
    } else if (back == 0) {
      if (!open++) open_example = edge_text(mesh, edge.first, edge.second);
    }
  }
  if (open)
    throw Error(name + ": the mesh is not closed: " + std::to_string(open) +
                " edges belong to one face only, e.g. " + open_example);
  if (non_manifold)
    throw Error(name + ": the mesh is not a 2-manifold: " + std::to_string(non_manifold) +
                " edges are shared by more than two faces, e.g. " + non_manifold_example);
  if (flipped)
    throw Error(name + ": the faces are not consistently oriented: " + std::to_string(flipped) +
                " edges are traversed twice in the same direction, e.g. " + flipped_example);

  if (!PMP::is_polygon_soup_a_polygon_mesh(soup_faces(mesh)))
    throw Error(name +
                ": the mesh has non-manifold vertices (two surface sheets touch at a point)");

  const Surface surface = to_surface(mesh);
  std::vector<std::pair<Surface::Face_index, Surface::Face_index>> pairs;
  PMP::self_intersections(surface, std::back_inserter(pairs));
  if (!pairs.empty()) {
    const auto h = surface.halfedge(pairs.front().first);
    throw Error(
        name + ": the mesh intersects itself (" + std::to_string(pairs.size()) +
        " pairs of faces), e.g. at the face with a corner at " +
        to_string(Vec3d{surface.point(surface.target(h)).x(), surface.point(surface.target(h)).y(),
                        surface.point(surface.target(h)).z()}));
  }

  const double volume = mesh.signed_volume();
  const Vec3d size = mesh.bounds().size();
  if (std::fabs(volume) <= 1e-9 * size.x * size.y * size.z)
    throw Error(name + ": the mesh encloses no volume");
  if (volume < 0) {
    for (auto& f : mesh.faces) std::swap(f[1], f[2]);
    notes.push_back(name + ": the faces pointed inwards; flipped them all");
  }
}

std::vector<bool> inside_by_ray_casting(const TriangleMesh& mesh,
                                        const std::vector<Vec3d>& points) {
  const Surface surface = to_surface(mesh);
  CGAL::Side_of_triangle_mesh<Surface, Kernel> side(surface);
  std::vector<bool> inside(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    inside[i] = side(Point(points[i].x, points[i].y, points[i].z)) == CGAL::ON_BOUNDED_SIDE;
  return inside;
}

}  // namespace solvo::geometry
