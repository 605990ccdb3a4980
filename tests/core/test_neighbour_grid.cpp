// Grid neighbour search against brute force: uniform and clustered sets, particles outside
// the domain, empty and single-particle sets, and the bad-input errors.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "backend_fixture.hpp"
#include "solvo/buffer.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/neighbour_list.hpp"
#include "test_kernels.hpp"

using namespace solvo;

namespace {

using Pairs = std::vector<std::set<std::int32_t>>;  // by particle id: ids of neighbours

Pairs brute_force(const std::vector<Vec3>& x, const std::vector<std::int32_t>& id, Real h) {
  Pairs out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      if (norm2(x[i] - x[j]) < h * h) out[id[i]].insert(id[j]);
  return out;
}

/// The neighbour sets the grid as it stands hands out (no build), by id.
Pairs search(ParticleSet& ps, const NeighbourGrid& grid) {
  Backend& b = ps.backend();
  const Index n = ps.size();
  Buffer<Index> offsets(b, n + 1);
  b.fill_zero(offsets.data(), sizeof(Index) * std::size_t(n + 1));
  const View<const Vec3> x = ps.field<Vec3>("position");
  SOLVO_RUN_KERNEL(b, test_neighbour_counts, grid.view(), x, offsets.data());
  auto counts = offsets.to_host();
  std::vector<Index> start(n + 1, 0);
  for (Index i = 0; i < n; ++i) start[i + 1] = start[i] + counts[i];
  Buffer<Index> off(b, start);
  Buffer<Index> list(b, std::max<Index>(start[n], 1));
  SOLVO_RUN_KERNEL(b, test_neighbour_lists, grid.view(), x, off.data(), list.data());
  const auto l = list.to_host();
  const auto id = ps.download<std::int32_t>("id");
  Pairs out(n);
  for (Index i = 0; i < n; ++i)
    for (Index k = start[i]; k < start[i + 1]; ++k) out[id[i]].insert(id[l[k]]);
  return out;
}

Pairs grid_search(ParticleSet& ps, NeighbourGrid& grid) {
  grid.build(ps);
  return search(ps, grid);
}

/// The neighbour sets a fluid pass meets through `list` (with_neighbours: recorded when
/// `record`, else read), by id.
Pairs listed_search(ParticleSet& ps, const NeighbourGrid& grid, const NeighbourListView& list,
                    bool record, const std::int32_t* only = nullptr) {
  Backend& b = ps.backend();
  const Index n = ps.size();
  constexpr int slots = 256;
  Buffer<Index> found(b, n * slots), count(b, n);
  SOLVO_RUN_KERNEL(b, test_listed_neighbours, grid.view(), ps.field<Vec3>("position"), list, record,
                   slots, found.data(), count.data(), only);
  const auto f = found.to_host();
  const auto c = count.to_host();
  const auto id = ps.download<std::int32_t>("id");
  Pairs out(n);
  for (Index i = 0; i < n; ++i) {
    REQUIRE(c[i] <= slots);
    for (Index k = 0; k < c[i]; ++k) out[id[i]].insert(id[f[std::size_t(i) * slots + k]]);
  }
  return out;
}

/// Brute force with images: along the periodic axes the separation is the nearest image.
Vec3 nearest_image(Vec3 r, Vec3 period) {
  for (int a = 0; a < 3; ++a)
    if (at(period, a) > 0) at(r, a) -= at(period, a) * std::round(at(r, a) / at(period, a));
  return r;
}

Pairs brute_force_periodic(const std::vector<Vec3>& x, const std::vector<std::int32_t>& id, Real h,
                           Vec3 period) {
  Pairs out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      if (norm2(nearest_image(x[i] - x[j], period)) < h * h) out[id[i]].insert(id[j]);
  return out;
}

void fill(ParticleSet& ps, const std::vector<Vec3>& x) {
  ps.append(Index(x.size()));
  ps.upload("position", x);
}

std::vector<Vec3> uniform(std::mt19937& rng, int n, Vec3 lo, Vec3 hi) {
  std::vector<Vec3> x(n);
  for (auto& p : x)
    for (int a = 0; a < 3; ++a)
      at(p, a) = std::uniform_real_distribution<Real>(at(lo, a), at(hi, a))(rng);
  return x;
}

}  // namespace

TEST_CASE("grid search equals brute force on uniform random particles", "[neighbours]") {
  const int cells_per_radius = GENERATE(1, 2);
  std::mt19937 rng(1);
  ParticleSet ps(test::backend());
  fill(ps, uniform(rng, 3000, {0, 0, 0}, {1, 0.5, 0.7}));
  const auto x0 = ps.download<Vec3>("position");
  const auto id0 = ps.download<std::int32_t>("id");
  NeighbourGrid grid(test::backend(), {0, 0, 0}, {1, 0.5, 0.7}, Real(0.08), cells_per_radius);
  REQUIRE(grid_search(ps, grid) == brute_force(x0, id0, Real(0.08)));
  // Sorted by cell: positions are non-decreasing in cell index after build().
  const auto xs = ps.download<Vec3>("position");
  GridView host_view = grid.view();
  host_view.cell_start = nullptr;  // cell_of() only: no backend data on the host
  for (std::size_t i = 1; i < xs.size(); ++i)
    REQUIRE(host_view.cell_of(xs[i - 1]) <= host_view.cell_of(xs[i]));
}

TEST_CASE("grid search equals brute force on clustered particles", "[neighbours]") {
  // Dense clumps (many particles per cell) next to nearly empty space.
  const int cells_per_radius = GENERATE(1, 2);
  std::mt19937 rng(2);
  std::vector<Vec3> x;
  for (int c = 0; c < 6; ++c) {
    const auto centre = uniform(rng, 1, {0.1f, 0.1f, 0.1f}, {0.9f, 0.9f, 0.9f})[0];
    std::normal_distribution<Real> g(0, Real(0.01));
    for (int k = 0; k < 400; ++k) x.push_back(centre + Vec3{g(rng), g(rng), g(rng)});
  }
  ParticleSet ps(test::backend());
  fill(ps, x);
  NeighbourGrid grid(test::backend(), {0, 0, 0}, {1, 1, 1}, Real(0.05), cells_per_radius);
  REQUIRE(grid_search(ps, grid) == brute_force(x, ps.download<std::int32_t>("id"), Real(0.05)));
}

TEST_CASE("particles outside the domain are clamped into border cells, exactly", "[neighbours]") {
  const int cells_per_radius = GENERATE(1, 2);
  std::mt19937 rng(3);
  auto x = uniform(rng, 1500, {-0.3f, -0.2f, -0.1f}, {1.3f, 1.2f, 1.1f});
  x.push_back({1e6f, -1e6f, 3e7f});  // far away, still no overflow
  ParticleSet ps(test::backend());
  fill(ps, x);
  NeighbourGrid grid(test::backend(), {0, 0, 0}, {1, 1, 1}, Real(0.1), cells_per_radius);
  REQUIRE(grid_search(ps, grid) == brute_force(x, ps.download<std::int32_t>("id"), Real(0.1)));
}

TEST_CASE("empty and single-particle sets", "[neighbours]") {
  NeighbourGrid grid(test::backend(), {0, 0, 0}, {1, 1, 1}, Real(0.1));
  ParticleSet empty(test::backend());
  REQUIRE(grid_search(empty, grid).empty());
  ParticleSet one(test::backend());
  fill(one, {{0.5f, 0.5f, 0.5f}});
  const auto pairs = grid_search(one, grid);
  REQUIRE(pairs.size() == 1);
  REQUIRE(pairs[0] == std::set<std::int32_t>{0});  // a particle is its own neighbour
}

TEST_CASE("neighbour counts of 20 000 particles agree with brute force", "[neighbours]") {
  // At the scale where the grid's threads and cells matter; brute force on the host, with
  // the same float test |x_i - x_j|^2 < h^2, is the independent reference: counts exact.
  std::mt19937 rng(4);
  const auto x = uniform(rng, 20000, {0, 0, 0}, {1, 1, 1});
  const Real h = 0.04f;
  std::vector<Index> expected(x.size(), 1);  // a particle is its own neighbour
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      if (norm2(x[i] - x[j]) < h * h) ++expected[i], ++expected[j];
  Backend& b = test::backend();
  ParticleSet ps(b);
  fill(ps, x);
  NeighbourGrid grid(b, {0, 0, 0}, {1, 1, 1}, h);
  grid.build(ps);
  Buffer<Index> counts(b, ps.size());
  SOLVO_RUN_KERNEL(b, test_neighbour_counts, grid.view(), ps.field<Vec3>("position"),
                   counts.data());
  const auto c = counts.to_host();
  const auto id = ps.download<std::int32_t>("id");  // ids number the particles as appended
  std::vector<Index> by_id(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) by_id[std::size_t(id[i])] = c[i];
  REQUIRE(by_id == expected);
}

TEST_CASE("bad grid input is a clear error", "[neighbours]") {
  Backend& b = test::backend();
  REQUIRE_THROWS_WITH(NeighbourGrid(b, {0, 0, 0}, {1, 1, 1}, 0),
                      Catch::Contains("support radius must be positive"));
  REQUIRE_THROWS_WITH(NeighbourGrid(b, {0, 0, 0}, {1, 1, 1}, -0.1f),
                      Catch::Contains("support radius must be positive"));
  REQUIRE_THROWS_WITH(
      NeighbourGrid(b, {0, 0, 0}, {1, 1, 1}, std::numeric_limits<Real>::quiet_NaN()),
      Catch::Contains("support radius must be positive"));
  REQUIRE_THROWS_WITH(NeighbourGrid(b, {0, 0, 0}, {1, 1, 1}, 0.1f, 3),
                      Catch::Contains("cells per support radius must be 1 or 2"));
  REQUIRE_THROWS_WITH(NeighbourGrid(b, {1, 0, 0}, {0, 1, 1}, 0.1f),
                      Catch::Contains("exceeds its maximum"));
  REQUIRE_THROWS_WITH(NeighbourGrid(b, {0, 0, 0}, {1000, 1000, 1000}, 1e-3f),
                      Catch::Contains("cells"));
  ParticleSet ps(b);
  fill(ps, {{0.1f, 0.1f, 0.1f}, {0.2f, std::numeric_limits<Real>::quiet_NaN(), 0.2f}});
  NeighbourGrid grid(b, {0, 0, 0}, {1, 1, 1}, 0.1f);
  REQUIRE_THROWS_WITH(grid.build(ps), Catch::Contains("particle 1 (id 1)") &&
                                          Catch::Contains("non-finite position"));
}

TEST_CASE("periodic grid search equals brute force with images", "[neighbours]") {
  // Axes repeat in every combination, at both cell sizes, with periodic lengths from 2.2 h
  // (two cells: the stencil covers the axis once) to many cells; some particles start
  // outside the domain along the periodic axes (build() wraps them) and the separations handed
  // to the pass are checked as well as the sets.
  const int cells_per_radius = GENERATE(1, 2);
  const int mask = GENERATE(1, 4, 5, 7);
  const Real length = GENERATE(Real(0.22), Real(0.37), Real(1.0));
  const Real h = 0.1f;
  const std::array<bool, 3> periodic{(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
  const Vec3 lo{0, 0, 0}, hi{length, 0.5f, length};
  Vec3 period{0, 0, 0};
  for (int a = 0; a < 3; ++a)
    if (periodic[a]) at(period, a) = at(hi, a) - at(lo, a);
  std::mt19937 rng(5 + mask);
  auto x = uniform(rng, 1200, lo, hi);
  for (int k = 0; k < 50; ++k) x.push_back(x[k] + Vec3{periodic[0] ? length : 0, 0, 0});
  for (int k = 50; k < 100; ++k) x.push_back(x[k] - Vec3{0, 0, periodic[2] ? Real(0.01) : 0});
  ParticleSet ps(test::backend());
  fill(ps, x);
  NeighbourGrid grid(test::backend(), lo, hi, h, cells_per_radius, periodic);
  const auto id = ps.download<std::int32_t>("id");
  REQUIRE(grid_search(ps, grid) == brute_force_periodic(x, id, h, period));

  // After build() every position lies in the domain along the periodic axes.
  const auto xs = ps.download<Vec3>("position");
  for (const Vec3& p : xs)
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) {
        REQUIRE(at(p, a) >= at(lo, a));
        REQUIRE(at(p, a) <= at(hi, a));
      }
  // The separations are the nearest images: sums per particle against brute force.
  Backend& b = test::backend();
  Buffer<Vec3> sums(b, ps.size());
  SOLVO_RUN_KERNEL(b, test_neighbour_separations, grid.view(), ps.field<Vec3>("position"),
                   sums.data());
  const auto got = sums.to_host();
  for (std::size_t i = 0; i < xs.size(); ++i) {
    Vec3 expected{0, 0, 0};
    for (std::size_t j = 0; j < xs.size(); ++j) {
      const Vec3 r = nearest_image(xs[i] - xs[j], period);
      if (norm2(r) < h * h) expected += r;
    }
    REQUIRE(norm(got[i] - expected) < 1e-5f);
  }
}

TEST_CASE("a periodic axis shorter than two support radii is an error", "[neighbours]") {
  REQUIRE_THROWS_WITH(
      NeighbourGrid(test::backend(), {0, 0, 0}, {0.19f, 1, 1}, 0.1f, 1, {true, false, false}),
      Catch::Contains("periodic axis x") && Catch::Contains("shorter than two support radii"));
  REQUIRE_NOTHROW(
      NeighbourGrid(test::backend(), {0, 0, 0}, {0.2f, 1, 1}, 0.1f, 2, {true, false, false}));
}

TEST_CASE("a grid with a skin is reused, exactly, until a particle has moved half the skin",
          "[neighbours]") {
  // Closed and periodic, at both cell sizes: after the build the particles move in steps
  // (less than skin / 2 from where the build saw them in all), and the grid that is not built
  // again, and a neighbour list recorded at the build and read since, hand out exactly the
  // pairs within h of the positions as they are. Then a particle moves farther, one is
  // appended, one becomes non-finite: each time update() builds.
  const int cells_per_radius = GENERATE(1, 2);
  const int mask = GENERATE(0, 1, 5);
  const Real h = 0.1f, skin = 0.03f;
  const std::array<bool, 3> periodic{(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
  const Vec3 lo{0, 0, 0}, hi{0.6f, 0.5f, 0.45f};
  Vec3 period{0, 0, 0};
  for (int a = 0; a < 3; ++a)
    if (periodic[a]) at(period, a) = at(hi, a) - at(lo, a);
  std::mt19937 rng(11 + mask + 7 * cells_per_radius);
  Backend& b = test::backend();
  ParticleSet ps(b);
  fill(ps, uniform(rng, 2500, lo - Vec3{0.02f, 0.02f, 0.02f}, hi + Vec3{0.02f, 0.02f, 0.02f}));
  NeighbourGrid grid(b, lo, hi, h, cells_per_radius, periodic, skin);
  REQUIRE(grid.skin() == skin);
  NeighbourList list;
  const auto expected = [&] {
    return brute_force_periodic(ps.download<Vec3>("position"), ps.download<std::int32_t>("id"), h,
                                period);
  };
  REQUIRE(grid.update(ps));
  const std::uint64_t built = grid.generation();
  bool record = false;
  NeighbourListView view = list.prepare(b, grid, ps.size(), 96, record);
  REQUIRE(record);
  REQUIRE(listed_search(ps, grid, view, true) == expected());

  std::uniform_real_distribution<Real> unit(-1, 1);
  for (int round = 0; round < 3; ++round) {
    auto x = ps.download<Vec3>("position");
    for (Vec3& p : x) {
      Vec3 d{unit(rng), unit(rng), unit(rng)};
      const Real length = norm(d);
      if (length > 0) p += (Real(0.16) * skin * unit(rng) / length) * d;  // 3 x 0.16 < 0.5
    }
    ps.upload("position", x);
    if (round == 1) grid.queue_displacement_check(ps);  // as the simulation queues it
    REQUIRE_FALSE(grid.update(ps));
    REQUIRE(grid.generation() == built);
    view = list.prepare(b, grid, ps.size(), 96, record);
    REQUIRE_FALSE(record);
    const Pairs now = expected();
    REQUIRE(search(ps, grid) == now);
    REQUIRE(listed_search(ps, grid, view, false) == now);
  }

  auto x = ps.download<Vec3>("position");
  x[7].y += Real(1.2) * skin;  // at least 0.72 skin from where the build saw it
  ps.upload("position", x);
  REQUIRE(grid.update(ps));
  REQUIRE(grid.generation() == built + 1);
  view = list.prepare(b, grid, ps.size(), 96, record);
  REQUIRE(record);
  REQUIRE(listed_search(ps, grid, view, true) == expected());

  REQUIRE_FALSE(grid.update(ps));
  const Index added = ps.append(1);
  ps.upload("position", std::vector<Vec3>{Vec3{0.3f, 0.25f, 0.2f}}, added);
  REQUIRE(grid.update(ps));
  REQUIRE(search(ps, grid) == expected());

  x = ps.download<Vec3>("position");
  x[3].x = std::numeric_limits<Real>::quiet_NaN();
  ps.upload("position", x);
  REQUIRE(grid.update(ps));
  REQUIRE_THROWS_WITH(grid.check(ps), Catch::Contains("non-finite position"));
}

TEST_CASE("a particle the list was not recorded for is met through the grid", "[neighbours]") {
  // The fluids record their fluid particles alone; with a skin the list lives on, and a solid
  // particle that detaches is read from it as fluid. Recorded for every particle first, then
  // (after a build that reorders them) for half of them: the other half must not read what
  // the first recording left, but scan the grid, and every particle meets exactly its pairs.
  const Real h = 0.1f, skin = 0.03f;
  const Vec3 lo{0, 0, 0}, hi{0.6f, 0.5f, 0.45f};
  std::mt19937 rng(5);
  Backend& b = test::backend();
  ParticleSet ps(b);
  fill(ps, uniform(rng, 2500, lo, hi));
  NeighbourGrid grid(b, lo, hi, h, 2, {false, false, false}, skin);
  NeighbourList list;
  bool record = false;
  REQUIRE(grid.update(ps));
  NeighbourListView view = list.prepare(b, grid, ps.size(), 96, record);
  REQUIRE(record);
  const auto expected = [&] {
    return brute_force(ps.download<Vec3>("position"), ps.download<std::int32_t>("id"), h);
  };
  REQUIRE(listed_search(ps, grid, view, true) == expected());
  auto x = ps.download<Vec3>("position");
  std::shuffle(x.begin(), x.end(), rng);  // a build after this reorders every particle
  ps.upload("position", x);
  REQUIRE(grid.update(ps));
  view = list.prepare(b, grid, ps.size(), 96, record);
  REQUIRE(record);
  std::vector<std::int32_t> half = ps.download<std::int32_t>("id");
  for (auto& k : half) k = k % 2;
  const Buffer<std::int32_t> recorded(b, half);
  listed_search(ps, grid, view, true, recorded.data());
  REQUIRE(listed_search(ps, grid, view, false) == expected());
}

TEST_CASE("a negative skin is an error", "[neighbours]") {
  REQUIRE_THROWS_WITH(NeighbourGrid(test::backend(), Vec3{0, 0, 0}, Vec3{1, 1, 1}, 0.1f, 2,
                                    {false, false, false}, -0.01f),
                      Catch::Contains("skin must be at least 0"));
}
