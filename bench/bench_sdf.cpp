// The cost of a mesh SDF: the bunny's grid at the spacing of 22 000 samples, and the two
// ways to sign a distance (pseudonormals at the closest feature, which the grid uses, vs
// ray casting with CGAL::Side_of_triangle_mesh). Prints the figures and writes JSON.
// usage: bench_sdf MESH [OUT.json]
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "solvo/geometry/mesh.hpp"
#include "solvo/geometry/sdf_grid.hpp"

using namespace solvo::geometry;
using Clock = std::chrono::steady_clock;

static double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_sdf MESH [OUT.json]\n";
    return 2;
  }
  nlohmann::json j;
  auto t = Clock::now();
  TriangleMesh mesh = read_mesh(argv[1]);
  j["read_seconds"] = since(t);
  std::vector<std::string> notes;
  t = Clock::now();
  check_mesh(mesh, argv[1], notes);
  j["check_seconds"] = since(t);
  t = Clock::now();
  auto shape = make_mesh_shape(mesh, "bench");
  j["tree_seconds"] = since(t);
  j["faces"] = mesh.faces.size();

  const double volume = mesh.signed_volume();
  const double spacing = std::cbrt(volume / 22000.0);
  t = Clock::now();
  const SdfGrid grid = SdfGrid::evaluate(*shape, 0.5 * spacing, 3 * spacing);
  j["grid_seconds"] = since(t);
  j["grid_nodes"] = {grid.nodes(0), grid.nodes(1), grid.nodes(2)};

  const Aabb b = mesh.bounds();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3d> points(100000);
  for (auto& p : points)
    p = {b.lo.x + u(rng) * b.size().x, b.lo.y + u(rng) * b.size().y, b.lo.z + u(rng) * b.size().z};
  t = Clock::now();
  std::size_t inside = 0;
  for (const auto& p : points) inside += shape->distance(p) < 0;
  const double pseudo = since(t);
  t = Clock::now();
  const auto ray = inside_by_ray_casting(mesh, points);
  const double rays = since(t);
  std::size_t agree = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    agree += (shape->distance(points[i]) < 0) == ray[i];
  j["points"] = points.size();
  j["pseudonormal_us_per_point"] = 1e6 * pseudo / double(points.size());
  j["ray_casting_us_per_point"] = 1e6 * rays / double(points.size());
  j["sign_agreement"] = double(agree) / double(points.size());
  j["inside_fraction"] = double(inside) / double(points.size());
  std::cout << j.dump(2) << "\n";
  if (argc > 2) std::ofstream(argv[2]) << j.dump(2) << "\n";
  return 0;
}
