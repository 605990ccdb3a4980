// Strata (issue 24, paper section 8.2): a solid's `layers:` set the activation energy E0 of
// the particles in their region, read through the scene loader as `solvo run` reads it and
// set by the dissolution plugin's setup. Each region kind (a shape, a height band, a depth
// band from the solid's SDF) against E0 computed here from the particles' positions, the
// later layer winning where two overlap, the solid's own E0 outside every layer, the
// specific form; bad layers as load-time errors with file:line, an empty layer as a warning.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "backend_fixture.hpp"
#include "scene.hpp"
#include "solvo/builtin_plugins.hpp"
#include "solvo/phase.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"

using namespace solvo;

namespace {

namespace fs = std::filesystem;

/// A scene with one rock (a box 4 x 6 x 4 cm centred at (5, 5, 5) cm, grid-sampled at 5 mm,
/// E0 = 1 J) under dissolution, and `layers` as the rock's layers (YAML, indented for the
/// key). Written to a temporary file, whose path is returned.
std::string write_scene(const std::string& name, const std::string& layers) {
  const fs::path dir = fs::temp_directory_path() / "solvo_test_strata";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << "time: {end: 0.001, dt_max: 1.0e-3}\n"
                         "fluid:\n"
                         "  plugin: wcsph\n"
                         "  spacing: 0.01\n"
                         "  block_min: [0.01, 0.10, 0.01]\n"
                         "  block_max: [0.09, 0.12, 0.09]\n"
                         "boundary: {plugin: akinci2012, box_min: [0, 0, 0], box_max: [0.1, "
                         "0.15, 0.1]}\n"
                         "solids:\n"
                         "  - name: rock\n"
                         "    shape: {type: box, size: [0.04, 0.06, 0.04], translate: [0.05, "
                         "0.05, 0.05]}\n"
                         "    spacing: 0.005\n"
                         "    density: 2000\n"
                         "    sampler: grid\n"
                         "    cache: false\n"
                         "    activation_energy: 1.0\n"
                      << layers
                      << "phenomena:\n"
                         "  - {plugin: dissolution, activation_energy: 5.0, log: \"\"}\n";
  return file.string();
}

struct Solid {
  std::vector<Vec3> x;
  std::vector<Real> e0, volume_mass;
  std::vector<std::string> warnings;
};

/// The rock's particles after setup: positions, E0 and volume masses.
Solid set_up(const std::string& path) {
  register_builtin_plugins();
  app::Scene scene = app::load_scene(path);
  Simulation sim(test::backend(), scene.time);
  std::vector<std::string> sunk;
  sim.set_warning_sink([&](const std::string& m) { sunk.push_back(m); });
  for (auto& p : scene.plugins) sim.add_plugin(p.name, std::move(p.plugin));
  sim.prepare();
  const ParticleSet& ps = sim.particles();
  const auto phase = ps.download<std::int32_t>("phase");
  const auto x = ps.download<Vec3>("position");
  const auto e0 = ps.download<Real>("activation_energy");
  const auto vm = ps.download(sph::columns::volume_mass);
  Solid s;
  for (std::size_t i = 0; i < phase.size(); ++i) {
    if (phase[i] != phase::solid) continue;
    s.x.push_back(x[i]);
    s.e0.push_back(e0[i]);
    s.volume_mass.push_back(vm[i]);
  }
  s.warnings = sim.warnings();
  REQUIRE(s.warnings == sunk);  // every warning went to the sink
  return s;
}

/// Depth below the rock's surface: the distance to its nearest face, inside.
double depth(const Vec3& x) {
  return std::min({0.02 - std::abs(double(x.x) - 0.05), 0.03 - std::abs(double(x.y) - 0.05),
                   0.02 - std::abs(double(x.z) - 0.05)});
}

/// The error text of loading `path`, empty if it loads.
std::string load_error(const std::string& path) {
  register_builtin_plugins();
  try {
    app::load_scene(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("strata: each particle gets exactly the E0 of its layer, the later one winning",
          "[strata]") {
  // Three region kinds; `ball` overlaps `band` and comes later, so it wins there; `skin`
  // (the outer 4 mm) comes last of all and is specific: e0 m_vs.
  const Solid s = set_up(write_scene("kinds",
                                     "    layers:\n"
                                     "      - {name: band, height: [0.04, 0.06], "
                                     "activation_energy: 0.25}\n"
                                     "      - name: ball\n"
                                     "        shape: {type: sphere, radius: 0.012, translate: "
                                     "[0.05, 0.06, 0.05]}\n"
                                     "        activation_energy: 0.5\n"
                                     "      - {name: skin, depth: [0, 0.004], "
                                     "specific_activation_energy: 3.0}\n"));
  REQUIRE(s.warnings.empty());
  std::size_t counts[5] = {};  // outside, band only, ball (not skin), skin, band under ball
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const Vec3& x = s.x[i];
    const double y = double(x.y);
    const bool band = 0.04 <= y && y <= 0.06;
    const double dx = double(x.x) - 0.05, dy = y - 0.06, dz = double(x.z) - 0.05;
    const bool ball = std::sqrt(dx * dx + dy * dy + dz * dz) <= 0.012;
    const double d = depth(x);
    const bool skin = 0 <= d && d <= 0.004;
    double expected = 1.0;  // the solid's own
    if (band) expected = 0.25;
    if (ball) expected = 0.5;
    if (skin) expected = 3.0 * double(s.volume_mass[i]);
    INFO("particle at (" << x.x << ", " << x.y << ", " << x.z << "), depth " << d);
    REQUIRE(s.e0[i] == Real(expected));
    ++counts[skin ? 3 : ball ? 2 : band ? 1 : 0];
    counts[4] += band && ball && !skin;
  }
  // Every case is met by some particles (else the test could not fail for it).
  CHECK(counts[0] > 0);
  CHECK(counts[1] > 0);
  CHECK(counts[2] > 0);
  CHECK(counts[3] > 0);
  CHECK(counts[4] > 0);
}

TEST_CASE("strata: a solid without layers keeps its E0; an empty layer is a warning", "[strata]") {
  const Solid plain = set_up(write_scene("plain", ""));
  REQUIRE(!plain.e0.empty());
  for (Real e : plain.e0) REQUIRE(e == Real(1.0));
  const Solid empty = set_up(write_scene("empty",
                                         "    layers:\n"
                                         "      - {name: sky, height: [0.5, 0.6], "
                                         "activation_energy: 0.1}\n"));
  for (Real e : empty.e0) REQUIRE(e == Real(1.0));
  REQUIRE(empty.warnings.size() == 1);
  CHECK_THAT(empty.warnings[0],
             Catch::Contains("empty.yaml:17:9") &&
                 Catch::Contains("layer 'sky' of solid 'rock' contains no particle"));
}

TEST_CASE("strata: bad layers are load-time errors with file, line and key", "[strata]") {
  struct Case {
    const char* name;
    const char* layers;
    const char* message;
  };
  const Case cases[] = {
      {"negative", "    layers:\n      - {name: a, height: [0, 1], activation_energy: -1}\n",
       "negative.yaml:17:35: layers.0: value -1 of 'activation_energy' is out of range [0, inf)"},
      {"band", "    layers:\n      - {name: a, height: [0.05, 0.05], activation_energy: 1}\n",
       "band.yaml:17:19: layers.0: 'height' is an interval [lo, hi] with lo < hi, got [0.05, "
       "0.05]"},
      {"depth_band", "    layers:\n      - {name: a, depth: [0.02, 0.01], activation_energy: 1}\n",
       "depth_band.yaml:17:19: layers.0: 'depth' is an interval [lo, hi] with lo < hi"},
      {"no_region", "    layers:\n      - {name: a, activation_energy: 1}\n",
       "no_region.yaml:17:9: layers.0: layer 'a': give exactly one region: shape, height or "
       "depth (got 0)"},
      {"two_regions",
       "    layers:\n      - {name: a, height: [0, 1], depth: [0, 1], activation_energy: 1}\n",
       "two_regions.yaml:17:9: layers.0: layer 'a': give exactly one region: shape, height or "
       "depth (got 2)"},
      {"two_energies",
       "    layers:\n      - {name: a, height: [0, 1], activation_energy: 1, "
       "specific_activation_energy: 1}\n",
       "two_energies.yaml:17:9: layers.0: layer 'a': give exactly one of activation_energy"},
      {"typo", "    layers:\n      - {name: a, hieght: [0, 1], activation_energy: 1}\n",
       "typo.yaml:17:19: layers.0: unknown key 'hieght' (did you mean 'height'?)"},
      {"bad_shape", "    layers:\n      - {name: a, shape: {type: sphre}, activation_energy: 1}\n",
       "bad_shape.yaml:17:33: unknown shape type 'sphre' (did you mean 'sphere'?)"},
      {"not_a_list", "    layers: {name: a}\n",
       "not_a_list.yaml:16:5: solid (plugin 'dissolution'): 'layers' expects a list of blocks"},
  };
  for (const Case& c : cases) {
    const std::string error = load_error(write_scene(c.name, c.layers));
    INFO(c.name << ": " << error);
    CHECK_THAT(error, Catch::Contains(c.message));
  }
}
