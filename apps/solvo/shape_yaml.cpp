#include "shape_yaml.hpp"

#include "solvo/geometry/shape_catalog.hpp"
#include "yaml_source.hpp"

namespace solvo::app {

namespace {

std::string type_list() {
  std::string list;
  for (const auto& t : geometry::shape_types()) list += (list.empty() ? "" : ", ") + t.name;
  return list;
}

const geometry::ShapeType* find_type(const std::string& name, const std::string& location,
                                     Diagnostics& errors) {
  if (const auto* t = geometry::find_shape_type(name)) return t;
  std::vector<std::string> names;
  for (const auto& t : geometry::shape_types()) names.push_back(t.name);
  std::string msg = "unknown shape type '" + name + "'";
  if (auto n = nearest(name, names); !n.empty()) msg += " (did you mean '" + n + "'?)";
  errors.error(location, msg + "; shapes: " + type_list());
  return nullptr;
}

}  // namespace

geometry::ShapePtr read_shape(const YAML::Node& node, const std::string& path,
                              const ShapeContext& ctx, Diagnostics& errors,
                              std::vector<std::string>& notes) {
  static const std::map<std::string, std::string> none;
  const auto& overridden = ctx.overridden ? *ctx.overridden : none;
  const std::string location = where(ctx.file, node);
  const geometry::ShapeType* type = nullptr;
  YAML::Node block(YAML::NodeType::Map);
  if (node.IsScalar()) {
    type = find_type(node.Scalar(), location, errors);
  } else if (node.IsMap()) {
    block = node;
    const YAML::Node t = node["type"];
    if (!t || !t.IsScalar()) {
      errors.error(location, "a shape needs 'type' (" + type_list() + ")");
      return nullptr;
    }
    type = find_type(t.Scalar(), where(ctx.file, t), errors);
  } else {
    errors.error(location, "a shape is a type name or a mapping {type: NAME, ...}");
    return nullptr;
  }
  if (!type) return nullptr;

  std::vector<geometry::ShapePtr> parts;
  // Read through a const node: a non-const operator[] may add the key, and a shape met
  // through a YAML alias (*name) shares its node with every other place it is used.
  const YAML::Node of = static_cast<const YAML::Node&>(block)["of"];
  if (type->takes_parts) {
    if (!of || !of.IsSequence() || of.size() == 0) {
      errors.error(location, "shape '" + type->name + "' lists its parts under 'of'");
      return nullptr;
    }
    bool ok = true;
    for (std::size_t i = 0; i < of.size(); ++i) {
      auto part = read_shape(of[i], path + ".of." + std::to_string(i), ctx, errors, notes);
      ok = ok && part;
      parts.push_back(part);
    }
    if (!ok) return nullptr;
  } else if (of) {
    errors.error(where(ctx.file, of), "shape '" + type->name + "' takes no parts ('of')");
    return nullptr;
  }
  const std::size_t before = errors.items().size();
  Parameters p =
      Parameters::bind("shape '" + type->name + "'", type->schema,
                       YamlSource(block, ctx.file, path, overridden, {"type", "of"}), errors);
  p.resolve_paths(type->schema, ctx.base_dir, errors);
  if (errors.items().size() != before) return nullptr;
  try {
    return geometry::make_shape(*type, p, std::move(parts), notes);
  } catch (const ParameterError& e) {
    errors.error(p.location(e.key()),
                 "shape '" + type->name + "': '" + e.key() + "': " + std::string(e.what()));
    return nullptr;
  } catch (const Error& e) {
    errors.error(location, e.what());
    return nullptr;
  }
}

}  // namespace solvo::app
