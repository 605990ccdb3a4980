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
// A plugin whose run-time state is more than its particle columns (body states, counters,
// the files it has written) saves it for checkpoints with save_state and takes it back on
// a restart with restore_state (solvo/state.hpp); columns are checkpointed by the core.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "solvo/parameters.hpp"

namespace solvo {

class Simulation;
class State;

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
  /// Checkpoint: stores what restore_state needs to continue the run exactly (called
  /// between steps, after the step's output).
  virtual void save_state(const Simulation&, State&) const {}
  /// Restart: called once after setup(), with what save_state stored, in place of the
  /// initial output; the particle columns, time and step are restored already.
  virtual void restore_state(Simulation&, const State&) {}
  /// Figures of the run that a batch study records (`solvo sweep` adds a column
  /// "<plugin>.<name>" to its results), read once the run has ended: e.g. dissolution's
  /// remaining solid fraction.
  virtual void measure(const Simulation&, std::map<std::string, double>&) const {}
};

}  // namespace solvo
