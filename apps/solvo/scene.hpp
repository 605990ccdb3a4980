#pragma once
// Scenes: YAML files that name the backend, time range, output and the plugins of a run.
// load_scene() checks the whole file before anything runs and reports every problem at
// once as "scene.yaml:LINE:COL: message" (an InputError); nothing is written on failure.
// See docs/scenes.md for the format.
#include <memory>
#include <string>
#include <vector>

#include "solvo/plugin.hpp"
#include "solvo/simulation.hpp"

namespace solvo::app {

struct PluginInstance {
  std::string name;      ///< registered plugin name
  std::string section;   ///< scene section it came from ("phenomena", "writers", ...)
  std::string location;  ///< "scene.yaml:LINE:COL" of its block
  std::unique_ptr<Plugin> plugin;
};

struct CheckpointSettings {
  double interval = 0;  ///< s of simulated time; 0: no checkpoints
  int keep = 2;         ///< newest checkpoints kept; 0: all
};

struct Scene {
  std::string path;      ///< the scene file as given
  std::string text;      ///< its contents, kept as provenance in the output
  std::string resolved;  ///< the YAML after --set overrides, for comparing restarts
  std::string backend = "openmp";
  int threads = 0;
  TimeSettings time;
  CheckpointSettings checkpoint;
  std::string output_folder;            ///< absolute or relative to the working directory
  std::vector<PluginInstance> plugins;  ///< in run order: fluid, boundary, phenomena, writers
};

/// Loads and checks `path`. `overrides` are "dotted.key=value" strings from --set, applied
/// before checking; `libraries` are extra plugin libraries (from --plugin) loaded first.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {},
                 const std::vector<std::string>& libraries = {});

/// The scene file's YAML with `overrides` applied, as YAML text (a sweep member's resolved
/// scene); errors as load_scene's.
std::string resolved_scene_text(const std::string& path, const std::vector<std::string>& overrides);

/// The top-level keys of a scene and their meaning, for the docs.
struct SceneSection {
  std::string key;
  std::string doc;
};
const std::vector<SceneSection>& scene_sections();
/// Schemas of the `time` and `output` sections and of the scene's own scalar keys.
const Schema& time_schema();
const Schema& output_schema();
const Schema& checkpoint_schema();
const Schema& scene_schema();

}  // namespace solvo::app
