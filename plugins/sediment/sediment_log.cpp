#include "sediment_log.hpp"

#include <cmath>
#include <cstdio>

#include "solvo/atomic_file.hpp"

namespace solvo::sediment {

SedimentLog::SedimentLog(std::string path)
    : path_(std::move(path)),
      text_(
          "time_s,solid_kg,suspended_kg,deposited_kg,total_kg,initial_kg,solid_particles,"
          "suspended_particles,deposited_particles\n") {}

void SedimentLog::record(double time, const Balance& b, std::int64_t initial,
                         int quantum_exponent) {
  if (path_.empty()) return;
  const auto kg = [&](std::int64_t q) { return std::ldexp(double(q), quantum_exponent); };
  char row[512];
  std::snprintf(row, sizeof row, "%.9g,%.17g,%.17g,%.17g,%.17g,%.17g,%lld,%lld,%lld\n", time,
                kg(b.solid), kg(b.suspended), kg(b.deposited), kg(b.total()), kg(initial),
                static_cast<long long>(b.solid_count), static_cast<long long>(b.suspended_count),
                static_cast<long long>(b.deposited_count));
  text_ += row;
  write_file_atomically(path_, text_);
}

void SedimentLog::save(State& state) const {
  state.put_text("rows", text_);
}

void SedimentLog::restore(const State& state) {
  text_ = state.get_text("rows");
  if (!path_.empty()) write_file_atomically(path_, text_);
}

}  // namespace solvo::sediment
