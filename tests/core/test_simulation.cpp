// The simulation loop: stage order, time-step limits, output times, collapse detection.
#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>

#include "backend_fixture.hpp"
#include "solvo/simulation.hpp"

using namespace solvo;

namespace {
struct Recorder final : Plugin {
  std::vector<std::string>* log;
  double limit;
  explicit Recorder(std::vector<std::string>* l, double dt_limit) : log(l), limit(dt_limit) {}
  void setup(Simulation& sim) override {
    for (Stage s : {Stage::output, Stage::phenomena, Stage::integrate, Stage::forces,
                    Stage::density, Stage::neighbours})
      sim.schedule(s, "recorder", [this, s](Simulation&) { log->push_back(to_string(s)); });
    sim.limit_time_step("recorder", [this](const Simulation&) { return limit; });
  }
};
}  // namespace

TEST_CASE("stages run in pipeline order; output at 0, each interval and the end", "[simulation]") {
  TimeSettings t;
  t.end_time = 0.25;
  t.dt_max = 0.03;
  t.output_interval = 0.1;
  Simulation sim(test::backend(), t);
  std::vector<std::string> log;
  sim.add_plugin("recorder", std::make_unique<Recorder>(&log, 1.0));
  std::vector<double> output_times;
  sim.schedule(Stage::output, "probe", [&](Simulation& s) { output_times.push_back(s.time()); });
  sim.run();
  REQUIRE(log[0] == "output");
  REQUIRE(std::vector<std::string>(log.begin() + 1, log.begin() + 6) ==
          std::vector<std::string>{"neighbours", "density", "forces", "integrate", "phenomena"});
  REQUIRE(output_times.size() == 4);
  REQUIRE(output_times[1] == Approx(0.1).margin(1e-12));
  REQUIRE(output_times[2] == Approx(0.2).margin(1e-12));
  REQUIRE(output_times[3] == Approx(0.25).margin(1e-12));
  REQUIRE(sim.time() == Approx(0.25).margin(1e-12));
  // Steps of 0.03 cut to land on 0.1 and 0.2: 4 + 4 + 2 steps.
  REQUIRE(sim.step() == 10);
}

TEST_CASE("a plugin's time-step limit bounds dt; a collapse stops the run", "[simulation]") {
  TimeSettings t;
  t.end_time = 1;
  t.dt_max = 0.1;
  t.dt_min = 1e-6;
  std::vector<std::string> log;
  Simulation sim(test::backend(), t);
  sim.add_plugin("recorder", std::make_unique<Recorder>(&log, 0.01));
  sim.advance();
  REQUIRE(sim.dt() == Approx(0.01));
  Simulation collapsing(test::backend(), t);
  collapsing.add_plugin("recorder", std::make_unique<Recorder>(&log, 1e-8));
  REQUIRE_THROWS_AS(collapsing.advance(), DivergenceError);
  REQUIRE_THROWS_WITH(collapsing.advance(), Catch::Contains("limited by 'recorder'"));
}

TEST_CASE("impossible time settings are rejected by name", "[simulation]") {
  TimeSettings t;
  t.dt_max = -1;
  REQUIRE_THROWS_WITH(Simulation(test::backend(), t), Catch::Contains("'dt_max'"));
  t = TimeSettings{};
  t.dt_min = 1;
  REQUIRE_THROWS_WITH(Simulation(test::backend(), t), Catch::Contains("'dt_min'"));
}

namespace {
/// Two particles in a box with neighbour search; at step `poison_at` its integrate work
/// makes particle 1's position NaN.
struct Poisoner final : Plugin {
  std::int64_t poison_at;
  std::vector<double>* outputs;
  Poisoner(std::int64_t at, std::vector<double>* o) : poison_at(at), outputs(o) {}
  void setup(Simulation& sim) override {
    sim.particles().append(2);
    sim.particles().upload("position", std::vector<Vec3>{{0.1f, 0.1f, 0.1f}, {0.2f, 0.2f, 0.2f}});
    sim.set_domain({0, 0, 0}, {1, 1, 1}, "poisoner");
    sim.request_neighbours(Real(0.1));
    sim.schedule(Stage::integrate, "poison", [this](Simulation& s) {
      if (s.step() != poison_at) return;
      auto x = s.particles().download<Vec3>("position");
      x[1].y = std::numeric_limits<Real>::quiet_NaN();
      s.particles().upload("position", x);
    });
    sim.schedule(Stage::output, "probe", [this](Simulation& s) { outputs->push_back(s.time()); });
  }
};
}  // namespace

TEST_CASE("a non-finite position stops the run before the next output", "[simulation]") {
  // Every output is preceded by a finiteness check of positions and velocities; between
  // outputs the grid reads its count of non-finite positions back one build late (no wait
  // per step), the bad particle sorted past every cell meanwhile.
  for (bool every_step : {true, false}) {
    INFO("output every step: " << every_step);
    TimeSettings t;
    t.end_time = 1;
    t.dt_max = 0.01;
    t.output_interval = every_step ? 0.01 : 0.5;
    Simulation sim(test::backend(), t);
    std::vector<double> outputs;
    sim.add_plugin("poisoner", std::make_unique<Poisoner>(3, &outputs));
    sim.set_profiling(true);
    bool stopped = false;
    try {
      for (int k = 0; k < 10; ++k) sim.advance();
    } catch (const DivergenceError& e) {
      stopped = true;
      CHECK_THAT(e.what(), Catch::Contains("non-finite position") && Catch::Contains("(id 1)"));
    }
    REQUIRE(stopped);
    // Poisoned in the fourth step: with an output after it, stopped there (outputs at 0 and
    // after steps 1-3); otherwise at the grid build two steps on (only the initial output).
    CHECK(sim.step() == (every_step ? 4 : 5));
    CHECK(outputs.size() == (every_step ? 4u : 1u));
    // --profile's table: each work, "stage/who", once per step it ran.
    const auto& p = sim.profile();
    const auto grid = std::find_if(p.begin(), p.end(),
                                   [](auto& w) { return w.what == "neighbours/neighbour grid"; });
    REQUIRE(grid != p.end());
    CHECK(grid->calls >= 4);
  }
}

namespace {
struct Term {
  static constexpr const char* extension_name = "a test pass's terms";
  int value = 0;
};
/// Offers Term with room for `room` subscribers, or subscribes with `value` (offer false).
struct PassPlugin final : Plugin {
  bool offer;
  int value;
  PassPlugin(bool o, int v) : offer(o), value(v) {}
  void setup(Simulation& sim) override {
    if (offer)
      sim.offer_extension<Term>("owner", value);
    else
      sim.extend("subscriber " + std::to_string(value), Term{value});
  }
};
}  // namespace

TEST_CASE("extension points: every request has an offer, none replaces another", "[simulation]") {
  TimeSettings t;
  SECTION("two subscribers of a pass that serves two: both requests, in order") {
    Simulation sim(test::backend(), t);
    sim.add_plugin("owner", std::make_unique<PassPlugin>(true, 2));
    sim.add_plugin("a", std::make_unique<PassPlugin>(false, 7));
    sim.add_plugin("b", std::make_unique<PassPlugin>(false, 9));
    sim.prepare();
    const auto requests = sim.extensions<Term>();
    REQUIRE(requests.size() == 2);
    REQUIRE(requests[0]->value == 7);
    REQUIRE(requests[1]->value == 9);
    REQUIRE(sim.explain().find("owner offers a test pass's terms: used by subscriber 7, "
                               "subscriber 9") != std::string::npos);
  }
  SECTION("more subscribers than the pass serves: an error naming them") {
    Simulation sim(test::backend(), t);
    sim.add_plugin("owner", std::make_unique<PassPlugin>(true, 1));
    sim.add_plugin("a", std::make_unique<PassPlugin>(false, 7));
    sim.add_plugin("b", std::make_unique<PassPlugin>(false, 9));
    REQUIRE_THROWS_WITH(sim.prepare(), Catch::Contains("2 plugins (subscriber 7, subscriber 9)") &&
                                           Catch::Contains("which serves 1"));
  }
  SECTION("a request nobody offers: an error") {
    Simulation sim(test::backend(), t);
    sim.add_plugin("a", std::make_unique<PassPlugin>(false, 7));
    REQUIRE_THROWS_WITH(sim.prepare(), Catch::Contains("no plugin of this scene offers"));
  }
}

namespace {
/// Appends one particle every step from a resize work; a neighbours work then checks that
/// the grid it sees holds every particle (the last cell's end is the particle count).
struct Grower final : Plugin {
  std::vector<std::string>* log;
  explicit Grower(std::vector<std::string>* l) : log(l) {}
  void setup(Simulation& sim) override {
    sim.set_domain({0, 0, 0}, {1, 1, 1}, "grower");
    sim.request_neighbours(Real(0.25));
    sim.schedule(Stage::neighbours, "probe", [this](Simulation& s) {
      const GridView g = s.grid().view();
      Index sorted = 0;
      s.backend().copy_to_host(&sorted, g.cell_start + std::size_t(g.nx) * g.ny * g.nz,
                               sizeof(Index));
      log->push_back("probe " + std::to_string(sorted) + " of " +
                     std::to_string(s.particles().size()));
    });
    sim.schedule_resize("grower", [this](Simulation& s) {
      ParticleSet& ps = s.particles();
      const Index first = ps.append(1);
      const Real c = Real(0.1 + 0.05 * double(first % 10));
      ps.upload("position", std::vector<Vec3>{{c, c, c}}, first);
      log->push_back("grow");
    });
  }
};
}  // namespace

TEST_CASE("resize work runs before the grid build, which sees every particle", "[simulation]") {
  TimeSettings t;
  t.end_time = 1;
  t.dt_max = 0.1;
  Simulation sim(test::backend(), t);
  std::vector<std::string> log;
  sim.add_plugin("grower", std::make_unique<Grower>(&log));
  sim.prepare();
  const std::string pipeline = sim.explain();
  REQUIRE(pipeline.find("grower") < pipeline.find("neighbour grid"));
  REQUIRE(pipeline.find("neighbour grid") < pipeline.find("probe"));
  sim.initialise();
  sim.advance();
  sim.advance();
  REQUIRE(log == std::vector<std::string>{"grow", "probe 1 of 1", "grow", "probe 2 of 2", "grow",
                                          "probe 3 of 3"});
  REQUIRE(sim.particles().size() == 3);
}

namespace {
/// Counts its steps and reports them as a measure.
struct Counter final : Plugin {
  int steps = 0;
  void setup(Simulation& sim) override {
    sim.schedule(Stage::phenomena, "counter", [this](Simulation&) { ++steps; });
  }
  void measure(const Simulation& sim, std::map<std::string, double>& out) const override {
    out["steps"] = steps;
    out["time"] = sim.time();
  }
};
}  // namespace

TEST_CASE("plugins' measures are named after the plugin", "[simulation]") {
  TimeSettings t;
  t.end_time = 0.05;
  t.dt_max = 0.01;
  Simulation sim(test::backend(), t);
  sim.add_plugin("first", std::make_unique<Counter>());
  sim.add_plugin("second", std::make_unique<Counter>());
  sim.run();
  const auto m = sim.measures();
  REQUIRE(m.size() == 4);
  REQUIRE(m.at("first.steps") == 5);
  REQUIRE(m.at("second.steps") == 5);
  REQUIRE(m.at("first.time") == Approx(0.05));
}
