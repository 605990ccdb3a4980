// solvo::State, the checkpoint file that holds it, and the scene comparison of restarts.
#include <catch2/catch.hpp>

#include <filesystem>
#include <limits>

#include "checkpoint.hpp"
#include "scene_diff.hpp"
#include "solvo/state.hpp"

using namespace solvo;

namespace {
State sample_state(std::int64_t step) {
  State s;
  s.put("simulation/step", step);
  s.put("simulation/time", 0.1 + 1e-17);
  s.put("a/reals", std::vector<Real>{Real(1.5), -std::numeric_limits<Real>::denorm_min(), 0});
  s.put("a/ints", std::vector<std::int32_t>{-1, 2147483647});
  s.put("a/empty", std::vector<double>{});
  s.put("a/vectors", std::vector<Vec3>{{1, 2, 3}, {4, 5, 6}});
  s.put_text("a/text", "line one\nline two");
  s.put_text("a/no_text", "");
  return s;
}
}  // namespace

TEST_CASE("state entries keep their values and types") {
  const State s = sample_state(7);
  CHECK(s.get_one<std::int64_t>("simulation/step") == 7);
  CHECK(s.get<std::int32_t>("a/ints") == std::vector<std::int32_t>{-1, 2147483647});
  CHECK(s.get_vec3("a/vectors")[1].y == Real(5));
  CHECK(s.get_text("a/text") == "line one\nline two");
  CHECK_THROWS_WITH(s.get<double>("a/ints"), Catch::Contains("holds int32, read as float64"));
  CHECK_THROWS_WITH(s.get<double>("a/missing"), Catch::Contains("no entry 'a/missing'"));
  const State a = s.subtree("a");
  CHECK(a.has("ints"));
  CHECK_FALSE(a.has("simulation/step"));
  State g;
  g.graft("plugins/x", a);
  CHECK(g.get_text("plugins/x/text") == "line one\nline two");
}

TEST_CASE("a checkpoint file holds the state bit for bit, and the newest ones are kept") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "solvo-test-checkpoint";
  fs::remove_all(dir);
  for (std::int64_t step : {3, 10, 200}) app::write_checkpoint(dir.string(), sample_state(step), 2);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir / "checkpoints"))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names ==
        std::vector<std::string>{"checkpoint_000000000010.h5", "checkpoint_000000000200.h5"});
  const auto newest = app::newest_checkpoint(dir.string());
  REQUIRE(newest);
  const State read = app::read_checkpoint(*newest);
  const State want = sample_state(200);
  REQUIRE(read.entries().size() == want.entries().size());
  for (const auto& [key, e] : want.entries()) {
    INFO(key);
    const StateEntry& r = read.entry(key);
    CHECK(r.type == e.type);
    CHECK(r.count == e.count);
    CHECK(r.components == e.components);
    CHECK(r.bytes == e.bytes);
  }
  CHECK_FALSE(app::newest_checkpoint((dir / "nothing").string()));
  CHECK_THROWS_WITH(app::read_checkpoint((dir / "missing.h5").string()),
                    Catch::Contains("cannot open"));
  fs::remove_all(dir);
}

TEST_CASE("scenes are compared key by key") {
  const std::string a =
      "time: {end: 1, dt_max: 0.001}\nphenomena:\n  - {plugin: dissolution, x: 1}\n";
  const std::string b =
      "time: {end: 2, dt_max: 0.001}\nphenomena:\n  - {plugin: dissolution, x: 2, y: 3}\n";
  CHECK(app::differing_keys(a, b) ==
        std::vector<std::string>{"phenomena.0.x", "phenomena.0.y", "time.end"});
  CHECK(app::differing_keys(a, b, {"time.end"}) ==
        std::vector<std::string>{"phenomena.0.x", "phenomena.0.y"});
  CHECK(app::differing_keys(a, a).empty());
}
