#include "heater_temperature.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "solvo/error.hpp"

namespace solvo::melting {

TemperatureTable::TemperatureTable(double constant) : entries_{{0.0, constant}} {}

namespace {
std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}
/// The numbers of one entry "t theta", each a whole finite word.
std::vector<double> numbers(const std::string& entry) {
  std::vector<double> out;
  const char* p = entry.c_str();
  while (true) {
    while (*p == ' ' || *p == '\t') ++p;
    if (!*p) break;
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(p, &end);
    if (end == p || errno == ERANGE || !std::isfinite(x) || (*end && *end != ' ' && *end != '\t'))
      return {};
    out.push_back(x);
    p = end;
  }
  return out;
}
}  // namespace

TemperatureTable TemperatureTable::parse(const std::string& text, const std::string& where) {
  TemperatureTable t;
  t.entries_.clear();
  std::size_t begin = 0;
  int index = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find(',', begin);
    if (end == std::string::npos) end = text.size();
    std::string entry = text.substr(begin, end - begin);
    entry.erase(0, entry.find_first_not_of(" \t"));
    entry.erase(entry.find_last_not_of(" \t") + 1);
    const auto v = numbers(entry);
    const std::string which = "entry " + std::to_string(index) + " '" + entry + "'";
    if (v.size() != 2)
      throw Error("melting: temperature_table " + which +
                  " is not a pair 'time temperature' of finite numbers (the table reads "
                  "\"t0 theta0, t1 theta1, ...\") (" +
                  where + ")");
    if (v[1] < 0)
      throw Error("melting: temperature_table " + which + ": the temperature " + number(v[1]) +
                  " K is negative; Eq. 6's theta is at least 0 (" + where + ")");
    if (!t.entries_.empty() && !(v[0] > t.entries_.back().first))
      throw Error("melting: temperature_table " + which +
                  ": times must increase strictly, and this one does not follow " +
                  number(t.entries_.back().first) + " s (" + where + ")");
    t.entries_.emplace_back(v[0], v[1]);
    begin = end + 1;
    ++index;
  }
  return t;
}

double TemperatureTable::at(double time) const {
  if (time <= entries_.front().first) return entries_.front().second;
  if (time >= entries_.back().first) return entries_.back().second;
  const auto hi = std::upper_bound(entries_.begin(), entries_.end(), time,
                                   [](double x, const auto& e) { return x < e.first; });
  const auto lo = hi - 1;
  const double f = (time - lo->first) / (hi->first - lo->first);
  return lo->second + f * (hi->second - lo->second);
}

double TemperatureTable::min() const {
  double m = entries_.front().second;
  for (const auto& e : entries_) m = std::min(m, e.second);
  return m;
}
double TemperatureTable::max() const {
  double m = entries_.front().second;
  for (const auto& e : entries_) m = std::max(m, e.second);
  return m;
}

}  // namespace solvo::melting
