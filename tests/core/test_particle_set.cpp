// The particle set: typed columns, errors, append / remove / reorder keep columns aligned.
#include <algorithm>
#include <catch2/catch.hpp>
#include <numeric>
#include <random>

#include "backend_fixture.hpp"
#include "solvo/buffer.hpp"
#include "solvo/particle_set.hpp"
#include "solvo/phase.hpp"

using namespace solvo;

namespace {
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("core columns exist with units and export flags", "[particles]") {
  ParticleSet ps(test::backend());
  REQUIRE(ps.size() == 0);
  for (const char* name : {"id", "phase", "body", "position", "velocity"})
    REQUIRE(ps.has_field(name));
  REQUIRE(ps.info("position").unit == "m");
  REQUIRE(ps.info("velocity").type == FieldType::vec3);
  REQUIRE(ps.info("id").exported);
}

TEST_CASE("field errors name the field and the types", "[particles]") {
  ParticleSet ps(test::backend());
  ps.add_field<Real>("density", "kg/m^3");
  const std::string missing = message_of([&] { ps.field<Real>("densty"); });
  REQUIRE_THAT(missing, Catch::Contains("no field 'densty'") && Catch::Contains("density"));
  const std::string wrong = message_of([&] { ps.field<Vec3>("density"); });
  REQUIRE_THAT(wrong, Catch::Contains("'density' holds scalar") && Catch::Contains("vec3"));
  const std::string retype = message_of([&] { ps.add_field<std::int32_t>("density", "1"); });
  REQUIRE_THAT(retype, Catch::Contains("already exists as scalar"));
  REQUIRE_NOTHROW(ps.add_field<Real>("density", "kg/m^3"));  // same type: the same column
}

TEST_CASE("append gives fresh ids, zeroed columns and body -1", "[particles]") {
  ParticleSet ps(test::backend());
  ps.add_field<double>("excitation", "J");
  REQUIRE(ps.append(3) == 0);
  REQUIRE(ps.append(5000) == 3);  // grows past the first capacity
  REQUIRE(ps.size() == 5003);
  const auto id = ps.download<std::int32_t>("id");
  for (Index i = 0; i < ps.size(); ++i) REQUIRE(id[i] == i);
  for (auto b : ps.download<std::int32_t>("body")) REQUIRE(b == -1);
  for (auto e : ps.download<double>("excitation")) REQUIRE(e == 0.0);
  REQUIRE_THROWS_WITH(ps.append(-1), Catch::Contains("cannot append -1"));
  REQUIRE_THROWS_WITH(ps.append(max_particles), Catch::Contains("cannot append"));
  REQUIRE_THROWS_WITH(ps.upload("id", std::vector<std::int32_t>(10), 5000),
                      Catch::Contains("exceeds the 5003 particles"));
}

TEST_CASE("remove compacts every column consistently, keeping order", "[particles]") {
  ParticleSet ps(test::backend());
  ps.add_field<Real>("temperature", "K");
  const Index n = 10000;
  ps.append(n);
  std::vector<Vec3> x(n);
  std::vector<Real> t(n);
  std::vector<std::int32_t> flags(n);
  for (Index i = 0; i < n; ++i) {
    x[i] = {Real(i), Real(2 * i), Real(-i)};
    t[i] = Real(i) * Real(0.5);
    flags[i] = (i % 3 == 0) ? 1 : 0;  // remove every third particle (bubbles vanishing)
  }
  ps.upload("position", x);
  ps.upload("temperature", t);
  Buffer<std::int32_t> f(test::backend(), flags);
  const Index removed = ps.remove(f.view());
  REQUIRE(removed == (n + 2) / 3);
  REQUIRE(ps.size() == n - removed);
  const auto id = ps.download<std::int32_t>("id");
  const auto xs = ps.download<Vec3>("position");
  const auto ts = ps.download<Real>("temperature");
  Index k = 0;
  for (Index i = 0; i < n; ++i) {
    if (flags[i]) continue;
    REQUIRE(id[k] == i);
    REQUIRE(xs[k].y == Real(2 * i));
    REQUIRE(ts[k] == t[i]);
    ++k;
  }
  // New particles after a removal are zero-filled, with ids never used before.
  const Index first = ps.append(2);
  REQUIRE(ps.download<Real>("temperature")[first] == 0);
  REQUIRE(ps.download<std::int32_t>("id")[first] == n);
  // Removing everything leaves an empty, usable set.
  Buffer<std::int32_t> all(test::backend(), std::vector<std::int32_t>(ps.size(), 1));
  ps.remove(all.view());
  REQUIRE(ps.size() == 0);
  REQUIRE(ps.append(1) == 0);
}

TEST_CASE("reorder permutes every column", "[particles]") {
  ParticleSet ps(test::backend());
  const Index n = 4097;
  ps.append(n);
  std::vector<Index> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::reverse(order.begin(), order.end());
  Buffer<Index> o(test::backend(), order);
  ps.reorder(o.view());
  const auto id = ps.download<std::int32_t>("id");
  for (Index i = 0; i < n; ++i) REQUIRE(id[i] == n - 1 - i);
  Buffer<Index> short_order(test::backend(), std::vector<Index>(3));
  REQUIRE_THROWS_WITH(ps.reorder(short_order.view()), Catch::Contains("needs 4097 indices"));
}

TEST_CASE("reorder moves every column of every type with its particle", "[particles]") {
  // More columns than one batched gather holds (16 on CUDA), of all four element sizes,
  // each value tied to the particle's id; a random permutation must keep them together.
  ParticleSet ps(test::backend());
  const Index n = 3001;
  ps.append(n);
  const auto id0 = ps.download<std::int32_t>("id");
  for (int c = 0; c < 6; ++c) {
    const std::string k = std::to_string(c);
    ps.add_field<Real>("r" + k, "1", false);
    ps.add_field<Vec3>("v" + k, "1", false);
    ps.add_field<std::int32_t>("i" + k, "1", false);
    ps.add_field<double>("d" + k, "1", false);
    std::vector<Real> r(n);
    std::vector<Vec3> v(n);
    std::vector<std::int32_t> in(n);
    std::vector<double> d(n);
    for (Index i = 0; i < n; ++i) {
      const int q = id0[std::size_t(i)];
      r[std::size_t(i)] = Real(q + c);
      v[std::size_t(i)] = {Real(q), Real(-q), Real(c)};
      in[std::size_t(i)] = 7 * q + c;
      d[std::size_t(i)] = 0.5 * q + 1e-9 * c;
    }
    ps.upload("r" + k, r);
    ps.upload("v" + k, v);
    ps.upload("i" + k, in);
    ps.upload("d" + k, d);
  }
  std::vector<Index> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  Buffer<Index> o(test::backend(), order);
  ps.reorder(o.view());
  ps.reorder(o.view());  // twice: the spares swapped in must be whole columns too
  const auto id = ps.download<std::int32_t>("id");
  for (Index i = 0; i < n; ++i)
    REQUIRE(id[std::size_t(i)] == id0[std::size_t(order[std::size_t(order[std::size_t(i)])])]);
  for (int c = 0; c < 6; ++c) {
    const std::string k = std::to_string(c);
    const auto r = ps.download<Real>("r" + k);
    const auto v = ps.download<Vec3>("v" + k);
    const auto in = ps.download<std::int32_t>("i" + k);
    const auto d = ps.download<double>("d" + k);
    for (Index i = 0; i < n; ++i) {
      const int q = id[std::size_t(i)];
      const std::size_t j = std::size_t(i);
      if (r[j] != Real(q + c) || v[j].x != Real(q) || v[j].y != Real(-q) || v[j].z != Real(c) ||
          in[j] != 7 * q + c || d[j] != 0.5 * q + 1e-9 * c)
        FAIL("column set " << c << " wrong at particle " << i << " (id " << q << ")");
    }
  }
}

TEST_CASE("appends leave no slack, and a reorder's spares hold a fraction of the columns",
          "[particles]") {
  // A scene appends its fluid, then its walls: the columns hold exactly their particles.
  // A reorder of 2M particles then allocates spares for only a group of columns at a time
  // (on CUDA, where every column once had a spare of its own, 32 MiB a launch; on OpenMP
  // one column of each element size), each value still with its particle.
  Backend& b = test::backend();
  const std::size_t before = b.memory_use().current;
  ParticleSet ps(b);
  for (int c = 0; c < 6; ++c) ps.add_field<Vec3>("v" + std::to_string(c), "1", false);
  const Index fluid = 1500000, walls = 500000, n = fluid + walls;
  ps.append(fluid);
  ps.append(walls);
  std::size_t per_particle = 0;
  for (const FieldInfo& f : ps.fields()) per_particle += element_size(f.type);
  const std::size_t columns = b.memory_use().current - before;
  REQUIRE(columns == per_particle * std::size_t(n));
  std::vector<Index> order(static_cast<std::size_t>(n));
  std::vector<Vec3> v(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) {
    order[std::size_t(i)] = n - 1 - i;
    v[std::size_t(i)] = {Real(i), Real(0), Real(1)};
  }
  ps.upload("v5", v);
  Buffer<Index> o(b, order);
  const std::size_t with_order = b.memory_use().current;
  ps.reorder(o.view());
  const std::size_t spares = b.memory_use().current - with_order;
  INFO("columns " << columns << " bytes, spares " << spares << " bytes");
  REQUIRE(spares > 0);
  REQUIRE(spares * 3 < columns);
  const auto id = ps.download<std::int32_t>("id");
  const auto v5 = ps.download<Vec3>("v5");
  for (Index i = 0; i < n; i += 9973) {
    REQUIRE(id[std::size_t(i)] == n - 1 - i);
    REQUIRE(v5[std::size_t(i)].x == Real(n - 1 - i));
    REQUIRE(v5[std::size_t(i)].z == Real(1));
  }
}
