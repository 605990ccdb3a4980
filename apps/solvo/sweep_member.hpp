#pragma once
// One member of a sweep, run by `solvo sweep member FOLDER` in a child process (the local
// pool) or a Slurm array task: reads FOLDER/member.json (written by the sweep), keeps the
// resolved scene as FOLDER/scene.yaml, runs it into FOLDER/output and writes the measures to
// FOLDER/result.json atomically. The launcher sends its output to FOLDER/log.txt.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace solvo::app {

/// The remaining solid fraction of all solids together over time, from the dissolution
/// plugin's log (dissolution_log.cpp: time_s, then NAME_particles and NAME_fraction per solid).
struct RemainingSolid {
  std::vector<double> time, fraction;
};
/// Reads `path`; throws Error naming the file and line for a malformed log.
RemainingSolid read_dissolution_log(const std::string& path);
/// T_p: the first logged time at which the fraction is at most p; negative: not reached.
double dissolution_time(const RemainingSolid& r, double p);
/// The fraction at `t`, linear between logged times; negative beyond the log.
double remaining_at(const RemainingSolid& r, double t);

/// Runs the member in `folder`; returns the process exit code (0: its result is complete).
int run_member(const std::string& folder);

/// The member's result, or null when it has none (not run, or still running).
nlohmann::ordered_json read_member_result(const std::string& folder);

}  // namespace solvo::app
