#include "sweep_study.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "scene.hpp"
#include "yaml_source.hpp"

namespace solvo::app {

namespace fs = std::filesystem;

const Schema& study_schema() {
  static const Schema s = [] {
    Schema x;
    x.path("scene", std::nullopt, "the base scene, relative to the study file").input_file();
    x.string("name", "", "the study's name; empty: the study file's name without extension");
    x.string("folder", "",
             "the sweep folder, relative to the study file; empty: out/<name> in the working "
             "directory (--out overrides)");
    x.string("member_folder", "{index}",
             "each member's folder below <folder>/members: {index} (zero-padded) and {NAME} of "
             "any axis are replaced by the member's values; two members may not share one");
    return x;
  }();
  return s;
}

const Schema& study_axis_schema() {
  static const Schema s = [] {
    Schema x;
    x.string("key", std::nullopt,
             "the scene key the axis varies, dotted as --set takes it (phenomena.0.restitution)");
    x.string("name", "",
             "its column in the results and its {NAME} in member_folder; empty: the key");
    x.real("from", 0.0, "", "a range's first value (with to and count; instead of values)");
    x.real("to", 0.0, "", "a range's last value");
    x.integer("count", 0, "a range's number of values, from and to included").at_least(0);
    x.choice("scale", {"linear", "log"}, "linear", "a range's spacing: linear or geometric");
    x.string("link", "",
             "axes with the same link vary together (one member per value, not per "
             "combination); their value counts must agree");
    x.string("labels", "",
             "comma-separated names of the values, shown in the results and folder names "
             "instead of the values (for shapes and other blocks)");
    return x;
  }();
  return s;
}

const Schema& study_measures_schema() {
  static const Schema s = [] {
    Schema x;
    x.real("dissolution_fraction", 0.01, "1",
           "p of the dissolution time T_p: the first logged time at which the remaining solid "
           "fraction (all solids together) is at most p")
        .range(0, 1);
    x.string("dissolution_log", "dissolution",
             "the dissolution plugin's log (its `log` key): NAME.csv in the member's output");
    x.string("remaining_at", "",
             "comma-separated times (s) at which to record the remaining solid fraction "
             "(linear between logged times)");
    x.boolean("surface_area", true,
              "record each solid's surface area, computed from its shape (surface_area: all "
              "solids together)");
    return x;
  }();
  return s;
}

const Schema& study_resources_schema() {
  static const Schema s = [] {
    Schema x;
    x.choice("launcher", {"local", "slurm"}, "local",
             "local: a pool of child processes here; slurm: an sbatch job array (--launcher "
             "overrides)");
    x.integer("jobs", 1, "members run at once on the local pool (-j overrides)").range(1, 4096);
    x.integer("threads", 0, "OpenMP threads per member; 0: cores / jobs, at least 1")
        .range(0, 4096);
    x.integer("cores", 0, "cores the local pool may use; 0: all of this machine's").range(0, 4096);
    x.string("partition", "", "Slurm partition; empty: the cluster's default");
    x.string("time_limit", "01:00:00", "Slurm time limit per member (sbatch --time)");
    x.integer("cpus_per_task", 0, "Slurm CPUs per member; 0: threads, or 1").range(0, 4096);
    x.integer("gpus", 0, "Slurm GPUs per member (--gres=gpu:N)").range(0, 64);
    return x;
  }();
  return s;
}

namespace {

std::string yaml_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << node;
  return e.c_str();
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto a = item.find_first_not_of(" \t"), b = item.find_last_not_of(" \t");
    if (a != std::string::npos) out.push_back(item.substr(a, b - a + 1));
  }
  return out;
}

/// A label as part of a folder name: letters, digits, '.', '-', '_' kept, others '_'.
std::string folder_part(const std::string& label) {
  std::string out;
  for (char c : label)
    out +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return out.empty() ? "_" : out;
}

StudyAxis read_axis(const YAML::Node& block, const std::string& file, std::size_t i,
                    Diagnostics& errors) {
  StudyAxis axis;
  axis.location = where(file, block);
  const std::size_t before = errors.items().size();
  const Parameters p = Parameters::bind(
      "axis", study_axis_schema(),
      YamlSource(block, file, "axes." + std::to_string(i), {}, {"values"}), errors);
  if (errors.items().size() != before) return axis;
  axis.key = p.string("key");
  axis.name = p.string("name").empty() ? axis.key : p.string("name");
  axis.link = p.string("link");
  const bool range = p.location("from") != "default" || p.location("to") != "default" ||
                     p.location("count") != "default";
  const YAML::Node values = block["values"];
  if (values && range) {
    errors.error(axis.location, "axis '" + axis.key + "': give values or from/to/count, not both");
  } else if (values) {
    if (!values.IsSequence()) {
      errors.error(where(file, values), "axis '" + axis.key + "': values must be a list");
    } else {
      for (const auto& v : values) axis.values.push_back(yaml_text(v));
    }
  } else if (range) {
    const double from = p.real("from"), to = p.real("to");
    const long long count = p.integer("count");
    const bool log = p.string("scale") == "log";
    if (log && !(from > 0 && to > 0))
      errors.error(p.location("from"),
                   "axis '" + axis.key + "': a log range needs from and to above 0");
    for (long long k = 0; k < count; ++k) {
      const double t = count == 1 ? 0.0 : double(k) / double(count - 1);
      const double v = log ? from * std::pow(to / from, t) : from + t * (to - from);
      axis.values.push_back(fmt::format("{:.10g}", v));
    }
  }
  if (axis.values.empty() && errors.items().size() == before)
    errors.error(values ? where(file, values) : axis.location,
                 "axis '" + axis.key +
                     "' has no values (give values: [...] or from, to and a "
                     "count of at least 1)");
  axis.labels = p.string("labels").empty() ? axis.values : split_list(p.string("labels"));
  if (axis.labels.size() != axis.values.size() && errors.items().size() == before)
    errors.error(p.location("labels"), fmt::format("axis '{}': {} labels for {} values", axis.key,
                                                   axis.labels.size(), axis.values.size()));
  if (axis.key == "output" || axis.key.rfind("output.", 0) == 0)
    errors.error(p.location("key"), "axis '" + axis.key +
                                        "': the sweep places each member's output in its own "
                                        "folder; member_folder names them");
  return axis;
}

/// Expands the axes (linked ones together) into members, first axis slowest.
void expand(Study& study, const std::string& folder_template, const std::string& template_loc,
            Diagnostics& errors) {
  std::vector<std::vector<std::size_t>> groups;  // axis indices
  std::map<std::string, std::size_t> by_link;
  for (std::size_t a = 0; a < study.axes.size(); ++a) {
    const auto& axis = study.axes[a];
    if (!axis.link.empty()) {
      if (auto it = by_link.find(axis.link); it != by_link.end()) {
        const auto& first = study.axes[groups[it->second][0]];
        if (first.values.size() != axis.values.size())
          errors.error(
              axis.location,
              fmt::format("axis '{}' is linked ('{}') to '{}', which has {} values, but "
                          "has {}",
                          axis.key, axis.link, first.key, first.values.size(), axis.values.size()));
        groups[it->second].push_back(a);
        continue;
      }
      by_link[axis.link] = groups.size();
    }
    groups.push_back({a});
  }
  if (!errors.empty()) return;
  std::size_t total = 1;
  for (const auto& g : groups) total *= study.axes[g[0]].values.size();
  if (total > 100000) {
    errors.error(study.path, fmt::format("{} members: more than 100000", total));
    return;
  }
  const int width = int(std::to_string(total - 1).size());
  std::map<std::string, int> folders;
  for (std::size_t m = 0; m < total; ++m) {
    StudyMember member;
    member.index = int(m);
    std::map<std::string, std::string> placeholders{{"index", fmt::format("{:0{}d}", m, width)}};
    std::size_t rest = m;
    std::vector<std::size_t> pick(groups.size());
    for (std::size_t g = groups.size(); g-- > 0;) {
      const std::size_t n = study.axes[groups[g][0]].values.size();
      pick[g] = rest % n;
      rest /= n;
    }
    for (std::size_t g = 0; g < groups.size(); ++g)
      for (std::size_t a : groups[g]) {
        const auto& axis = study.axes[a];
        member.sets.push_back(axis.key + "=" + axis.values[pick[g]]);
        member.parameters.emplace_back(axis.name, axis.labels[pick[g]]);
        placeholders[axis.name] = folder_part(axis.labels[pick[g]]);
      }
    std::string folder;
    for (std::size_t i = 0; i < folder_template.size();) {
      const auto open = folder_template.find('{', i);
      if (open == std::string::npos) {
        folder += folder_template.substr(i);
        break;
      }
      const auto close = folder_template.find('}', open);
      folder += folder_template.substr(i, open - i);
      const std::string name =
          folder_template.substr(open + 1, close == std::string::npos ? close : close - open - 1);
      auto it = placeholders.find(name);
      if (close == std::string::npos || it == placeholders.end()) {
        std::string known = "index";
        for (const auto& axis : study.axes) known += ", " + axis.name;
        errors.error(template_loc,
                     "member_folder: no placeholder {" + name + "} (there are: " + known + ")");
        return;
      }
      folder += it->second;
      i = close + 1;
    }
    if (folder.empty() || folder == "." || folder == ".." || folder.find('/') != std::string::npos)
      folder = folder_part(folder);
    if (auto [it, fresh] = folders.emplace(folder, int(m)); !fresh) {
      errors.error(template_loc,
                   fmt::format("members {} and {} would write to the same folder '{}': "
                               "member_folder must tell every member apart (add {{index}} or "
                               "the axes that vary)",
                               it->second, m, folder));
      return;
    }
    member.folder = folder;
    study.members.push_back(std::move(member));
  }
}

/// Loads every member's scene; errors at a --set of an axis are reported at that axis.
void check_members(const Study& study, Diagnostics& errors) {
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& member : study.members) {
    try {
      (void)load_scene(study.scene, member.sets);
    } catch (const InputError& e) {
      for (Diagnostic d : e.items()) {
        for (const auto& axis : study.axes) {
          const std::string set = "--set " + axis.key;
          const auto at = d.location.find(set);
          const char next = at == std::string::npos || at + set.size() >= d.location.size()
                                ? '\0'
                                : d.location[at + set.size()];
          if (at != std::string::npos && (next == '\0' || next == ' ' || next == ')')) {
            d.location = axis.location;
            d.message = "axis '" + axis.key + "': " + d.message;
            break;
          }
        }
        if (d.location.rfind(study.scene, 0) != 0 && d.location.rfind(study.path, 0) != 0 &&
            d.message.rfind("axis '", 0) != 0)
          d.message = "member " + std::to_string(member.index) + ": " + d.message;
        if (seen.emplace(d.location, d.message).second) errors.error(d.location, d.message);
      }
    }
    if (errors.items().size() > 20) return;
  }
}

}  // namespace

Study read_study(const std::string& path, bool check_scenes) {
  Diagnostics errors;
  Study study;
  study.path = path;
  {
    std::error_code ec;
    std::ifstream in(path);
    if (!fs::is_regular_file(path, ec) || !in) {
      errors.error(path, "no such study file (or not readable)");
      errors.throw_if_any();
    }
    std::stringstream text;
    text << in.rdbuf();
    study.text = text.str();
  }
  YAML::Node root;
  try {
    root = YAML::Load(study.text);
  } catch (const YAML::ParserException& e) {
    errors.error(fmt::format("{}:{}:{}", path, e.mark.line + 1, e.mark.column + 1),
                 "malformed YAML: " + e.msg);
    errors.throw_if_any();
  }
  if (!root.IsMap()) {
    errors.error(where(path, root), "a study is a mapping (scene, axes, measures, resources)");
    errors.throw_if_any();
  }
  if (!check_tree(root, path, errors)) errors.throw_if_any();
  const fs::path dir = fs::absolute(path).parent_path();
  Parameters p =
      Parameters::bind("study", study_schema(),
                       YamlSource(root, path, "", {}, {"axes", "measures", "resources"}), errors);
  p.resolve_paths(study_schema(), dir.string(), errors);
  errors.throw_if_any();
  study.scene = fs::path(p.string("scene")).lexically_normal().string();
  study.name = p.string("name").empty() ? fs::path(path).stem().string() : p.string("name");
  study.folder = p.string("folder").empty()
                     ? (fs::path("out") / study.name).string()
                     : (dir / p.string("folder")).lexically_normal().string();

  auto section = [&](const char* key) {
    YAML::Node n = root[key];
    if (!n || n.IsNull()) return YAML::Node(YAML::NodeType::Map);
    if (!n.IsMap()) {
      errors.error(where(path, n), std::string("'") + key + "' must be a mapping");
      return YAML::Node(YAML::NodeType::Map);
    }
    return n;
  };
  {
    const std::size_t before = errors.items().size();
    const Parameters m =
        Parameters::bind("measures", study_measures_schema(),
                         YamlSource(section("measures"), path, "measures", {}, {}), errors);
    if (errors.items().size() == before) {
      study.measures.fraction = m.real("dissolution_fraction");
      study.measures.log = m.string("dissolution_log");
      study.measures.surface_area = m.boolean("surface_area");
      for (const auto& t : split_list(m.string("remaining_at"))) {
        char* end = nullptr;
        const double v = std::strtod(t.c_str(), &end);
        if (*end != '\0' || !(v >= 0) || !std::isfinite(v))
          errors.error(m.location("remaining_at"),
                       "measures: remaining_at: '" + t + "' is not a time >= 0");
        else
          study.measures.remaining_at.push_back(v);
      }
    }
  }
  {
    const std::size_t before = errors.items().size();
    const Parameters r =
        Parameters::bind("resources", study_resources_schema(),
                         YamlSource(section("resources"), path, "resources", {}, {}), errors);
    if (errors.items().size() == before) {
      auto& res = study.resources;
      res.launcher = r.string("launcher");
      res.jobs = int(r.integer("jobs"));
      res.threads = int(r.integer("threads"));
      res.cores = int(r.integer("cores"));
      res.partition = r.string("partition");
      res.time_limit = r.string("time_limit");
      res.cpus_per_task = int(r.integer("cpus_per_task"));
      res.gpus = int(r.integer("gpus"));
    }
  }
  const YAML::Node axes = root["axes"];
  if (axes && !axes.IsSequence()) {
    errors.error(where(path, axes),
                 "'axes' must be a list of axes, each {key, values} or "
                 "{key, from, to, count}");
  } else if (axes) {
    std::map<std::string, std::string> keys;
    for (std::size_t i = 0; i < axes.size(); ++i) {
      if (!axes[i].IsMap()) {
        errors.error(where(path, axes[i]), "an axis is a mapping {key, values, ...}");
        continue;
      }
      StudyAxis axis = read_axis(axes[i], path, i, errors);
      if (axis.key.empty()) continue;
      if (auto [it, fresh] = keys.emplace(axis.name, axis.location); !fresh)
        errors.error(axis.location,
                     "a second axis named '" + axis.name + "' (first at " + it->second + ")");
      study.axes.push_back(std::move(axis));
    }
  }
  errors.throw_if_any();
  expand(study, p.string("member_folder"), p.location("member_folder"), errors);
  errors.throw_if_any();
  if (check_scenes) check_members(study, errors);
  errors.throw_if_any();
  return study;
}

}  // namespace solvo::app
