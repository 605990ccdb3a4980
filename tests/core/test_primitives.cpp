// The backend primitives against std algorithms on the host.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>
#include <random>

#include "backend_fixture.hpp"
#include "solvo/buffer.hpp"
#include "test_kernels.hpp"

using namespace solvo;

TEST_CASE("parallel_for visits every index once", "[primitives]") {
  Backend& b = test::backend();
  for (Index n : {0, 1, 1000, 100003}) {
    std::vector<Real> host(static_cast<std::size_t>(n));
    std::iota(host.begin(), host.end(), Real(0));
    Buffer<Real> values(b, host);
    SOLVO_RUN_KERNEL(b, test_square, values.view());
    const auto out = values.to_host();
    for (Index i = 0; i < n; ++i) REQUIRE(out[i] == host[i] * host[i]);
  }
}

TEST_CASE("transform_reduce sums and maxima", "[primitives]") {
  Backend& b = test::backend();
  std::mt19937 rng(7);
  for (Index n : {0, 1, 5000, 300001}) {
    std::vector<double> d(static_cast<std::size_t>(n));
    std::vector<std::int32_t> k(static_cast<std::size_t>(n));
    for (Index i = 0; i < n; ++i) {
      d[i] = std::uniform_real_distribution<double>(-1, 1)(rng);
      k[i] = std::int32_t(rng() % 1000000);
    }
    const double expected = std::accumulate(d.begin(), d.end(), 0.0);
    double sum_abs = 0;
    for (double x : d) sum_abs += std::abs(x);
    Buffer<double> dd(b, d);
    Buffer<std::int32_t> kk(b, k);
    // Summation order differs between backends: the worst-case rounding bound of a sum
    // in any order is n * eps * sum |d|.
    REQUIRE(SOLVO_RUN_KERNEL(b, test_sum, View<const double>(dd.view())) ==
            Approx(expected).margin(n * 2.3e-16 * sum_abs));
    const std::int32_t expected_max =
        n ? *std::max_element(k.begin(), k.end()) : std::int32_t(-2147483647 - 1);
    REQUIRE(SOLVO_RUN_KERNEL(b, test_max, View<const std::int32_t>(kk.view())) == expected_max);
  }
}

TEST_CASE("a read-back returns the result queued before it, not later ones", "[primitives]") {
  // The lagged time step of wcsph: a reduction queued into backend memory, a read-back
  // started behind it, more work (here a second reduction into the same memory) queued
  // after; wait() must return the first result. Exact sums: small integers.
  Backend& b = test::backend();
  const Index n = 300001;
  std::vector<double> ones(std::size_t(n), 1.0), twos(std::size_t(n), 2.0);
  Buffer<double> a(b, ones), c(b, twos), out(b, 2);
  auto first = b.read_back(sizeof(double)), second = b.read_back(sizeof(double));
  SOLVO_RUN_KERNEL(b, test_sum_to, View<const double>(a.view()), out.data());
  first->start(out.data());
  SOLVO_RUN_KERNEL(b, test_sum_to, View<const double>(c.view()), out.data());
  SOLVO_RUN_KERNEL(b, test_sum_to, View<const double>(a.view()), out.data() + 1);
  second->start(out.data() + 1);
  REQUIRE(*static_cast<const double*>(first->wait()) == double(n));
  REQUIRE(*static_cast<const double*>(second->wait()) == double(n));
  REQUIRE(out.at(0) == 2.0 * double(n));
  // Of nothing: the initial value.
  SOLVO_RUN_KERNEL(b, test_sum_to, View<const double>{c.data(), 0}, out.data());
  first->start(out.data());
  REQUIRE(*static_cast<const double*>(first->wait()) == 0.0);
}

TEST_CASE("exclusive_scan matches std::exclusive_scan, in place", "[primitives]") {
  Backend& b = test::backend();
  std::mt19937 rng(11);
  for (Index n : {0, 1, 7, 65535, 65536, 1000001}) {
    std::vector<std::int32_t> v(static_cast<std::size_t>(n));
    for (auto& x : v) x = std::int32_t(rng() % 5);
    std::vector<std::int32_t> expected(v.size());
    std::exclusive_scan(v.begin(), v.end(), expected.begin(), 0);
    Buffer<std::int32_t> buf(b, v);
    SOLVO_RUN_KERNEL(b, test_exclusive_scan, buf.view());
    REQUIRE(buf.to_host() == expected);
  }
}

TEST_CASE("sort_by_key is a stable sort", "[primitives]") {
  Backend& b = test::backend();
  std::mt19937 rng(3);
  for (Index n : {0, 1, 100, 200000}) {
    std::vector<std::uint32_t> keys(static_cast<std::size_t>(n));
    std::vector<Index> values(static_cast<std::size_t>(n));
    for (Index i = 0; i < n; ++i) {
      keys[i] = rng() % 1000;  // many equal keys: stability matters
      values[i] = i;
    }
    std::vector<Index> expected = values;
    std::stable_sort(expected.begin(), expected.end(),
                     [&](Index l, Index r) { return keys[l] < keys[r]; });
    Buffer<std::uint32_t> k(b, keys);
    Buffer<Index> v(b, values);
    SOLVO_RUN_KERNEL(b, test_sort_by_key, k.view(), v.view());
    REQUIRE(v.to_host() == expected);
    auto sorted_keys = keys;
    std::stable_sort(sorted_keys.begin(), sorted_keys.end());
    REQUIRE(k.to_host() == sorted_keys);
  }
}

TEST_CASE("counting_sort groups indices by bin", "[primitives]") {
  Backend& b = test::backend();
  std::mt19937 rng(5);
  for (auto [n, bins] :
       {std::pair<Index, std::uint32_t>{0, 4}, {1, 1}, {10000, 97}, {500000, 300000}}) {
    std::vector<std::uint32_t> keys(static_cast<std::size_t>(n));
    for (auto& k : keys) k = rng() % bins;
    Buffer<std::uint32_t> k(b, keys);
    Buffer<Index> start(b, Index(bins) + 1);
    Buffer<Index> order(b, n);
    SOLVO_RUN_KERNEL(b, test_counting_sort, View<const std::uint32_t>(k.view()), bins, start.data(),
                     order.data());
    const auto s = start.to_host();
    auto o = order.to_host();
    REQUIRE(s.front() == 0);
    REQUIRE(s.back() == n);
    for (std::uint32_t c = 0; c < bins; ++c) {
      for (Index j = s[c]; j < s[c + 1]; ++j) REQUIRE(keys[o[j]] == c);
    }
    std::sort(o.begin(), o.end());
    for (Index i = 0; i < n; ++i) REQUIRE(o[i] == i);  // a permutation
    if (b.kind() == BackendKind::openmp) {
      // The OpenMP sort is stable, whatever the thread count: each bin lists its indices in
      // increasing order, as std::stable_sort of the indices by key does. (CUDA hands out
      // the slots in a bin with atomics, in any order.)
      std::vector<Index> stable(keys.size());
      std::iota(stable.begin(), stable.end(), Index(0));
      std::stable_sort(stable.begin(), stable.end(),
                       [&](Index l, Index r) { return keys[l] < keys[r]; });
      REQUIRE(order.to_host() == stable);
    }
  }
}
