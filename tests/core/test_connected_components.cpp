// Connected components (region growing) against a brute-force breadth-first search: both
// algorithms and the link graph, on every backend, give the oracle's labels.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <queue>
#include <random>

#include "backend_fixture.hpp"
#include "solvo/connected_components.hpp"
#include "solvo/particle_set.hpp"

using namespace solvo;

namespace {

/// The labels the algorithms must produce: smallest index of each component, -1 for
/// non-members, by BFS over all pairs.
/// `period_x` > 0: x repeats with that period (separations are the nearest images).
std::vector<Index> brute_force(const std::vector<Vec3>& x, const std::vector<std::int32_t>& g,
                               Real r, Real period_x = 0) {
  const auto near = [&](Vec3 d) {
    if (period_x > 0) d.x -= period_x * std::round(d.x / period_x);
    return norm2(d) < r * r;
  };
  const std::size_t n = x.size();
  std::vector<Index> label(n, -1);
  for (std::size_t s = 0; s < n; ++s) {
    if (g[s] < 0 || label[s] >= 0) continue;
    std::queue<std::size_t> q;
    q.push(s);
    label[s] = Index(s);
    while (!q.empty()) {
      const std::size_t i = q.front();
      q.pop();
      for (std::size_t j = 0; j < n; ++j)
        if (label[j] < 0 && g[j] == g[i] && near(x[i] - x[j])) {
          label[j] = Index(s);
          q.push(j);
        }
    }
  }
  return label;
}

struct Case {
  std::vector<Vec3> x;
  std::vector<std::int32_t> group;
};

/// Blobs of points on a jittered lattice (connected within 1.5 spacings), some touching a
/// blob of another group, plus scattered loners and non-member particles.
Case make_case(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  Case c;
  const float d = 0.01f;
  for (int blob = 0; blob < 6; ++blob) {
    const Vec3 centre{0.1f + 0.12f * float(blob % 3), 0.1f + 0.15f * float(blob / 3), 0.1f};
    const int half = 3 + blob % 3;
    for (int i = -half; i <= half; ++i)
      for (int j = -half; j <= half; ++j)
        for (int k = -half; k <= half; ++k) {
          if (i * i + j * j + k * k > half * half) continue;
          c.x.push_back(centre + Vec3{d * (float(i) + 0.2f * u(rng)),
                                      d * (float(j) + 0.2f * u(rng)),
                                      d * (float(k) + 0.2f * u(rng))});
          // Blob 1 and 2 touch but belong to different bodies; 4 and 5 share a body.
          c.group.push_back(blob == 5 ? 4 : blob);
        }
  }
  for (int i = 0; i < 300; ++i) {
    c.x.push_back({0.4f * u(rng), 0.4f * u(rng), 0.2f * u(rng)});
    c.group.push_back(u(rng) < 0.3f ? -1 : 7);
  }
  // Shuffle so that labels do not follow blob order.
  std::vector<std::size_t> order(c.x.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  Case s;
  for (std::size_t i : order) {
    s.x.push_back(c.x[i]);
    s.group.push_back(c.group[i]);
  }
  return s;
}

/// The case's particles in `ps` (empty before): positions, and groups in the body column.
void load(ParticleSet& ps, const Case& c) {
  ps.append(Index(c.x.size()));
  ps.upload("position", c.x);
  ps.upload("body", c.group);
}

}  // namespace

TEST_CASE("both component algorithms equal breadth-first search", "[components]") {
  Backend& b = test::backend();
  for (unsigned seed : {1u, 2u, 3u}) {
    const Case c = make_case(seed);
    ParticleSet ps(b);
    load(ps, c);
    const Real link = Real(0.015);
    NeighbourGrid grid(b, {-0.1f, -0.1f, -0.1f}, {0.6f, 0.6f, 0.4f}, link, 2);
    grid.build(ps);  // reorders: read back the sorted state for the oracle
    const auto x = ps.download<Vec3>("position");
    const auto g = ps.download<std::int32_t>("body");
    const std::vector<Index> expected = brute_force(x, g, link);
    Index roots = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) roots += expected[i] == Index(i);
    for (auto algorithm : {ComponentAlgorithm::label_propagation, ComponentAlgorithm::union_find}) {
      INFO("seed " << seed << ", " << to_string(algorithm));
      Buffer<Index> labels(b, ps.size());
      const ComponentsResult r =
          connected_components(b, grid.view(), ps.field<Vec3>("position"),
                               ps.field<std::int32_t>("body"), link, labels.view(), algorithm);
      CHECK(labels.to_host() == expected);
      CHECK(r.components == roots);
      if (algorithm == ComponentAlgorithm::label_propagation) CHECK(r.sweeps > 1);
    }
    CHECK(roots > 6);  // the blobs and the loners: not a vacuous case
  }
}

TEST_CASE("components join across a periodic axis", "[components]") {
  // The blobs centred at x = 0.1 and 0.34 cross the ends of a domain periodic along x from
  // 0.05 to 0.37: each must stay one component, joined across the seam.
  Backend& b = test::backend();
  const Case c = make_case(4);
  ParticleSet ps(b);
  load(ps, c);
  const Real link = Real(0.015), lo = 0.05f, hi = 0.37f;
  NeighbourGrid grid(b, {lo, -0.1f, -0.1f}, {hi, 0.6f, 0.4f}, link, 2, {true, false, false});
  grid.build(ps);  // wraps and reorders: the oracle reads the state after it
  const auto x = ps.download<Vec3>("position");
  const auto g = ps.download<std::int32_t>("body");
  const std::vector<Index> expected = brute_force(x, g, link, hi - lo);
  Index roots = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) roots += expected[i] == Index(i);
  for (auto algorithm : {ComponentAlgorithm::label_propagation, ComponentAlgorithm::union_find}) {
    INFO(to_string(algorithm));
    Buffer<Index> labels(b, ps.size());
    const ComponentsResult r =
        connected_components(b, grid.view(), ps.field<Vec3>("position"),
                             ps.field<std::int32_t>("body"), link, labels.view(), algorithm);
    CHECK(labels.to_host() == expected);
    CHECK(r.components == roots);
  }
  Index roots_closed = 0;
  const auto closed = brute_force(x, g, link);
  for (std::size_t i = 0; i < closed.size(); ++i) roots_closed += closed[i] == Index(i);
  CHECK(roots < roots_closed);  // the seam joins pieces: not a vacuous case
}

TEST_CASE("a link graph labels like the grid while members leave and split", "[components]") {
  Backend& b = test::backend();
  for (unsigned seed : {1u, 2u}) {
    INFO("seed " << seed);
    const Case c = make_case(seed);
    ParticleSet ps(b);
    load(ps, c);
    std::map<std::int32_t, std::int32_t> first_group;  // by id
    {
      const auto id = ps.download<std::int32_t>("id");
      for (std::size_t i = 0; i < id.size(); ++i) first_group[id[i]] = c.group[i];
    }
    const Real link = Real(0.015);
    NeighbourGrid grid(b, {-0.1f, -0.1f, -0.1f}, {0.6f, 0.6f, 0.4f}, link, 2);
    grid.build(ps);
    const LinkGraph graph(b, grid.view(), ps.field<Vec3>("position"),
                          ps.field<std::int32_t>("body"), ps.field<std::int32_t>("id"), link);
    Index members = 0;
    for (auto g : c.group) members += g >= 0;
    CHECK(graph.members() == members);
    std::mt19937 rng(seed);
    for (int round = 0; round < 3; ++round) {
      INFO("round " << round);
      // The particle set moves on: shuffled (as a moving fluid reorders it), a third of
      // the members dissolve, and the part of each group at x > 0.3 becomes a new group
      // (a body that split). Positions do not change: rigid bodies keep their distances.
      auto x = ps.download<Vec3>("position");
      auto g = ps.download<std::int32_t>("body");
      auto id = ps.download<std::int32_t>("id");
      std::uniform_real_distribution<float> u(0, 1);
      for (std::size_t i = 0; i < g.size(); ++i) {
        if (g[i] >= 0 && u(rng) < 0.33f) g[i] = -1;
        if (g[i] >= 0 && g[i] < 100 && x[i].x > 0.3f) g[i] += 100;
      }
      std::vector<std::size_t> order(x.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::shuffle(order.begin(), order.end(), rng);
      std::vector<Vec3> xs;
      std::vector<std::int32_t> gs, ids;
      for (std::size_t i : order) {
        xs.push_back(x[i]);
        gs.push_back(g[i]);
        ids.push_back(id[i]);
      }
      ps.upload("position", xs);
      ps.upload("body", gs);
      ps.upload("id", ids);
      Buffer<Index> labels(b, ps.size());
      const ComponentsResult r = connected_components(b, graph, ps.field<std::int32_t>("body"),
                                                      ps.field<std::int32_t>("id"), labels.view());
      const std::vector<Index> expected = brute_force(xs, gs, link);
      Index roots = 0;
      for (std::size_t i = 0; i < expected.size(); ++i) roots += expected[i] == Index(i);
      CHECK(labels.to_host() == expected);
      CHECK(r.components == roots);
      CHECK(roots > 6);
    }
    // A particle that was not a member when the graph was built cannot join.
    auto g = ps.download<std::int32_t>("body");
    const auto id = ps.download<std::int32_t>("id");
    std::size_t outsider = 0;
    while (outsider < g.size() && first_group[id[outsider]] >= 0) ++outsider;
    REQUIRE(outsider < g.size());
    g[outsider] = 7;
    ps.upload("body", g);
    Buffer<Index> labels(b, ps.size());
    CHECK_THROWS_WITH(connected_components(b, graph, ps.field<std::int32_t>("body"),
                                           ps.field<std::int32_t>("id"), labels.view()),
                      Catch::Contains("joined after the link graph was built"));
  }
}

TEST_CASE("a link graph built on a grid reused with a skin holds every link", "[components]") {
  // Rigid bodies build their graph in a step whose grid may be some steps old: with a skin
  // the particles have moved up to skin / 2 since they were sorted, across cell faces.
  Backend& b = test::backend();
  const Case c = make_case(3);
  ParticleSet ps(b);
  load(ps, c);
  const Real link = Real(0.015), skin = Real(0.01);
  NeighbourGrid grid(b, {-0.1f, -0.1f, -0.1f}, {0.6f, 0.6f, 0.4f}, link, 2, {false, false, false},
                     skin);
  grid.build(ps);
  std::vector<Vec3> x = ps.download<Vec3>("position");
  const std::vector<std::int32_t> g = ps.download<std::int32_t>("body");
  const Vec3 shift{Real(0.0028), Real(-0.0028), Real(-0.0028)};  // below skin / 2
  for (auto& p : x) p += shift;
  ps.upload("position", x);
  REQUIRE_FALSE(grid.update(ps));  // still valid: reused
  const LinkGraph graph(b, grid.view(), ps.field<Vec3>("position"), ps.field<std::int32_t>("body"),
                        ps.field<std::int32_t>("id"), link);
  std::int64_t pairs = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      pairs += g[i] >= 0 && g[i] == g[j] && norm2(x[i] - x[j]) < link * link;
  CHECK(graph.links() == 2 * pairs);  // each link in both members' rows
  Buffer<Index> labels(b, ps.size());
  connected_components(b, graph, ps.field<std::int32_t>("body"), ps.field<std::int32_t>("id"),
                       labels.view());
  CHECK(labels.to_host() == brute_force(x, g, link));
}

TEST_CASE("a link radius beyond the grid's reach is refused", "[components]") {
  Backend& b = test::backend();
  ParticleSet ps(b);
  ps.append(2);
  NeighbourGrid grid(b, {0, 0, 0}, {1, 1, 1}, Real(0.1));
  grid.build(ps);
  Buffer<Index> labels(b, 2);
  CHECK_THROWS_WITH(connected_components(b, grid.view(), ps.field<Vec3>("position"),
                                         ps.field<std::int32_t>("body"), Real(0.2), labels.view(),
                                         ComponentAlgorithm::union_find),
                    Catch::Contains("at most the grid's support radius"));
}
