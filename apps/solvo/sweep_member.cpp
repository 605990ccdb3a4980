#include "sweep_member.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run.hpp"
#include "scene.hpp"
#include "solvo/atomic_file.hpp"
#include "solvo/geometry/surface_area.hpp"
#include "solvo/simulation.hpp"
#include "solvo/solids/solids.hpp"

namespace solvo::app {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

RemainingSolid read_dissolution_log(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read the dissolution log '" + path + "'");
  RemainingSolid r;
  std::string line;
  std::vector<int> particle_columns;
  std::vector<double> start;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (number == 1) {
      for (std::size_t c = 0; c < cells.size(); ++c)
        if (cells[c].size() > 10 && cells[c].compare(cells[c].size() - 10, 10, "_particles") == 0)
          particle_columns.push_back(int(c));
      if (cells.empty() || cells[0] != "time_s" || particle_columns.empty())
        throw Error(path + ":1: not a dissolution log (time_s, NAME_particles, ...)");
      continue;
    }
    if (line.empty()) continue;
    double total = 0;
    try {
      for (int c : particle_columns) total += std::stod(cells.at(std::size_t(c)));
      r.time.push_back(std::stod(cells.at(0)));
    } catch (const std::exception&) {
      throw Error(fmt::format("{}:{}: a row without a number in every column", path, number));
    }
    if (start.empty()) start.push_back(total);
    r.fraction.push_back(start[0] > 0 ? total / start[0] : 0.0);
  }
  return r;
}

double dissolution_time(const RemainingSolid& r, double p) {
  for (std::size_t i = 0; i < r.time.size(); ++i)
    if (r.fraction[i] <= p) return r.time[i];
  return -1;
}

double remaining_at(const RemainingSolid& r, double t) {
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    if (r.time[i] < t) continue;
    if (i == 0 || r.time[i] == t) return r.fraction[i];
    const double w = (t - r.time[i - 1]) / (r.time[i] - r.time[i - 1]);
    return r.fraction[i - 1] + w * (r.fraction[i] - r.fraction[i - 1]);
  }
  return -1;
}

namespace {

json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read '" + path.string() + "'");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw Error("'" + path.string() + "' is not valid JSON: " + e.what());
  }
}

/// Each solid's surface area, from its shape (geometry::surface_area, which needs CGAL: a
/// build without meshes records none).
json surface_areas(const std::string& scene_path, const std::vector<std::string>& sets) {
  json areas = json::object();
#ifdef SOLVO_WITH_MESHES
  const Scene scene = load_scene(scene_path, sets);
  for (const auto& p : scene.plugins)
    if (const auto* s = dynamic_cast<const solids::Solids*>(p.plugin.get()))
      for (const auto& spec : s->specs()) areas[spec.name] = geometry::surface_area(*spec.shape);
#else
  (void)scene_path;
  (void)sets;
  spdlog::warn("surface areas: not computed in a build without meshes (SOLVO_WITH_MESHES)");
#endif
  return areas;
}

}  // namespace

json read_member_result(const std::string& folder) {
  const fs::path path = fs::path(folder) / "result.json";
  std::error_code ec;
  if (!fs::exists(path, ec)) return nullptr;
  try {
    return read_json(path);
  } catch (const Error&) {
    return nullptr;
  }
}

int run_member(const std::string& folder) {
  const fs::path dir(folder);
  const json job = read_json(dir / "member.json");
  const std::string scene = job.at("scene");
  const auto sets = job.at("sets").get<std::vector<std::string>>();
  const json& measures = job.at("measures");
  json result;
  result["member"] = job.at("index");
  result["folder"] = job.at("folder");
  result["parameters"] = job.at("parameters");
  result["status"] = "failed";
  result["solvo_version"] = fmt::format("{} ({})", version(), git_revision());
  const auto start = std::chrono::steady_clock::now();
  int code = exit_runtime_error;
  RunSummary summary;
  try {
    {
      std::string text = "# " + scene;
      for (const auto& s : sets) text += "\n#   --set " + s;
      text += "\n# (paths are relative to the base scene's folder)\n";
      write_file_atomically((dir / "scene.yaml").string(), text + resolved_scene_text(scene, sets));
    }
    RunOptions ro;
    ro.scene = scene;
    ro.overrides = sets;
    ro.threads = job.at("threads");
    ro.out = (dir / "output").string();
    ro.quiet = true;
    ro.summary = &summary;
    code = run_scene(ro);
  } catch (const InputError& e) {
    for (const auto& line : e.items()) spdlog::error("{}: {}", line.location, line.message);
    result["error"] = e.items().empty() ? std::string(e.what())
                                        : e.items()[0].location + ": " + e.items()[0].message;
    code = exit_bad_input;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    result["error"] = e.what();
    code = exit_runtime_error;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result["status"] = code == exit_ok            ? "ok"
                     : code == exit_diverged    ? "diverged"
                     : code == exit_interrupted ? "interrupted"
                                                : "failed";
  result["exit_code"] = code;
  result["wall_s"] = wall;
  result["steps"] = summary.steps;
  result["simulated_time_s"] = summary.time;
  result["steps_per_s"] = summary.wall > 0 ? double(summary.steps) / summary.wall : 0.0;
  if (!summary.measures.empty()) result["plugin_measures"] = summary.measures;
  try {
    const fs::path log = dir / "output" / (measures.at("log").get<std::string>() + ".csv");
    if (code != exit_bad_input && fs::exists(log)) {
      const RemainingSolid r = read_dissolution_log(log.string());
      const double t = dissolution_time(r, measures.at("fraction"));
      result["dissolution_time"] = t >= 0 ? json(t) : json("not reached");
      json at = json::object();
      for (double when : measures.at("remaining_at").get<std::vector<double>>()) {
        const double f = remaining_at(r, when);
        at[fmt::format("{:g}", when)] = f >= 0 ? json(f) : json("not reached");
      }
      result["remaining_at"] = at;
    }
    if (code != exit_bad_input && measures.at("surface_area").get<bool>()) {
      const json areas = surface_areas(scene, sets);
      double total = 0;
      for (const auto& [name, a] : areas.items()) total += a.get<double>();
      if (!areas.empty()) result["surface_area"] = total;
      result["surface_areas"] = areas;
    }
  } catch (const std::exception& e) {
    spdlog::error("measures: {}", e.what());
    result["error"] = std::string("measures: ") + e.what();
    result["status"] = "failed";
    if (code == exit_ok) code = exit_runtime_error;
  }
  write_file_atomically((dir / "result.json").string(), result.dump(2) + "\n");
  return code;
}

}  // namespace solvo::app
