// Declared parameters: defaults, types, ranges, unknown and missing keys, all reported.
#include <catch2/catch.hpp>

#include "solvo/parameters.hpp"

using namespace solvo;

namespace {
Schema example() {
  Schema s;
  s.real("density", 1000.0, "kg/m^3", "rest density").positive();
  s.real("restitution", 1.0, "1", "wall restitution").range(0, 1);
  s.integer("layers", 3, "number of layers").at_least(1);
  s.vec3("gravity", std::array<double, 3>{0, -9.81, 0}, "m/s^2", "gravity");
  s.boolean("spin", false, "spin the body");
  s.choice("kernel", {"poly6", "cubic_spline"}, "poly6", "smoothing kernel");
  s.real("spacing", std::nullopt, "m", "particle spacing").positive();
  return s;
}
}  // namespace

TEST_CASE("defaults fill keys the source does not give", "[parameters]") {
  Diagnostics errors;
  const auto p =
      Parameters::bind("plugin 'x'", example(), MapSource({{"spacing", "0.01"}}), errors);
  REQUIRE(errors.empty());
  REQUIRE(p.real("density") == 1000.0);
  REQUIRE(p.integer("layers") == 3);
  REQUIRE(p.vec3("gravity").y == Approx(-9.81));
  REQUIRE_FALSE(p.boolean("spin"));
  REQUIRE(p.string("kernel") == "poly6");
  REQUIRE(p.real("spacing") == 0.01);
  REQUIRE(p.location("density") == "default");
}

TEST_CASE("every problem is reported at once, with its location", "[parameters]") {
  Diagnostics errors;
  MapSource source({{"densty", "1000"},
                    {"restitution", "1.5"},
                    {"layers", "2.5"},
                    {"gravity", "[0, -9.81]"},
                    {"spin", "yes"},
                    {"kernel", "poly7"}},
                   "scene.yaml:4:3");
  Parameters::bind("plugin 'x'", example(), source, errors);
  const std::string text = errors.str();
  INFO(text);
  REQUIRE(errors.items().size() == 7);
  REQUIRE_THAT(text, Catch::Contains("unknown key 'densty' (did you mean 'density'?)"));
  REQUIRE_THAT(text, Catch::Contains("value 1.5 of 'restitution' is out of range [0, 1]"));
  REQUIRE_THAT(text, Catch::Contains("'layers' expects an integer, got '2.5'"));
  REQUIRE_THAT(text, Catch::Contains("'gravity' expects a list of 3 reals"));
  REQUIRE_THAT(text, Catch::Contains("'spin' expects a bool (true or false), got 'yes'"));
  REQUIRE_THAT(text, Catch::Contains("got 'poly7' (did you mean 'poly6'?)"));
  REQUIRE_THAT(text, Catch::Contains("scene.yaml:4:3: plugin 'x': missing required key 'spacing'"));
  REQUIRE_THAT(text, Catch::Contains("scene.yaml:4:3: restitution: plugin 'x'"));
  REQUIRE_THROWS_AS(errors.throw_if_any(), InputError);
}

TEST_CASE("strict numbers: no trailing text, no NaN, no overflow", "[parameters]") {
  for (const char* bad : {"1.0x", "nan", "inf", "1e999", "", "0"}) {
    Diagnostics errors;
    Parameters::bind("p", example(), MapSource({{"spacing", bad}}), errors);
    INFO(bad);
    REQUIRE(errors.items().size() == 1);  // "0" fails positive(), the others fail parsing
  }
}

TEST_CASE("NaN and infinity are rejected as such, in reals and vec3 components", "[parameters]") {
  // strtod's spellings, YAML's (.inf, .nan) and overflow past the largest double.
  for (const char* bad : {"nan", "NaN", "-nan", ".nan", ".NaN", "inf", "-inf", "+Infinity", ".inf",
                          "-.inf", ".INF", "1e400", "-1e400"}) {
    INFO(bad);
    Diagnostics errors;
    Parameters::bind("p", example(), MapSource({{"spacing", bad}}, "scene.yaml:3:5"), errors);
    REQUIRE(errors.items().size() == 1);
    REQUIRE_THAT(errors.str(), Catch::Contains("scene.yaml:3:5: spacing: p: 'spacing' must be a "
                                               "finite real, got '" +
                                               std::string(bad) + "' (NaN or infinity)"));
    Diagnostics vec_errors;
    Parameters::bind("p", example(),
                     MapSource({{"spacing", "1"}, {"gravity", "[0, " + std::string(bad) + ", 0]"}},
                               "scene.yaml:4:5"),
                     vec_errors);
    REQUIRE(vec_errors.items().size() == 1);
    REQUIRE_THAT(vec_errors.str(),
                 Catch::Contains("'gravity' must be a finite real, got '" + std::string(bad) +
                                 "' (NaN or infinity) at "
                                 "position 1"));
  }
  // Not finite-looking: these stay plain type errors, and a tiny number is not an overflow.
  for (const char* bad : {"nano", "information", "1e400x"}) {
    INFO(bad);
    Diagnostics errors;
    Parameters::bind("p", example(), MapSource({{"spacing", bad}}), errors);
    REQUIRE_THAT(errors.str(), Catch::Contains("'spacing' expects a real, got"));
  }
}

TEST_CASE("a schema rejects a key declared twice", "[parameters]") {
  Schema s;
  s.real("a", 1.0, "m", "a");
  REQUIRE_THROWS_WITH(s.real("a", 2.0, "m", "again"), Catch::Contains("declared twice"));
}

TEST_CASE("nearest suggests close keys only", "[parameters]") {
  REQUIRE(nearest("restitutoin", {"restitution", "gravity"}) == "restitution");
  REQUIRE(nearest("zzzzzz", {"restitution", "gravity"}).empty());
}

TEST_CASE("errors are reported in file order", "[parameters]") {
  Diagnostics d;
  d.error("scene.yaml:12:5", "third");
  d.error("scene.yaml:3:1", "first");
  d.error("scene.yaml:3:7", "second");
  try {
    d.throw_if_any();
    FAIL("no exception");
  } catch (const InputError& e) {
    REQUIRE(e.items().size() == 3);
    REQUIRE(e.items()[0].message == "first");
    REQUIRE(e.items()[1].message == "second");
    REQUIRE(e.items()[2].message == "third");
  }
}

namespace {
/// A source whose one key is a block, read as the number of characters of its text (a
/// stand-in for the scene's shape reader, which lives above the core).
class BlockSource final : public ParameterSource {
 public:
  explicit BlockSource(std::string text) {
    value_.location = "scene.yaml:3:5";
    value_.read_block = [text](ParamType type, Diagnostics& errors) -> std::any {
      if (text.empty()) {
        errors.error("scene.yaml:3:7", "an empty shape");
        return {};
      }
      return type == ParamType::shape ? std::any(text.size()) : std::any();
    };
  }
  std::vector<std::string> keys() const override { return {"region"}; }
  const SourceValue* find(const std::string& key) const override {
    return key == "region" ? &value_ : nullptr;
  }
  std::string location() const override { return "scene.yaml:2:3"; }

 private:
  SourceValue value_;
};
}  // namespace

TEST_CASE("shape keys are blocks that the source's reader turns into a value", "[parameters]") {
  Schema s;
  s.shape("region", false, "where the force acts");
  Diagnostics errors;
  SECTION("read by the source's reader") {
    const auto p = Parameters::bind("plugin 'x'", s, BlockSource("box"), errors);
    REQUIRE(errors.empty());
    REQUIRE(std::any_cast<std::size_t>(p.object("region")) == 3);
  }
  SECTION("an optional shape left out is empty") {
    const auto p = Parameters::bind("plugin 'x'", s, MapSource({}), errors);
    REQUIRE(errors.empty());
    REQUIRE_FALSE(p.object("region").has_value());
  }
  SECTION("a scalar where a block is expected, and the reader's own errors") {
    Parameters::bind("plugin 'x'", s, MapSource({{"region", "3"}}), errors);
    REQUIRE(errors.items().size() == 1);
    REQUIRE(errors.items()[0].message.find("'region' expects a shape block") != std::string::npos);
    Diagnostics more;
    Parameters::bind("plugin 'x'", s, BlockSource(""), more);
    REQUIRE(more.items().size() == 1);
    REQUIRE(more.items()[0].message == "an empty shape");
  }
  SECTION("a required shape left out") {
    Schema r;
    r.shape("heater", true, "the heated pan");
    Parameters::bind("plugin 'x'", r, MapSource({}), errors);
    REQUIRE(errors.items().size() == 1);
    REQUIRE(errors.items()[0].message.find("missing required key 'heater'") != std::string::npos);
  }
}

TEST_CASE("intervals, pairs, optional paths and whole-block checks", "[parameters]") {
  Schema s;
  s.interval("band", "m", "a band").at_least(0);
  s.vec2("size", std::array<double, 2>{1, 2}, "m", "a footprint").positive();
  s.path("file", "", "an optional file");
  s.real("a", 0.0, "1", "one of two");
  s.real("b", 0.0, "1", "the other");
  s.check([](const Parameters& p, Diagnostics& errors) {
    if (p.given("a") == p.given("b")) errors.error(p.where(), "give a or b");
  });
  Diagnostics errors;
  auto p = Parameters::bind("x", s, MapSource({{"a", "1"}}, "here"), errors);
  REQUIRE(errors.empty());
  CHECK_FALSE(p.interval("band"));
  CHECK(p.vec2("size") == std::array<double, 2>{1, 2});
  CHECK(p.string("file").empty());
  p.resolve_paths(s, "/somewhere", errors);  // an optional path left out stays empty
  CHECK(errors.empty());
  CHECK(p.string("file").empty());
  p = Parameters::bind("x", s, MapSource({{"band", "[0.5, 1.5]"}, {"size", "[3, 4]"}, {"b", "2"}}),
                       errors);
  REQUIRE(errors.empty());
  CHECK(*p.interval("band") == std::array<double, 2>{0.5, 1.5});
  CHECK(p.vec2("size") == std::array<double, 2>{3, 4});
  // lo >= hi, a bound on either end, a pair of the wrong length; the check runs only on a
  // block that bound cleanly.
  Parameters::bind("x", s, MapSource({{"band", "[2, 1]"}, {"size", "[1, -1]"}}, "f"), errors);
  CHECK_THAT(errors.str(),
             Catch::Contains("band: x: 'band' is an interval [lo, hi] with lo < hi, got [2, 1]") &&
                 Catch::Contains("size: x: value -1 of 'size' is out of range (0, inf)") &&
                 !Catch::Contains("give a or b"));
  Diagnostics more;
  Parameters::bind("x", s, MapSource({{"band", "[-1, 1]"}, {"size", "[1]"}}, "f"), more);
  CHECK_THAT(more.str(), Catch::Contains("value -1 of 'band' is out of range [0, inf)") &&
                             Catch::Contains("'size' expects a list of 2 reals"));
  Diagnostics both;
  Parameters::bind("x", s, MapSource({{"a", "1"}, {"b", "1"}}, "block"), both);
  CHECK(both.str() == "block: give a or b");
}
