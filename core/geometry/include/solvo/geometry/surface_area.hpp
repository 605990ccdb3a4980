#pragma once
// The surface area of a shape, for the paper's Eq. 5 (T = exp(alpha E0) / (theta S), section 7):
// the shape's zero level set meshed by CGAL's Mesh_3 (an implicit mesh domain on the signed
// distance) and the triangles' area summed by CGAL::Polygon_mesh_processing::area. Works for
// every shape (primitives, CSG, meshes); sharp edges are cut by at most about the facet
// distance, so the area is a little low there. Built with SOLVO_WITH_MESHES (CGAL) only.
#include "solvo/geometry/shape.hpp"

namespace solvo::geometry {

/// `relative_tolerance`: CGAL's facet distance bound as a fraction of the largest extent
/// of the shape's bounds.
double surface_area(const Shape& shape, double relative_tolerance = 1e-3);

}  // namespace solvo::geometry
