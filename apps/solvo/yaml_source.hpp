#pragma once
// A YAML mapping as a ParameterSource: scalars and lists of scalars become SourceValues
// located as "file:line:col". Command-line overrides (--set) are applied to the tree
// before it is read and keep "--set key" as their location.
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>

#include "shape_yaml.hpp"
#include "solvo/parameters.hpp"

namespace solvo::app {

/// "file:line:col" of a node (yaml-cpp counts from 0; editors from 1).
std::string where(const std::string& file, const YAML::Node& node);

/// Every later walk of a YAML tree assumes it is a tree of modest size: an alias inside the
/// node it names (`&a [*a]`) makes a cycle, nested aliases can expand a small text into
/// billions of nodes, and yaml-cpp builds nesting thousands of levels deep. Reports the first
/// such node (file:line:col) and returns false.
bool check_tree(const YAML::Node& root, const std::string& file, Diagnostics& errors);

class YamlSource final : public ParameterSource {
 public:
  /// `block` is a mapping; `path` its dotted path in the scene ("phenomena.0"), used to
  /// find --set locations; keys in `skip` (such as "plugin") are not parameters. With
  /// `shapes`, keys declared as shapes (ParamType::shape) are read by read_shape() in that
  /// context; without, a shape key is an error.
  YamlSource(const YAML::Node& block, const std::string& file, const std::string& path,
             const std::map<std::string, std::string>& overridden, std::set<std::string> skip,
             const ShapeContext* shapes = nullptr);
  std::vector<std::string> keys() const override { return keys_; }
  const SourceValue* find(const std::string& key) const override;
  std::string location() const override { return location_; }

 private:
  std::vector<std::string> keys_;
  std::map<std::string, SourceValue> values_;
  std::string location_;
};

}  // namespace solvo::app
