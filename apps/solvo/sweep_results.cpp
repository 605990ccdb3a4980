#include "sweep_results.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "solvo/atomic_file.hpp"
#include "solvo/error.hpp"
#include "sweep_member.hpp"

namespace solvo::app {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

namespace {
std::string cell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return fmt::format("{:.9g}", v.get<double>());
  return v.dump();
}
}  // namespace

ResultCounts collect_results(const std::string& dir, const json& extra) {
  const fs::path root(dir);
  json sweep;
  {
    std::ifstream in(root / "sweep.json");
    if (!in) throw Error("'" + dir + "' is not a sweep folder (no sweep.json)");
    try {
      sweep = json::parse(in);
    } catch (const json::exception& e) {
      throw Error((root / "sweep.json").string() + ": not valid JSON: " + e.what());
    }
  }
  const auto columns = sweep.at("columns").get<std::vector<std::string>>();
  std::vector<std::string> remaining;
  for (double t : sweep.at("measures").at("remaining_at").get<std::vector<double>>())
    remaining.push_back(fmt::format("{:g}", t));
  std::set<std::string> solids, plugin_measures;
  ResultCounts counts;
  json rows = json::array();
  for (const auto& m : sweep.at("members")) {
    const std::string folder = m.at("folder");
    json r = read_member_result((root / "members" / folder).string());
    json row;
    row["member"] = m.at("index");
    row["folder"] = folder;
    row["parameters"] = m.at("parameters");
    if (r.is_null()) {
      row["status"] = "pending";
      ++counts.pending;
    } else {
      for (const auto& [k, v] : r.items())
        if (k != "member" && k != "folder" && k != "parameters") row[k] = v;
      if (r.contains("surface_areas"))
        for (const auto& [name, a] : r["surface_areas"].items()) solids.insert(name);
      if (r.contains("plugin_measures"))
        for (const auto& [name, v] : r["plugin_measures"].items()) plugin_measures.insert(name);
      (r.value("status", "") == "ok" ? counts.ok : counts.failed)++;
    }
    ++counts.members;
    rows.push_back(std::move(row));
  }
  // results.csv: the parameters, then the measures, then the bookkeeping.
  std::vector<std::string> header{"member", "folder", "status"};
  for (const auto& c : columns) header.push_back(c);
  header.push_back("dissolution_time");
  for (const auto& t : remaining) header.push_back("remaining_at_" + t);
  header.push_back("surface_area");
  if (solids.size() > 1)
    for (const auto& s : solids) header.push_back("surface_area_" + s);
  // The plugins' own measures (Plugin::measure), "<plugin>.<name>".
  for (const auto& m : plugin_measures) header.push_back(m);
  for (const char* k : {"wall_s", "steps", "steps_per_s", "simulated_time_s", "exit_code",
                        "solvo_version", "error"})
    header.push_back(k);
  std::string csv;
  for (std::size_t i = 0; i < header.size(); ++i) csv += (i ? "," : "") + csv_cell(header[i]);
  csv += "\n";
  for (const auto& row : rows) {
    std::vector<std::string> cells;
    for (const auto& h : header) {
      json v;
      if (row["parameters"].contains(h) &&
          std::find(columns.begin(), columns.end(), h) != columns.end())
        v = row["parameters"][h];
      else if (h.rfind("remaining_at_", 0) == 0 && row.contains("remaining_at"))
        v = row["remaining_at"].value(h.substr(13), json());
      else if (h.rfind("surface_area_", 0) == 0 && row.contains("surface_areas"))
        v = row["surface_areas"].value(h.substr(13), json());
      else if (plugin_measures.count(h) && row.contains("plugin_measures"))
        v = row["plugin_measures"].value(h, json());
      else if (row.contains(h))
        v = row[h];
      cells.push_back(csv_cell(cell(v)));
    }
    for (std::size_t i = 0; i < cells.size(); ++i) csv += (i ? "," : "") + cells[i];
    csv += "\n";
  }
  json out;
  out["study"] = sweep.at("study");
  out["solvo_version"] = sweep.at("solvo_version");
  out["members"] = counts.members;
  out["ok"] = counts.ok;
  out["failed"] = counts.failed;
  out["pending"] = counts.pending;
  if (!extra.is_null()) out["sweep"] = extra;
  out["results"] = rows;
  write_file_atomically((root / "results.csv").string(), csv);
  write_file_atomically((root / "results.json").string(), out.dump(2) + "\n");
  return counts;
}

}  // namespace solvo::app
