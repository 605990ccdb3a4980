#pragma once
// A plugin is physics or I/O: it reads its parameters in its constructor, and in setup()
// adds the columns it needs and schedules its work into the simulation's stages.
//
// To write one: a class deriving from Plugin with
//   static constexpr const char* doc = "one line";
//   static void declare(Schema&);          // every key it reads
//   explicit MyPlugin(const Parameters&);  // reads them; throws solvo::Error if they conflict
//   void setup(Simulation&) override;
// and one line at file scope: SOLVO_REGISTER_PLUGIN(phenomenon, my_plugin, MyPlugin)
// Optionally, material data that each solid of the scene may set for this plugin:
//   static void declare_solid(Schema&);    // keys of a `solids:` entry, read through
//                                          // geometry::SolidInfo::material_of("my_plugin")
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "solvo/parameters.hpp"

namespace solvo {

class Simulation;

enum class PluginKind { fluid, boundary, phenomenon, rigid, sampler, writer };
const char* to_string(PluginKind kind);
/// All kinds, in the order `solvo list` shows them.
const std::vector<PluginKind>& plugin_kinds();

class Plugin {
 public:
  virtual ~Plugin() = default;
  /// Called once, in scene order, before the first step.
  virtual void setup(Simulation& simulation) = 0;
  /// Called once after the last output (also when a run is stopped or diverges): close
  /// files, print summaries.
  virtual void finish(Simulation&) {}
};

}  // namespace solvo
