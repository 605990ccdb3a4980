#include "calibrate.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run.hpp"
#include "solvo/atomic_file.hpp"
#include "solvo/parameters.hpp"

namespace solvo::app {

double Eq5Fit::time(double e0, double s) const {
  return std::exp(alpha * e0) / (theta * std::pow(s, beta));
}

double Eq5Fit::activation_energy(double t, double s) const {
  return (std::log(t) + std::log(theta) + beta * std::log(s)) / alpha;
}

namespace {

[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw InputError({{where, what}}, where + ": " + what);
}

/// The cells of a CSV line; a quoted cell ("a, b", quotes doubled inside) is one cell, as
/// solvo sweep writes a parameter that is a YAML block.
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  auto push = [&] {
    const auto a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    cell.clear();
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cell += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      push();
    } else {
      cell += c;
    }
  }
  if (!line.empty()) push();
  return out;
}

}  // namespace

std::vector<Eq5Sample> read_eq5_samples(const std::string& path) {
  std::ifstream in(path);
  if (!in) bad(path, "cannot read the results table");
  std::string line;
  int number = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++number;
    if (!line.empty() && line[0] != '#') header = split_csv(line);
  }
  const char* names[3] = {"activation_energy", "surface_area", "dissolution_time"};
  int column[3];
  for (int k = 0; k < 3; ++k) {
    column[k] = -1;
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == names[k]) column[k] = int(c);
    if (column[k] < 0)
      bad(path + ":" + std::to_string(number),
          std::string("the table has no column '") + names[k] +
              "' (columns needed: activation_energy [J], surface_area [m^2], "
              "dissolution_time [s])");
  }
  std::vector<Eq5Sample> out;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const auto cells = split_csv(line);
    Eq5Sample s;
    s.where = path + ":" + std::to_string(number);
    double* value[3] = {&s.e0, &s.area, &s.time};
    for (int k = 0; k < 3; ++k) {
      const std::string where = s.where + " (" + names[k] + ")";
      if (std::size_t(column[k]) >= cells.size() || cells[std::size_t(column[k])].empty())
        bad(where, std::string("no value for '") + names[k] +
                       "' (a member whose solid did not dissolve cannot be fitted: leave its "
                       "row out)");
      char* end = nullptr;
      const std::string& text = cells[std::size_t(column[k])];
      *value[k] = std::strtod(text.c_str(), &end);
      if (*end != '\0' || !std::isfinite(*value[k]))
        bad(where, "'" + text + "' is not a finite number");
    }
    if (!(s.area > 0)) bad(s.where + " (surface_area)", "the surface area must be positive");
    if (!(s.time > 0))
      bad(s.where + " (dissolution_time)", "the dissolution time must be positive");
    out.push_back(s);
  }
  return out;
}

Eq5Fit fit_eq5(const std::vector<Eq5Sample>& samples, bool beta_free) {
  const int p = beta_free ? 3 : 2;
  const int n = int(samples.size());
  if (n <= p)
    throw InputError({}, fmt::format("calibrate: {} rows for {} coefficients (alpha, theta{}): "
                                     "the fit needs more rows than coefficients",
                                     n, p, beta_free ? ", beta" : ""));
  // ln T = alpha E0 + c - beta ln S, c = -ln theta; with beta = 1, ln T + ln S = alpha E0 + c.
  Eigen::MatrixXd X(n, p);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    const auto& s = samples[std::size_t(i)];
    X(i, 0) = s.e0;
    X(i, 1) = 1;
    if (beta_free) X(i, 2) = -std::log(s.area);
    y(i) = std::log(s.time) + (beta_free ? 0 : std::log(s.area));
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  if (qr.rank() < p)
    throw InputError({}, std::string("calibrate: the rows do not determine the fit: the ") +
                             "activation energies" + (beta_free ? " or the surface areas" : "") +
                             " must take at least two values each");
  const Eigen::VectorXd b = qr.solve(y);
  const Eigen::VectorXd r = y - X * b;
  const double rss = r.squaredNorm();
  const double mean = y.mean();
  const double tss = (y.array() - mean).square().sum();
  const double dof = double(n - p);
  const Eigen::MatrixXd cov = (rss / dof) * (X.transpose() * X).inverse();
  const double t = boost::math::quantile(boost::math::students_t(dof), 0.975);
  Eq5Fit fit;
  fit.beta_free = beta_free;
  fit.alpha = b(0);
  fit.alpha_ci = t * std::sqrt(cov(0, 0));
  fit.theta = std::exp(-b(1));
  fit.ln_theta_ci = t * std::sqrt(cov(1, 1));
  if (beta_free) {
    fit.beta = b(2);
    fit.beta_ci = t * std::sqrt(cov(2, 2));
  }
  fit.r2 = tss > 0 ? 1 - rss / tss : 1;
  fit.residuals.assign(r.data(), r.data() + n);
  return fit;
}

namespace {

nlohmann::json to_json(const Eq5Fit& f, const std::vector<Eq5Sample>& samples) {
  nlohmann::json j{{"alpha", f.alpha},         {"alpha_ci95", f.alpha_ci},
                   {"theta", f.theta},         {"ln_theta_ci95", f.ln_theta_ci},
                   {"beta", f.beta},           {"beta_ci95", f.beta_ci},
                   {"beta_free", f.beta_free}, {"r2", f.r2}};
  for (std::size_t i = 0; i < samples.size(); ++i)
    j["residuals_ln_T"].push_back({{"row", samples[i].where}, {"residual", f.residuals[i]}});
  return j;
}

Eq5Fit from_json(const nlohmann::json& j, const std::string& where) {
  Eq5Fit f;
  try {
    f.alpha = j.at("alpha").get<double>();
    f.theta = j.at("theta").get<double>();
    f.beta = j.at("beta").get<double>();
  } catch (const nlohmann::json::exception& e) {
    bad(where, std::string("not a fit of Eq. 5 written by solvo calibrate: ") + e.what());
  }
  if (!(f.alpha != 0) || !(f.theta > 0)) bad(where, "the fit has alpha = 0 or theta <= 0");
  return f;
}

void print_fit(const Eq5Fit& f) {
  fmt::print(
      "  alpha = {:.6g} +- {:.3g} 1/J, theta = {:.6g} (ln theta +- {:.3g}), beta = {:.6g}{}, "
      "R^2 = {:.5f}\n",
      f.alpha, f.alpha_ci, f.theta, f.ln_theta_ci, f.beta,
      f.beta_free ? fmt::format(" +- {:.3g}", f.beta_ci) : std::string(" (fixed)"), f.r2);
}

}  // namespace

int calibrate(const CalibrateOptions& o) {
  if (!o.fit.empty()) {
    std::ifstream in(o.fit);
    if (!in) bad(o.fit, "cannot read the fit");
    nlohmann::json j;
    try {
      in >> j;
    } catch (const nlohmann::json::exception& e) {
      bad(o.fit, std::string("not JSON: ") + e.what());
    }
    const char* which = o.fixed_beta ? "beta_fixed" : "beta_free";
    if (!j.contains(which)) bad(o.fit, std::string("no '") + which + "' fit in the file");
    const Eq5Fit f = from_json(j[which], o.fit);
    if (!(o.area > 0)) bad("--area", "give the solid's surface area in m^2 (> 0)");
    if (o.e0 >= 0) {
      fmt::print("{:.6g}\n", f.time(o.e0, o.area));
      return exit_ok;
    }
    if (!(o.time > 0)) bad("--time", "give --time T (s, > 0) for the E0 that gives it, or --e0");
    const double e0 = f.activation_energy(o.time, o.area);
    if (!(e0 >= 0))
      bad("--time", fmt::format("no E0 >= 0 gives {} s for this area under the fit (E0 = {:.4g})",
                                o.time, e0));
    fmt::print("{:.6g}\n", e0);
    return exit_ok;
  }
  const auto samples = read_eq5_samples(o.table);
  const Eq5Fit free_fit = fit_eq5(samples, true);
  const Eq5Fit fixed_fit = fit_eq5(samples, false);
  fmt::print("Eq. 5 fitted to {} rows of {}:\n beta free:\n", samples.size(), o.table);
  print_fit(free_fit);
  fmt::print(" beta = 1 (the paper's):\n");
  print_fit(fixed_fit);
  const std::string out = o.out.empty() ? o.table + ".fit.json" : o.out;
  write_file_atomically(out, nlohmann::json{{"table", o.table},
                                            {"beta_free", to_json(free_fit, samples)},
                                            {"beta_fixed", to_json(fixed_fit, samples)}}
                                     .dump(2) +
                                 "\n");
  fmt::print("fit written to {}\n", out);
  return exit_ok;
}

}  // namespace solvo::app
