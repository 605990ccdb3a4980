// solvo sweep's pieces: the measures read from a dissolution log (T_p, the remaining fraction
// between logged times) and the expansion of a study's axes into members.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "solvo/builtin_plugins.hpp"
#include "sweep_member.hpp"
#include "sweep_results.hpp"
#include "sweep_study.hpp"

using namespace solvo;
using namespace solvo::app;
namespace fs = std::filesystem;

namespace {
std::string write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path.string();
}
fs::path scratch() {
  return fs::temp_directory_path() / ("solvo-test-sweep-" + std::to_string(::getpid()));
}
}  // namespace

TEST_CASE("the dissolution time and remaining fraction come from the log of all solids") {
  // Two solids of 100 and 300 particles: the fraction is of the 400 together.
  const auto path = write(scratch() / "dissolution.csv",
                          "time_s,a_particles,a_fraction,b_particles,b_fraction\n"
                          "0,100,1,300,1\n"
                          "0.5,50,0.5,150,0.5\n"
                          "1,10,0.1,0,0\n"
                          "1.5,3,0.03,0,0\n");
  const RemainingSolid r = read_dissolution_log(path);
  REQUIRE(r.time.size() == 4);
  CHECK(r.fraction[1] == Approx(0.5));
  CHECK(r.fraction[2] == Approx(10.0 / 400));
  CHECK(dissolution_time(r, 0.01) == 1.5);  // 3 / 400 = 0.0075: the first row at or below
  CHECK(dissolution_time(r, 0.03) == 1.0);
  CHECK(dissolution_time(r, 0.001) < 0);  // not reached
  CHECK(remaining_at(r, 0.25) == Approx(0.75));
  CHECK(remaining_at(r, 1.0) == Approx(0.025));
  CHECK(remaining_at(r, 2.0) < 0);  // beyond the log
  const auto bad = write(scratch() / "bad.csv", "time_s,a_particles\n0,10\n0.5,x\n");
  CHECK_THROWS_WITH(read_dissolution_log(bad), Catch::Contains("bad.csv:3"));
}

TEST_CASE("axes expand into members: products, linked axes, log ranges, folder names") {
  register_builtin_plugins();
  const Study four = read_study(SOLVO_STUDIES_DIR "/four.yaml");
  REQUIRE(four.members.size() == 4);
  CHECK(four.members[1].folder == "e0.5_t0.2");
  CHECK(four.members[1].sets == std::vector<std::string>{"phenomena.0.restitution=0.5",
                                                         "time.end=0.2",
                                                         "time.output_interval=0.1"});
  const auto path = write(scratch() / "log.yaml",
                          "scene: " SOLVO_STUDIES_DIR
                          "/block.yaml\n"
                          "axes:\n"
                          "  - {key: phenomena.0.restitution, from: 0.1, to: 1, count: 3, "
                          "scale: log}\n"
                          "  - {key: time.end, values: [0.1, 0.2]}\n");
  const Study log = read_study(path);
  REQUIRE(log.members.size() == 6);
  CHECK(log.members[0].parameters[0].second == "0.1");
  CHECK(std::stod(log.members[2].parameters[0].second) == Approx(std::sqrt(0.1)));
  CHECK(log.members[5].parameters[0].second == "1");
  CHECK(log.members[5].folder == "5");
  CHECK(log.members[1].parameters[1].second == "0.2");  // the last axis varies fastest
  fs::remove_all(scratch());
}

TEST_CASE("CSV cells with commas or quotes are quoted") {
  CHECK(csv_cell("0.5") == "0.5");
  CHECK(csv_cell("{type: box, size: 1}") == "\"{type: box, size: 1}\"");
  CHECK(csv_cell("a \"b\"") == "\"a \"\"b\"\"\"");
}
