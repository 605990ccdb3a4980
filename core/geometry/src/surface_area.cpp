// The surface area of a shape: its zero level set meshed by CGAL Mesh_3, summed by
// Polygon_mesh_processing::area (surface_area.hpp).
#include "solvo/geometry/surface_area.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <functional>

#include "solvo/error.hpp"

namespace solvo::geometry {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Domain = CGAL::Labeled_mesh_domain_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;
}  // namespace

double surface_area(const Shape& shape, double relative_tolerance) {
  const Aabb b = shape.bounds();
  const Vec3d size = b.hi - b.lo, centre = 0.5 * (b.lo + b.hi);
  const double extent = std::max({size.x, size.y, size.z});
  if (!(extent > 0) || !(relative_tolerance > 0))
    throw Error("surface_area: the shape has empty bounds or the tolerance is not positive");
  // The bounding sphere of the implicit domain must hold the whole shape: the box's
  // half diagonal, with a margin.
  const double radius = 0.55 * norm(size) + 1e-3 * extent;
  const std::function<double(const Point&)> f = [&shape](const Point& p) {
    return shape.distance(Vec3d{p.x(), p.y(), p.z()});
  };
  namespace params = CGAL::parameters;
  const Domain domain = Domain::create_implicit_mesh_domain(
      f, K::Sphere_3(Point(centre.x, centre.y, centre.z), radius * radius),
      params::relative_error_bound = 1e-9);
  const Criteria criteria(params::facet_angle = 25, params::facet_size = 0.05 * extent,
                          params::facet_distance = relative_tolerance * extent,
                          params::cell_radius_edge_ratio = 3, params::cell_size = extent);
  const C3t3 c3t3 =
      CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude());
  CGAL::Surface_mesh<Point> mesh;
  CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, mesh);
  if (mesh.number_of_faces() == 0)
    throw Error("surface_area: CGAL found no surface inside the shape's bounds");
  return CGAL::Polygon_mesh_processing::area(mesh);
}

}  // namespace solvo::geometry
