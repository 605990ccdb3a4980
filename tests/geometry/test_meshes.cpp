// Meshes: reading (OFF, OBJ, STL through assimp), the checks that a mesh bounds a volume,
// the pseudonormal sign against ray casting, and the spiky cube.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "solvo/geometry/mesh.hpp"
#include "solvo/geometry/surface_area.hpp"

using namespace solvo;
using namespace solvo::geometry;
namespace fs = std::filesystem;

namespace {

/// The unit cube [-0.5, 0.5]^3 shifted by `offset`, outward-facing triangles.
TriangleMesh cube(Vec3d offset = {0, 0, 0}) {
  TriangleMesh m;
  for (int c = 0; c < 8; ++c)
    m.vertices.push_back(offset + Vec3d{(c & 1) - 0.5, ((c >> 1) & 1) - 0.5, ((c >> 2) & 1) - 0.5});
  m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

std::string temp(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "solvo-test-meshes";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string write_off(const TriangleMesh& m, const std::string& name) {
  const std::string path = temp(name);
  std::ofstream out(path);
  out << "OFF\n" << m.vertices.size() << " " << m.faces.size() << " 0\n";
  for (const auto& v : m.vertices) out << v.x << " " << v.y << " " << v.z << "\n";
  for (const auto& f : m.faces) out << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  return path;
}

std::string write_obj(const TriangleMesh& m, const std::string& name) {
  const std::string path = temp(name);
  std::ofstream out(path);
  for (const auto& v : m.vertices) out << "v " << v.x << " " << v.y << " " << v.z << "\n";
  for (const auto& f : m.faces)
    out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
  return path;
}

std::string write_stl(const TriangleMesh& m, const std::string& name) {
  const std::string path = temp(name);
  std::ofstream out(path);
  out << "solid cube\n";
  for (const auto& f : m.faces) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (int k : f)
      out << "   vertex " << m.vertices[k].x << " " << m.vertices[k].y << " " << m.vertices[k].z
          << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid cube\n";
  return path;
}

std::string write_ply(const TriangleMesh& m, const std::string& name) {
  const std::string path = temp(name);
  std::ofstream out(path);
  out << "ply\nformat ascii 1.0\nelement vertex " << m.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.faces.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : m.vertices) out << v.x << " " << v.y << " " << v.z << "\n";
  for (const auto& f : m.faces) out << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  return path;
}

/// A glTF 2.0 file with its buffer inline (base64 data URI): positions, then indices.
std::string write_gltf(const TriangleMesh& m, const std::string& name) {
  std::string bytes;
  for (const auto& v : m.vertices)
    for (double c : {v.x, v.y, v.z}) {
      const float f = float(c);
      bytes.append(reinterpret_cast<const char*>(&f), 4);
    }
  const std::size_t index_offset = bytes.size();
  for (const auto& f : m.faces)
    for (int k : f) {
      const std::uint32_t u = std::uint32_t(k);
      bytes.append(reinterpret_cast<const char*>(&u), 4);
    }
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t n = std::uint32_t(std::uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) n |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) n |= std::uint32_t(std::uint8_t(bytes[i + 2]));
    b64 += table[(n >> 18) & 63];
    b64 += table[(n >> 12) & 63];
    b64 += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    b64 += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  const Aabb b = m.bounds();
  const std::string path = temp(name);
  std::ofstream out(path);
  out << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "buffers": [{"byteLength": )"
      << bytes.size() << R"(, "uri": "data:application/octet-stream;base64,)" << b64 << R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": )"
      << index_offset << R"(}, {"buffer": 0, "byteOffset": )" << index_offset
      << R"(, "byteLength": )" << bytes.size() - index_offset << R"(}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": )"
      << m.vertices.size() << R"(, "type": "VEC3", "min": [)" << b.lo.x << "," << b.lo.y << ","
      << b.lo.z << R"(], "max": [)" << b.hi.x << "," << b.hi.y << "," << b.hi.z << R"(]},
    {"bufferView": 1, "componentType": 5125, "count": )"
      << 3 * m.faces.size() << R"(, "type": "SCALAR"}]})";
  return path;
}

void expect_cube_distances(const Shape& s) {
  CHECK(s.distance({0, 0, 0}) == Approx(-0.5));
  CHECK(s.distance({1, 0, 0}) == Approx(0.5));
  CHECK(s.distance({1, 1, 1}) == Approx(0.5 * std::sqrt(3.0)));  // nearest a vertex
  CHECK(s.distance({1, 1, 0}) == Approx(0.5 * std::sqrt(2.0)));  // nearest an edge
  CHECK(s.distance({0.4, 0.45, 0.1}) == Approx(-0.05));
  CHECK(*s.volume() == Approx(1));
}

}  // namespace

TEST_CASE("a cube reads the same from OFF, OBJ, STL, PLY and glTF and gives exact distances") {
  for (const std::string& path :
       {write_off(cube(), "cube.off"), write_obj(cube(), "cube.obj"), write_stl(cube(), "cube.stl"),
        write_ply(cube(), "cube.ply"), write_gltf(cube(), "cube.gltf")}) {
    INFO(path);
    std::vector<std::string> notes;
    auto shape = load_mesh_shape(path, notes);
    CHECK(notes.empty());
    expect_cube_distances(*shape);
  }
}

TEST_CASE("a mesh facing inwards is flipped and reported") {
  TriangleMesh m = cube();
  for (auto& f : m.faces) std::swap(f[1], f[2]);
  std::vector<std::string> notes;
  auto shape = load_mesh_shape(write_off(m, "inward.off"), notes);
  REQUIRE(notes.size() == 1);
  CHECK_THAT(notes[0], Catch::Contains("inward.off") && Catch::Contains("flipped"));
  expect_cube_distances(*shape);
}

TEST_CASE("meshes that bound no volume are rejected, naming the file and the reason") {
  std::vector<std::string> notes;
  TriangleMesh open = cube();
  open.faces.pop_back();
  CHECK_THROWS_WITH(load_mesh_shape(write_off(open, "open.off"), notes),
                    Catch::Contains("open.off") && Catch::Contains("not closed") &&
                        Catch::Contains("3 edges belong to one face only"));
  TriangleMesh flipped = cube();
  std::swap(flipped.faces[3][1], flipped.faces[3][2]);
  CHECK_THROWS_WITH(load_mesh_shape(write_off(flipped, "flipped.off"), notes),
                    Catch::Contains("flipped.off") && Catch::Contains("not consistently oriented"));
  TriangleMesh two = cube();
  const TriangleMesh other = cube({0.3, 0.2, 0.1});
  for (auto f : other.faces) two.faces.push_back({f[0] + 8, f[1] + 8, f[2] + 8});
  two.vertices.insert(two.vertices.end(), other.vertices.begin(), other.vertices.end());
  CHECK_THROWS_WITH(load_mesh_shape(write_off(two, "overlap.off"), notes),
                    Catch::Contains("overlap.off") && Catch::Contains("intersects itself"));
  TriangleMesh flat;  // a tetrahedron squashed into a plane
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 0}};
  flat.faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  CHECK_THROWS_WITH(load_mesh_shape(write_off(flat, "flat.off"), notes),
                    Catch::Contains("flat.off") &&
                        (Catch::Contains("no volume") || Catch::Contains("intersects itself")));
  CHECK_THROWS_WITH(load_mesh_shape(temp("missing.off"), notes),
                    Catch::Contains("missing.off: no such mesh file"));
  const std::string junk = temp("junk.dat");
  std::ofstream(junk) << "this is not a mesh\n";
  CHECK_THROWS_WITH(load_mesh_shape(junk, notes),
                    Catch::Contains("junk.dat") && Catch::Contains("assimp"));
}

// Damaged files of the kinds that made assimp 5.2 abort, crash or hang (the inputs under
// tests/fuzz/regressions/ are more of them): each is an Error naming the file and the fault.
TEST_CASE("damaged OFF, PLY and STL files are rejected before assimp reads them") {
  std::vector<std::string> notes;
  const auto damaged = [](const std::string& name, const std::string& text) {
    const std::string path = temp(name);
    std::ofstream(path, std::ios::binary) << text;
    return path;
  };
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  const std::string faces = "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n";
  // The tetrahedron itself loads: the checks accept what they should.
  CHECK_NOTHROW(load_mesh_shape(damaged("tet.off", "OFF\n4 4 0\n" + vertices + faces), notes));
  // One vertex more declared than given: assimp's triangulation asserted.
  CHECK_THROWS_WITH(load_mesh_shape(damaged("count.off", "OFF\n5 4 0\n" + vertices + faces), notes),
                    Catch::Contains("count.off: not a valid OFF file: the header declares 5 "
                                    "vertices and 4 faces, the file holds 8 lines"));
  CHECK_THROWS_WITH(
      load_mesh_shape(
          damaged("index.off", "OFF\n4 4 0\n" + vertices + faces.substr(0, 24) + "3 2 0 7\n"),
          notes),
      Catch::Contains("index.off: not a valid OFF file: face 3 names vertex '7' of 4"));
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\n";
  CHECK_NOTHROW(
      load_mesh_shape(damaged("tet.ply", header + "end_header\n" + vertices + faces), notes));
  // No end_header: assimp never finished.
  CHECK_THROWS_WITH(load_mesh_shape(damaged("open.ply", header + vertices + faces), notes),
                    Catch::Contains("open.ply: not a valid PLY file: line 9: unexpected header "
                                    "line '0 0 0'"));
  CHECK_THROWS_WITH(load_mesh_shape(damaged("noend.ply", header), notes),
                    Catch::Contains("noend.ply: not a valid PLY file: the header has no "
                                    "'end_header' line"));
  // Binary data that ends before the declared counts: assimp read past the end.
  std::string binary = header + "end_header\n";
  binary.replace(binary.find("ascii"), 5, "binary_little_endian");
  binary += std::string(4 * 12 - 1, '\0');
  CHECK_THROWS_WITH(load_mesh_shape(damaged("short.ply", binary), notes),
                    Catch::Contains("short.ply: not a valid PLY file: vertex 3, property z: "
                                    "missing or not a finite number"));
  // assimp's OBJ reader takes "nan" for a coordinate; the mesh checks cannot.
  CHECK_THROWS_WITH(load_mesh_shape(damaged("nan.obj",
                                            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 nan\n"
                                            "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n"),
                                    notes),
                    Catch::Contains("nan.obj: vertex") && Catch::Contains("is not finite"));
  std::string stl(84, '\0');
  stl[80] = 12;  // 12 triangles declared, none given
  CHECK_THROWS_WITH(load_mesh_shape(damaged("short.stl", stl), notes),
                    Catch::Contains("short.stl: not a valid STL file: the header declares 12 "
                                    "triangles, the file holds 0"));
}

TEST_CASE("the spiky cube has the paper's area at unit volume and bounds a volume") {
  TriangleMesh m = make_spiky_cube(1.0);
  CHECK(m.signed_volume() == Approx(1).epsilon(1e-12));
  CHECK(m.area() == Approx(8.2).epsilon(1e-9));
  std::vector<std::string> notes;
  check_mesh(m, "spiky_cube", notes);
  CHECK(notes.empty());
  TriangleMesh big = make_spiky_cube(8.0);
  CHECK(big.signed_volume() == Approx(8));
  CHECK(big.area() == Approx(8.2 * 4));
}

#ifdef SOLVO_BUNNY_PATH
TEST_CASE("pseudonormal signs agree with ray casting on the Stanford bunny") {
  std::vector<std::string> notes;
  TriangleMesh mesh = read_mesh(SOLVO_BUNNY_PATH);
  check_mesh(mesh, "bunny", notes);
  auto shape = make_mesh_shape(mesh, "bunny");
  const Aabb b = mesh.bounds();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3d> points;
  std::vector<double> d;
  for (int i = 0; i < 3000; ++i) {
    const Vec3d p{b.lo.x + u(rng) * b.size().x, b.lo.y + u(rng) * b.size().y,
                  b.lo.z + u(rng) * b.size().z};
    const double dist = shape->distance(p);
    if (std::fabs(dist) < 1e-6) continue;  // on the surface both answers are right
    points.push_back(p);
    d.push_back(dist);
  }
  const std::vector<bool> inside = inside_by_ray_casting(mesh, points);
  std::size_t disagree = 0, in = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    disagree += (d[i] < 0) != inside[i];
    in += inside[i];
  }
  CHECK(disagree == 0);
  CHECK(in > points.size() / 5);  // the test is not vacuous: many points are inside
}
#endif

// surface_area (CGAL Mesh_3 on the SDF, PMP::area) against closed forms, and on the paper's
// spiky cube. The meshing cuts sharp edges and tips, so the area comes out a little low:
// measured -0.16 % (sphere), -0.17 % (cube), -0.8 % (spiky cube, 30 sharp edges and tips).
TEST_CASE("surface areas of meshed shapes match their closed forms") {
  const double pi = 3.14159265358979323846;
  const double sphere = surface_area(*make_sphere(0.05));
  CHECK(sphere == Approx(4 * pi * 0.05 * 0.05).epsilon(0.005));
  const double cube = surface_area(*make_box({0.1, 0.1, 0.1}));
  CHECK(cube == Approx(0.06).epsilon(0.005));
  const double spiky = surface_area(*make_mesh_shape(make_spiky_cube(1.0), "spiky"));
  CHECK(spiky == Approx(8.2).epsilon(0.015));
  // The same solid moved and scaled: the area scales with the square.
  Transform t;
  t.translation = {1, 2, 3};
  t.scale = 2;
  const double moved = surface_area(*make_transformed(make_sphere(0.05), t));
  CHECK(moved == Approx(4 * sphere).epsilon(0.005));
}
