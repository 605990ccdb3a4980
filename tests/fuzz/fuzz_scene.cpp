// Fuzz target: YAML text to a validated scene through load_scene, as `solvo run` and
// `solvo validate` load it. Lines "#set KEY=VALUE" of the input (YAML comments, so the
// scene text is unchanged) are also passed as --set overrides. Every input must end in a
// scene or an InputError whose items each carry a location: anything else is a finding.
#include <spdlog/spdlog.h>

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_input.hpp"
#include "scene.hpp"
#include "solvo/builtin_plugins.hpp"
#include "solvo/error.hpp"
#include "solvo/parameters.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  spdlog::set_level(spdlog::level::off);
  solvo::register_builtin_plugins();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("#set ", 0) == 0) overrides.push_back(line.substr(5));
  const std::string path = solvo::fuzz::write_input("scene.yaml", data, size);
  try {
    solvo::app::load_scene(path, overrides);
  } catch (const solvo::InputError& e) {
    for (const auto& item : e.items())
      if (item.location.empty() || item.message.empty()) throw;  // every error placed
  }
  return 0;
}
