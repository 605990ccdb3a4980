#include "dissolution_log.hpp"

#include <cstdio>

#include "solvo/atomic_file.hpp"
#include "solvo/phase.hpp"
#include "solvo/sph/columns.hpp"

namespace solvo::dissolution {

DissolutionLog::DissolutionLog(std::string path, std::vector<std::string> names)
    : path_(std::move(path)), names_(std::move(names)) {
  text_ = "time_s";
  for (const auto& n : names_) text_ += "," + n + "_particles," + n + "_fraction";
  text_ += "\n";
}

std::vector<std::int64_t> DissolutionLog::count(const ParticleSet& ps) const {
  std::vector<std::int64_t> n(names_.size(), 0);
  const auto phase = ps.download(columns::phase);
  const auto origin = ps.download(sph::columns::origin);
  for (std::size_t i = 0; i < phase.size(); ++i) {
    const std::size_t s = std::size_t(origin[i] - 1);
    if (phase[i] == phase::solid && origin[i] > 0 && s < n.size()) ++n[s];
  }
  return n;
}

void DissolutionLog::record(const ParticleSet& ps, double time) {
  if (path_.empty()) return;
  const auto n = count(ps);
  if (start_.empty()) start_ = n;
  char cell[64];
  std::snprintf(cell, sizeof cell, "%.9g", time);
  text_ += cell;
  for (std::size_t s = 0; s < n.size(); ++s) {
    std::snprintf(cell, sizeof cell, ",%lld,%.6f", static_cast<long long>(n[s]),
                  start_[s] ? double(n[s]) / double(start_[s]) : 0.0);
    text_ += cell;
  }
  text_ += "\n";
  write_file_atomically(path_, text_);
}

void DissolutionLog::save(State& state) const {
  state.put("start", start_);
  state.put_text("rows", text_);
}

void DissolutionLog::restore(const State& state) {
  start_ = state.get<std::int64_t>("start");
  text_ = state.get_text("rows");
  if (!path_.empty()) write_file_atomically(path_, text_);
}

}  // namespace solvo::dissolution
