#include "scene.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <spdlog/spdlog.h>

#include "shape_yaml.hpp"
#include "solvo/registry.hpp"
#include "solvo/solids/solids.hpp"
#include "yaml_source.hpp"

namespace solvo::app {

namespace fs = std::filesystem;

const std::vector<SceneSection>& scene_sections() {
  static const std::vector<SceneSection> sections{
      {"backend", "backend to run on: openmp or cuda (--backend overrides)"},
      {"threads", "OpenMP threads, 0 for all (--threads overrides)"},
      {"time", "time range and stepping (mapping, see below)"},
      {"output", "where results go (mapping, see below)"},
      {"checkpoint",
       "checkpoints for restarts (mapping, see below; off unless an interval is set)"},
      {"plugins", "list of shared libraries with out-of-tree plugins, relative to the scene"},
      {"fluid", "the fluid solver: a block {plugin: NAME, ...}"},
      {"boundary", "the boundary handler: a block {plugin: NAME, ...}"},
      {"solids", "list of solids, each {name, shape, sampler, spacing, ...} (see below)"},
      {"rigid", "the rigid-body solver for moving solids: a block {plugin: rigid_bodies, ...}"},
      {"phenomena", "list of phenomenon blocks, run in this order"},
      {"writers", "list of writer blocks (hdf5, vtk); none: no output files"},
  };
  return sections;
}

const Schema& scene_schema() {
  static const Schema s = [] {
    Schema x;
    x.choice("backend", {"openmp", "cuda"}, "openmp", "backend to run on (--backend overrides)");
    x.integer("threads", 0, "OpenMP threads, 0 for all (--threads overrides)").range(0, 4096);
    return x;
  }();
  return s;
}

const Schema& time_schema() {
  static const Schema s = [] {
    Schema x;
    x.real("end", std::nullopt, "s", "simulated time at which the run ends").at_least(0);
    x.real("dt_max", 1e-3, "s", "largest time step").positive();
    x.real("dt_min", 1e-9, "s", "a time step below this stops the run as diverged").positive();
    x.real("output_interval", 0.0, "s", "time between outputs; 0: first and last state only")
        .at_least(0);
    x.integer("max_steps", -1, "stop after this many steps; -1: no limit").at_least(-1);
    return x;
  }();
  return s;
}

const Schema& checkpoint_schema() {
  static const Schema s = [] {
    Schema x;
    x.real("interval", 0.0, "s",
           "simulated time between checkpoints (and one at the end of the run); 0: none "
           "(--checkpoint-every overrides)")
        .at_least(0);
    x.integer("keep", 2, "how many of the newest checkpoints to keep; 0: all").at_least(0);
    return x;
  }();
  return s;
}

const Schema& output_schema() {
  static const Schema s = [] {
    Schema x;
    x.string("folder", "",
             "output folder, relative to the scene file; empty: out/<scene name> in the "
             "working directory (--out overrides)");
    return x;
  }();
  return s;
}

namespace {

struct SectionKind {
  const char* key;
  PluginKind kind;
  bool list;
};
constexpr SectionKind plugin_sections[] = {{"fluid", PluginKind::fluid, false},
                                           {"boundary", PluginKind::boundary, false},
                                           {"rigid", PluginKind::rigid, false},
                                           {"phenomena", PluginKind::phenomenon, true},
                                           {"writers", PluginKind::writer, true}};

/// yaml-cpp keeps duplicate keys silently; report every repeat with the first one's line.
void check_duplicates(const YAML::Node& node, const std::string& file, Diagnostics& errors) {
  if (node.IsMap()) {
    std::map<std::string, YAML::Node> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (auto s = seen.find(key); s != seen.end()) {
        errors.error(where(file, it->first), "duplicate key '" + key + "' (first at line " +
                                                 std::to_string(s->second.Mark().line + 1) + ")");
      } else {
        seen.emplace(key, it->first);
      }
      check_duplicates(it->second, file, errors);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) check_duplicates(item, file, errors);
  }
}

/// Applies "a.b.0.c=value" to the tree; returns the dotted path.
std::string apply_override(YAML::Node& root, const std::string& text, Diagnostics& errors) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    errors.error("--set " + text, "expected KEY=VALUE, e.g. time.end=0.5");
    return "";
  }
  const std::string path = text.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    errors.error("--set " + path, "value is not valid YAML: " + e.msg);
    return "";
  }
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  YAML::Node node;
  node.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next;
    if (node.IsSequence()) {
      char* end = nullptr;
      const long index = std::strtol(parts[i].c_str(), &end, 10);
      if (*end != '\0' || index < 0 || std::size_t(index) >= node.size()) {
        errors.error("--set " + path, "'" + parts[i] + "' is not an index of the list at '" +
                                          parts[i - 1] + "' (it has " +
                                          std::to_string(node.size()) + " entries)");
        return "";
      }
      next.reset(node[std::size_t(index)]);
    } else if (node.IsMap() && node[parts[i]]) {
      next.reset(node[parts[i]]);
    } else {
      std::string msg = "the scene has no section '" + parts[i] + "'";
      if (node.IsMap()) {
        std::vector<std::string> keys;
        for (auto it = node.begin(); it != node.end(); ++it) keys.push_back(it->first.Scalar());
        if (auto n = nearest(parts[i], keys); !n.empty()) msg += " (did you mean '" + n + "'?)";
      }
      errors.error("--set " + path, msg);
      return "";
    }
    node.reset(next);
  }
  if (!node.IsMap()) {
    errors.error("--set " + path, "'" + path.substr(0, path.rfind('.')) + "' is not a mapping");
    return "";
  }
  node[parts.back()] = value;
  return path;
}

/// The keys that plugins declare for solids (Plugin::declare_solid): those of the scene's
/// plugins, and which registered plugin owns each key, for a clear error where a solid sets
/// the key of a plugin the scene does not use.
struct SolidMaterialKeys {
  std::vector<std::pair<std::string, const Schema*>> used;  ///< plugin, its solid keys
  std::set<std::string> keys;                               ///< every key in `used`
  std::map<std::string, std::string> owner;                 ///< key -> a registered plugin
};
SolidMaterialKeys solid_material_keys(const Scene& scene) {
  SolidMaterialKeys m;
  for (const PluginInfo* info : Registry::instance().list())
    for (const ParamSpec& spec : info->solid_schema.specs()) m.owner.emplace(spec.key, info->name);
  std::set<std::string> seen;
  for (const PluginInstance& instance : scene.plugins) {
    const PluginInfo* info = Registry::instance().find(instance.name);
    if (!info || info->solid_schema.specs().empty() || !seen.insert(info->name).second) continue;
    m.used.emplace_back(info->name, &info->solid_schema);
    for (const ParamSpec& spec : info->solid_schema.specs()) m.keys.insert(spec.key);
  }
  return m;
}

/// The `solids` section: one Solids plugin, run after the fluid and the boundary.
void read_solids(const YAML::Node& root, const std::string& path, const fs::path& dir,
                 const std::map<std::string, std::string>& overridden, Scene& scene,
                 Diagnostics& errors) {
  const YAML::Node node = root["solids"];
  if (!node) return;
  if (!node.IsSequence()) {
    errors.error(where(path, node), "'solids' must be a list of solids, each {name, shape, ...}");
    return;
  }
  std::vector<solids::SolidSpec> specs;
  std::set<std::string> names;
  const SolidMaterialKeys material = solid_material_keys(scene);
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node block = node[i];
    const std::string dotted = "solids." + std::to_string(i);
    if (!block.IsMap()) {
      errors.error(where(path, block), "a solid is a mapping {name, shape, sampler, ...}");
      continue;
    }
    const std::size_t before = errors.items().size();
    solids::SolidSpec spec;
    spec.location = where(path, block);
    std::set<std::string> not_solid_keys{"shape", "sampler", "refine"};
    for (auto it = block.begin(); it != block.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (solids::solid_schema().find(key)) continue;
      if (material.keys.count(key)) {
        not_solid_keys.insert(key);
      } else if (auto o = material.owner.find(key); o != material.owner.end()) {
        errors.error(where(path, it->first), "solid: '" + key + "' is a key of plugin '" +
                                                 o->second + "', which this scene does not use");
        not_solid_keys.insert(key);
      }
    }
    const Parameters p =
        Parameters::bind("solid", solids::solid_schema(),
                         YamlSource(block, path, dotted, overridden, not_solid_keys), errors);
    // Each plugin's material keys (declare_solid), bound on their own.
    for (const auto& [plugin, schema] : material.used) {
      std::set<std::string> others;
      for (auto it = block.begin(); it != block.end(); ++it)
        if (!schema->find(it->first.Scalar())) others.insert(it->first.Scalar());
      const ShapeContext shapes{path, dir.string(), &overridden};
      spec.material[plugin] =
          Parameters::bind("solid (plugin '" + plugin + "')", *schema,
                           YamlSource(block, path, dotted, overridden, others, &shapes), errors);
    }
    if (errors.items().size() == before) {
      try {
        solids::read_solid_keys(p, spec);
      } catch (const Error& e) {
        errors.error(spec.location, e.what());
      }
      if (!names.insert(spec.name).second)
        errors.error(p.location("name"), "a second solid named '" + spec.name + "'");
    }
    if (!block["shape"]) {
      errors.error(spec.location, "a solid needs a 'shape'");
    } else {
      std::vector<std::string> notes;
      spec.shape = read_shape(block["shape"], dotted + ".shape",
                              ShapeContext{path, dir.string(), &overridden}, errors, notes);
      for (const auto& n : notes) spdlog::warn("{}", n);
    }
    // Non-homogeneous sampling (Fig. 5): refine: {shape: {...}, spacing: H}.
    if (const YAML::Node refine = block["refine"]) {
      if (!refine.IsMap()) {
        errors.error(where(path, refine), "refine is a mapping {shape: {...}, spacing: H}");
      } else {
        const std::size_t before_refine = errors.items().size();
        const Parameters rp = Parameters::bind(
            "refine", solids::refine_schema(),
            YamlSource(refine, path, dotted + ".refine", overridden, {"shape"}), errors);
        if (errors.items().size() == before_refine) spec.refine_spacing = rp.real("spacing");
        if (!refine["shape"]) {
          errors.error(where(path, refine), "refine needs a 'shape' and a 'spacing'");
        } else {
          std::vector<std::string> notes;
          spec.refine = read_shape(refine["shape"], dotted + ".refine.shape",
                                   ShapeContext{path, dir.string(), &overridden}, errors, notes);
          for (const auto& n : notes) spdlog::warn("{}", n);
        }
      }
    }
    // The sampler: a block {plugin: NAME, ...}; sph with its defaults when absent.
    YAML::Node sampler = block["sampler"];
    std::string sampler_name = "sph";
    std::string sampler_loc = spec.location;
    YAML::Node sampler_keys(YAML::NodeType::Map);
    if (sampler) {
      sampler_loc = where(path, sampler);
      if (sampler.IsScalar()) {
        sampler_name = sampler.Scalar();
      } else if (sampler.IsMap() && sampler["plugin"] && sampler["plugin"].IsScalar()) {
        sampler_name = sampler["plugin"].Scalar();
        sampler_keys = sampler;
      } else {
        errors.error(sampler_loc, "a sampler is a name or a block {plugin: NAME, ...}");
        continue;
      }
    }
    const PluginInfo* info = nullptr;
    try {
      info = &Registry::instance().get(PluginKind::sampler, sampler_name);
    } catch (const Error& e) {
      errors.error(sampler_loc, e.what());
      continue;
    }
    const std::size_t before_sampler = errors.items().size();
    const Parameters sp = Parameters::bind(
        "sampler '" + sampler_name + "'", info->schema,
        YamlSource(sampler_keys, path, dotted + ".sampler", overridden, {"plugin"}), errors);
    if (errors.items().size() != before_sampler) continue;
    try {
      std::unique_ptr<Plugin> made = info->create(sp);
      auto* s = dynamic_cast<geometry::Sampler*>(made.get());
      if (!s) throw Error("plugin '" + sampler_name + "' is not a sampler");
      made.release();
      spec.sampler.reset(s);
      spec.sampler_name = sampler_name;
    } catch (const Error& e) {
      errors.error(sampler_loc, e.what());
      continue;
    }
    if (errors.items().size() == before && spec.shape) specs.push_back(std::move(spec));
  }
  if (specs.empty()) return;
  // After the fluid and boundary blocks, before the phenomena.
  auto at = std::find_if(scene.plugins.begin(), scene.plugins.end(), [](const PluginInstance& p) {
    return p.section != "fluid" && p.section != "boundary";
  });
  scene.plugins.insert(at, PluginInstance{"solids", "solids", where(path, node),
                                          std::make_unique<solids::Solids>(
                                              std::move(specs), [](const std::string& line) {
                                                spdlog::info("{}", line);
                                              })});
}

fs::path scene_dir(const std::string& path) {
  return fs::absolute(fs::path(path)).parent_path();
}

}  // namespace

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides,
                 const std::vector<std::string>& libraries) {
  Diagnostics errors;
  Scene scene;
  scene.path = path;
  {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      errors.error(path, "no such scene file (or not a regular file)");
      errors.throw_if_any();
    }
    std::ifstream in(path);
    if (!in) {
      errors.error(path, "cannot read the scene file");
      errors.throw_if_any();
    }
    std::stringstream text;
    text << in.rdbuf();
    scene.text = text.str();
  }
  YAML::Node root;
  try {
    root = YAML::Load(scene.text);
  } catch (const YAML::ParserException& e) {
    errors.error(
        path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1),
        "malformed YAML: " + e.msg);
    errors.throw_if_any();
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    errors.error(where(path, root), "a scene is a mapping of sections (time, output, ...)");
    errors.throw_if_any();
  }
  if (!check_tree(root, path, errors)) errors.throw_if_any();
  check_duplicates(root, path, errors);

  std::map<std::string, std::string> overridden;
  for (const auto& o : overrides)
    if (auto p = apply_override(root, o, errors); !p.empty()) overridden[p] = "--set " + p;
  if (!overrides.empty() && !check_tree(root, "--set", errors)) errors.throw_if_any();

  const fs::path dir = scene_dir(path);
  // Top-level keys.
  std::vector<std::string> known;
  for (const auto& s : scene_sections()) known.push_back(s.key);
  std::set<std::string> not_scalar{"time",     "output", "checkpoint", "plugins",   "fluid",
                                   "boundary", "solids", "rigid",      "phenomena", "writers"};
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string msg = "unknown section '" + key + "'";
    if (auto n = nearest(key, known); !n.empty()) msg += " (did you mean '" + n + "'?)";
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    errors.error(overridden.count(key) ? overridden[key] : where(path, it->first),
                 msg + "; sections: " + list);
    not_scalar.insert(key);
  }
  {
    const Parameters p = Parameters::bind(
        "scene", scene_schema(), YamlSource(root, path, "", overridden, not_scalar), errors);
    if (errors.empty()) {
      scene.backend = p.string("backend");
      scene.threads = int(p.integer("threads"));
    }
  }
  auto mapping = [&](const char* key, bool required) -> YAML::Node {
    YAML::Node n = root[key];
    if (!n) {
      if (required) errors.error(where(path, root), std::string("missing section '") + key + "'");
      return YAML::Node(YAML::NodeType::Map);
    }
    if (!n.IsMap()) {
      errors.error(where(path, n), std::string("section '") + key + "' must be a mapping");
      return YAML::Node(YAML::NodeType::Map);
    }
    return n;
  };
  {
    const std::size_t before = errors.items().size();
    const YAML::Node t = mapping("time", true);
    const Parameters p = Parameters::bind("time", time_schema(),
                                          YamlSource(t, path, "time", overridden, {}), errors);
    if (errors.items().size() == before) {
      scene.time.end_time = p.real("end");
      scene.time.dt_max = p.real("dt_max");
      scene.time.dt_min = p.real("dt_min");
      scene.time.output_interval = p.real("output_interval");
      scene.time.max_steps = p.integer("max_steps");
      if (!(scene.time.dt_min <= scene.time.dt_max))
        errors.error(p.location("dt_min"), "time: 'dt_min' must not exceed 'dt_max'");
    }
  }
  {
    const YAML::Node o = mapping("output", false);
    const std::size_t before = errors.items().size();
    const Parameters p = Parameters::bind("output", output_schema(),
                                          YamlSource(o, path, "output", overridden, {}), errors);
    if (errors.items().size() == before) {
      fs::path folder(p.string("folder"));
      if (folder.empty()) {
        folder = fs::path("out") / fs::path(path).stem();
      } else if (folder.is_relative() && p.location("folder").rfind("--set", 0) != 0) {
        folder = dir / folder;  // given with --set, it is relative to the working directory
      }
      scene.output_folder = folder.lexically_normal().string();
    }
  }
  {
    const YAML::Node c = mapping("checkpoint", false);
    const std::size_t before = errors.items().size();
    const Parameters p =
        Parameters::bind("checkpoint", checkpoint_schema(),
                         YamlSource(c, path, "checkpoint", overridden, {}), errors);
    if (errors.items().size() == before) {
      scene.checkpoint.interval = p.real("interval");
      scene.checkpoint.keep = int(p.integer("keep"));
    }
  }
  {
    YAML::Emitter resolved;
    resolved << root;
    scene.resolved = resolved.c_str();
  }
  // Plugin libraries first, so that their plugins can be named below.
  std::vector<std::pair<std::string, std::string>> libs;  // path, location
  for (const auto& l : libraries) libs.emplace_back(l, "--plugin " + l);
  if (YAML::Node pl = root["plugins"]) {
    if (!pl.IsSequence()) {
      errors.error(where(path, pl), "'plugins' must be a list of library paths");
    } else {
      for (const auto& item : pl) {
        fs::path lib(item.Scalar());
        if (lib.is_relative()) lib = dir / lib;
        libs.emplace_back(lib.string(), where(path, item));
      }
    }
  }
  for (const auto& [lib, loc] : libs) {
    try {
      load_plugin_library(lib);
    } catch (const Error& e) {
      errors.error(loc, e.what());
    }
  }
  // Plugin blocks.
  for (const SectionKind& section : plugin_sections) {
    YAML::Node node = root[section.key];
    if (!node) continue;
    std::vector<std::pair<YAML::Node, std::string>> blocks;  // block, dotted path
    if (section.list) {
      if (!node.IsSequence()) {
        errors.error(where(path, node), std::string("'") + section.key +
                                            "' must be a list of blocks, each {plugin: NAME, ...}");
        continue;
      }
      for (std::size_t i = 0; i < node.size(); ++i)
        blocks.emplace_back(node[i], std::string(section.key) + "." + std::to_string(i));
    } else {
      blocks.emplace_back(node, section.key);
    }
    for (auto& [block, dotted] : blocks) {
      if (!block.IsMap()) {
        errors.error(where(path, block), "a plugin block is a mapping {plugin: NAME, ...}");
        continue;
      }
      const YAML::Node name_node = block["plugin"];
      std::vector<std::string> names;
      for (const auto* p : Registry::instance().list(section.kind)) names.push_back(p->name);
      if (!name_node || !name_node.IsScalar()) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        errors.error(where(path, block), std::string("missing key 'plugin' (") +
                                             to_string(section.kind) + " plugins: " + list + ")");
        continue;
      }
      const std::string name = name_node.Scalar();
      const std::string loc = overridden.count(dotted + ".plugin") ? overridden[dotted + ".plugin"]
                                                                   : where(path, name_node);
      const PluginInfo* info = nullptr;
      try {
        info = &Registry::instance().get(section.kind, name);
      } catch (const Error& e) {
        errors.error(loc, e.what());
        continue;
      }
      const std::size_t before = errors.items().size();
      const ShapeContext shapes{path, dir.string(), &overridden};
      Parameters params = Parameters::bind(
          "plugin '" + name + "'", info->schema,
          YamlSource(block, path, dotted, overridden, {"plugin"}, &shapes), errors);
      params.resolve_paths(info->schema, dir.string(), errors);
      if (errors.items().size() != before) continue;
      try {
        scene.plugins.push_back({name, section.key, loc, info->create(params)});
      } catch (const Error& e) {
        errors.error(loc, e.what());
      }
    }
  }
  read_solids(root, path, dir, overridden, scene, errors);
  errors.throw_if_any();
  return scene;
}

std::string resolved_scene_text(const std::string& path,
                                const std::vector<std::string>& overrides) {
  Diagnostics errors;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    errors.error(path, "cannot read the scene: " + e.msg);
    errors.throw_if_any();
  }
  for (const auto& o : overrides) apply_override(root, o, errors);
  errors.throw_if_any();
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace solvo::app
