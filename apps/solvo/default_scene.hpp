#pragma once
// The built-in default scene, run by `solvo run` without a scene file: a block of
// particles thrown into a box, bouncing under gravity (plugin gravity_box).
#include <map>
#include <string>

#include "solvo/simulation.hpp"

namespace solvo::app {

struct BuiltinScene {
  TimeSettings time;
  std::string plugin;
  std::map<std::string, std::string> parameters;
};

inline BuiltinScene default_scene() {
  BuiltinScene s;
  s.time.end_time = 2.0;
  s.time.dt_max = 1e-3;
  s.time.output_interval = 0.05;
  s.plugin = "gravity_box";
  s.parameters = {{"box_min", "[0, 0, 0]"},
                  {"box_max", "[1, 1, 1]"},
                  {"block_min", "[0.1, 0.5, 0.1]"},
                  {"block_max", "[0.4, 0.9, 0.4]"},
                  {"spacing", "0.01"},
                  {"initial_velocity", "[1.5, 0, 0.7]"},
                  {"restitution", "0.8"},
                  {"gravity", "[0, -9.81, 0]"}};
  return s;
}

}  // namespace solvo::app
