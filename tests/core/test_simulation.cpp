// The simulation loop: stage order, time-step limits, output times, collapse detection.
#include <catch2/catch.hpp>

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
