// The plugin registry: built-ins present, clear errors for unknown names and conflicts.
#include <catch2/catch.hpp>

#include "solvo/builtin_plugins.hpp"
#include "solvo/registry.hpp"

using namespace solvo;

namespace {
struct Dummy final : Plugin {
  static constexpr const char* doc = "test";
  static void declare(Schema&) {}
  explicit Dummy(const Parameters&) {}
  void setup(Simulation&) override {}
};
struct Other final : Plugin {
  static constexpr const char* doc = "test";
  static void declare(Schema&) {}
  explicit Other(const Parameters&) {}
  void setup(Simulation&) override {}
};
}  // namespace

TEST_CASE("built-in plugins are registered by name", "[registry]") {
  register_builtin_plugins();
  const PluginInfo& info = Registry::instance().get(PluginKind::phenomenon, "gravity_box");
  REQUIRE(info.origin == "built-in");
  REQUIRE(info.schema.find("restitution"));
}

TEST_CASE("unknown plugin names list the registered ones", "[registry]") {
  register_builtin_plugins();
  REQUIRE_THROWS_WITH(
      Registry::instance().get(PluginKind::phenomenon, "gravity_bx"),
      Catch::Contains("unknown phenomenon plugin 'gravity_bx'") &&
          Catch::Contains("did you mean 'gravity_box'?") &&
          Catch::Contains("registered phenomenon plugins: akinci2013, bubbles, dissolution, forcing, gravity_box, melting"));
  REQUIRE_THROWS_WITH(Registry::instance().get(PluginKind::writer, "gravity_box"),
                      Catch::Contains("is a phenomenon plugin"));
}

TEST_CASE("registering is idempotent per type; a taken name is an error", "[registry]") {
  Registry& r = Registry::instance();
  r.add(make_plugin_info<Dummy>(PluginKind::writer, "dummy_writer"));
  REQUIRE_NOTHROW(r.add(make_plugin_info<Dummy>(PluginKind::writer, "dummy_writer")));
  REQUIRE_THROWS_WITH(r.add(make_plugin_info<Other>(PluginKind::writer, "dummy_writer")),
                      Catch::Contains("'dummy_writer' is taken"));
}

TEST_CASE("loading a missing plugin library names the file", "[registry]") {
  REQUIRE_THROWS_WITH(
      load_plugin_library("/nonexistent/libnothing.so"),
      Catch::Contains("/nonexistent/libnothing.so") && Catch::Contains("no such file"));
}
