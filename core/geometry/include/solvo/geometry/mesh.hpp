#pragma once
// Triangle meshes: read with assimp (OBJ, STL, PLY, OFF, glTF, ...), checked to bound a
// volume, and turned into a Shape whose distance comes from a CGAL AABB tree and whose
// sign comes from angle-weighted pseudonormals (Baerentzen & Aanaes 2005), as the paper
// does (section 6).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "solvo/geometry/shape.hpp"

namespace solvo::geometry {

struct TriangleMesh {
  std::vector<Vec3d> vertices;
  std::vector<std::array<int, 3>> faces;  ///< counter-clockwise seen from outside

  Aabb bounds() const;
  /// Signed volume (divergence theorem): positive for outward-facing triangles.
  double signed_volume() const;
  double area() const;
  /// FNV-1a of the vertex and face arrays: equal geometry, equal hash, whatever the format.
  std::uint64_t content_hash() const;
};

/// Reads every triangle of every mesh in the file (node transforms applied) and welds
/// vertices at equal positions. Errors name the file and the importer's reason.
TriangleMesh read_mesh(const std::string& path);

/// Checks that the mesh bounds a volume: closed, edge-manifold, consistently oriented,
/// free of self-intersections, of non-zero volume. A mesh whose faces all point inwards is
/// fixed (faces flipped) and the fix is appended to `notes`. Anything else throws an
/// Error "NAME: what is wrong", with an example location.
void check_mesh(TriangleMesh& mesh, const std::string& name, std::vector<std::string>& notes);

/// A shape from a checked mesh; `key` identifies it for caches.
ShapePtr make_mesh_shape(TriangleMesh mesh, const std::string& key);

/// read_mesh + check_mesh + make_mesh_shape; `notes` receives fixes applied.
ShapePtr load_mesh_shape(const std::string& path, std::vector<std::string>& notes);

/// Inside test by ray casting (CGAL::Side_of_triangle_mesh), the alternative to the
/// pseudonormal sign; used to check it (tests) and to compare their cost (bench).
std::vector<bool> inside_by_ray_casting(const TriangleMesh& mesh, const std::vector<Vec3d>& points);

/// The paper's "spiky cube" (Fig. 13): a cube with a square pyramid on each face, its
/// pyramid height chosen so that the surface area is `area_at_unit_volume` when the volume
/// is 1, then scaled to `volume`.
TriangleMesh make_spiky_cube(double volume, double area_at_unit_volume = 8.2);

}  // namespace solvo::geometry
