#include "yaml_source.hpp"

#include <spdlog/spdlog.h>

#include <functional>
#include <vector>

namespace solvo::app {

std::string where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

bool check_tree(const YAML::Node& root, const std::string& file, Diagnostics& errors) {
  // Scenes nest a few levels (sections, plugins, shapes, a few CSG levels) and hold a few
  // thousand nodes; these bounds are far beyond that and keep every walk short.
  constexpr std::size_t max_depth = 100, max_nodes = 1000000;
  std::vector<YAML::Node> ancestors;
  std::size_t nodes = 0;
  std::string problem;
  YAML::Node at;
  const std::function<bool(const YAML::Node&)> walk = [&](const YAML::Node& node) {
    for (const auto& a : ancestors)
      if (a.is(node)) {
        problem = "an alias refers to a node that contains it";
        at = node;
        return false;
      }
    if (++nodes > max_nodes || ancestors.size() >= max_depth) {
      problem =
          nodes > max_nodes
              ? "the YAML expands to more than " + std::to_string(max_nodes) + " nodes (aliases?)"
              : "the YAML nests deeper than " + std::to_string(max_depth) + " levels";
      at = node;
      return false;
    }
    if (!node.IsMap() && !node.IsSequence()) return true;
    ancestors.push_back(node);
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (node.IsMap() ? !walk(it->first) || !walk(it->second) : !walk(*it)) return false;
    }
    ancestors.pop_back();
    return true;
  };
  if (walk(root)) return true;
  errors.error(where(file, at), problem);
  return false;
}

namespace {
/// Where a key given or replaced by --set comes from: the override of the key itself or of
/// the longest enclosing one (--set writers=[...] gives writers.0.fields), with the key.
/// Empty when no override covers it (the node's marks then point into the scene file;
/// marks of an override's value would point nowhere).
std::string override_location(const std::map<std::string, std::string>& overridden,
                              const std::string& full) {
  for (std::string p = full;;) {
    if (auto o = overridden.find(p); o != overridden.end())
      return p == full ? o->second : o->second + " (" + full + ")";
    const auto dot = p.rfind('.');
    if (dot == std::string::npos) return {};
    p.resize(dot);
  }
}
}  // namespace

YamlSource::YamlSource(const YAML::Node& block, const std::string& file, const std::string& path,
                       const std::map<std::string, std::string>& overridden,
                       std::set<std::string> skip, const ShapeContext* shapes)
    : location_(where(file, block)) {
  if (!path.empty())
    if (std::string o = override_location(overridden, path); !o.empty()) location_ = o;
  for (auto it = block.begin(); it != block.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (skip.count(key)) continue;
    const YAML::Node value = it->second;  // a copy: the iterator yields a temporary pair
    SourceValue v;
    const std::string full = path.empty() ? key : path + "." + key;
    const std::string o = override_location(overridden, full);
    v.location = !o.empty() ? o : where(file, it->first);
    if (value.IsSequence()) {
      v.is_list = true;
      for (const auto& item : value)
        v.items.push_back(item.IsScalar()
                              ? item.Scalar()
                              : "<" + std::string(item.IsMap() ? "mapping" : "list") + ">");
    } else if (value.IsScalar()) {
      v.items.push_back(value.Scalar());
    } else if (value.IsNull()) {
      v.items.push_back("");
    }  // a mapping: no items, so every type check fails with a clear message
    if (shapes)
      v.read_block = [value, full, context = *shapes](ParamType type,
                                                      Diagnostics& errors) -> std::any {
        if (type != ParamType::shape) return {};
        std::vector<std::string> notes;
        geometry::ShapePtr shape = read_shape(value, full, context, errors, notes);
        for (const auto& n : notes) spdlog::warn("{}", n);
        return shape;
      };
    if (shapes)  // a list of blocks: each item bound on its own, shapes and nested lists too
      v.read_blocks = [value, full, context = *shapes](const Schema& items,
                                                       const std::string& owner,
                                                       Diagnostics& errors) -> std::any {
        static const std::map<std::string, std::string> none;
        const auto& replaced = context.overridden ? *context.overridden : none;
        std::vector<Parameters> out;
        for (std::size_t i = 0; i < value.size(); ++i) {
          const YAML::Node item = value[i];
          const std::string name = owner + "." + std::to_string(i);
          if (!item.IsMap()) {
            const std::string at = override_location(replaced, full + "." + std::to_string(i));
            errors.error(!at.empty() ? at : where(context.file, item),
                         name + ": an item of '" + owner + "' is a mapping {key: value, ...}");
            continue;
          }
          Parameters p =
              Parameters::bind(name, items,
                               YamlSource(item, context.file, full + "." + std::to_string(i),
                                          replaced, {}, &context),
                               errors);
          p.resolve_paths(items, context.base_dir, errors);
          out.push_back(std::move(p));
        }
        return out;
      };
    keys_.push_back(key);
    values_[key] = std::move(v);
  }
}

const SourceValue* YamlSource::find(const std::string& key) const {
  auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

}  // namespace solvo::app
