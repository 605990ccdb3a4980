#pragma once
// Shapes in YAML: `shape: sphere` (a type with its defaults) or a mapping
// `{type: NAME, key: value, ...}` checked against the type's declared keys; union and
// difference list their parts under `of`. Errors go to `errors` with file:line:col.
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "solvo/geometry/shape.hpp"
#include "solvo/parameters.hpp"

namespace solvo::app {

struct ShapeContext {
  std::string file;      ///< for locations
  std::string base_dir;  ///< mesh paths are relative to it
  const std::map<std::string, std::string>* overridden = nullptr;
};

/// The shape described by `node` at dotted path `path`, or nullptr after adding errors.
/// `notes` receives fixes applied to meshes (flipped normals).
geometry::ShapePtr read_shape(const YAML::Node& node, const std::string& path,
                              const ShapeContext& context, Diagnostics& errors,
                              std::vector<std::string>& notes);

}  // namespace solvo::app
