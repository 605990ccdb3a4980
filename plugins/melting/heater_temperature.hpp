#pragma once
// The heater's temperature in time: a constant, or a table of (time, temperature) pairs
// interpolated linearly between its entries and held at its first and last values before
// and after them. The spatial part (a linear gradient across the pan) is the kernel's
// (melting::HeaterField).
#include <string>
#include <utility>
#include <vector>

namespace solvo::melting {

class TemperatureTable {
 public:
  /// A constant temperature (K, at least 0).
  explicit TemperatureTable(double constant = 0);
  /// Reads "t0 theta0, t1 theta1, ...": times (s) strictly increasing, temperatures (K) at
  /// least 0, at least one entry. Throws solvo::Error naming the entry and `where` (the key's
  /// location in the scene).
  static TemperatureTable parse(const std::string& text, const std::string& where);
  /// theta0(t).
  double at(double t) const;
  /// The lowest and highest temperature the table takes.
  double min() const;
  double max() const;
  const std::vector<std::pair<double, double>>& entries() const { return entries_; }

 private:
  std::vector<std::pair<double, double>> entries_;
};

}  // namespace solvo::melting
