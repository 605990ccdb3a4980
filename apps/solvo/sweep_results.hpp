#pragma once
// The results table of a sweep folder: one row per member (parameters, measures, status,
// wall time, solvo version) from the members' result.json, written as results.csv and
// results.json atomically. Members without a result yet are "pending" (a Slurm sweep still
// running), so the table can be built at any time.
#include <nlohmann/json.hpp>
#include <string>

namespace solvo::app {

struct ResultCounts {
  int members = 0, ok = 0, failed = 0, pending = 0;
};

/// Reads DIR/sweep.json and every member's result; writes DIR/results.csv and
/// DIR/results.json (with `extra` under "sweep" in the JSON when given).
ResultCounts collect_results(const std::string& dir, const nlohmann::ordered_json& extra = nullptr);

/// A CSV cell: quoted (quotes doubled) when it holds a comma, quote or line break.
std::string csv_cell(const std::string& text);

}  // namespace solvo::app
