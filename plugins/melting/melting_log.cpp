#include "melting_log.hpp"

#include <cstdio>
#include <vector>

#include "solvo/atomic_file.hpp"
#include "solvo/columns.hpp"
#include "solvo/phase.hpp"

namespace solvo::melting {

MeltingLog::MeltingLog(std::string path) : path_(std::move(path)) {
  text_ = "time,solid,melted,centroid_x,centroid_y,centroid_z\n";
}

void MeltingLog::record(const ParticleSet& ps, double time) {
  const auto phase = ps.download(columns::phase);
  const auto at = ps.download<Real>("melted_at");
  const auto x = ps.download(columns::position);
  std::int64_t solid = 0;
  for (std::size_t i = 0; i < phase.size(); ++i) {
    if (phase[i] == phase::solid) ++solid;
    if (at[i] < 0 || at[i] < Real(last_time_)) continue;
    // Melted since the previous row (or, for the first row, at all).
    ++melted_;
    sum_[0] += double(x[i].x);
    sum_[1] += double(x[i].y);
    sum_[2] += double(x[i].z);
  }
  last_time_ = time;
  char row[256];
  const double n = melted_ > 0 ? double(melted_) : 1;
  std::snprintf(row, sizeof row, "%.9g,%lld,%lld,%.6g,%.6g,%.6g\n", time,
                static_cast<long long>(solid), static_cast<long long>(melted_), sum_[0] / n,
                sum_[1] / n, sum_[2] / n);
  text_ += row;
  if (!path_.empty()) write_file_atomically(path_, text_);
}

void MeltingLog::save(State& state) const {
  state.put_text("rows", text_);
  state.put("last_time", std::vector<double>{last_time_});
  state.put("melted", std::vector<std::int64_t>{melted_});
  state.put("sum", std::vector<double>{sum_[0], sum_[1], sum_[2]});
}

void MeltingLog::restore(const State& state) {
  text_ = state.get_text("rows");
  last_time_ = state.get_one<double>("last_time");
  melted_ = state.get_one<std::int64_t>("melted");
  const auto s = state.get<double>("sum");
  for (int a = 0; a < 3; ++a) sum_[a] = s.at(std::size_t(a));
  if (!path_.empty()) write_file_atomically(path_, text_);
}

}  // namespace solvo::melting
