#pragma once
// `solvo calibrate`: the paper's Eq. 5, T = exp(alpha E0) / (theta S^beta), fitted to a
// results table by least squares in log form, ln T = alpha E0 - ln theta - beta ln S, and
// the fit used both ways (section 7: the E0 that gives a wanted dissolution time, or the
// time an E0 gives).
#include <string>
#include <vector>

namespace solvo::app {

/// One row of a results table: a solid of surface area S (m^2) with activation energy E0
/// (J) dissolved in time T (s).
struct Eq5Sample {
  double e0 = 0, area = 0, time = 0;
  std::string where;  ///< "results.csv:12", for errors and residuals
};

/// A fit of Eq. 5: each coefficient with its 95 % confidence half-width (Student's t on the
/// residual degrees of freedom), R^2 of ln T and every row's residual in ln T.
struct Eq5Fit {
  double alpha = 0, alpha_ci = 0;
  double theta = 0, ln_theta_ci = 0;  ///< the interval of ln theta (theta's is asymmetric)
  double beta = 1, beta_ci = 0;
  bool beta_free = true;
  double r2 = 0;
  std::vector<double> residuals;
  /// T for E0 and S.
  double time(double e0, double area) const;
  /// E0 for T and S (Eq. 5 inverted).
  double activation_energy(double time, double area) const;
};

/// Reads the columns activation_energy, surface_area and dissolution_time of a CSV table
/// (other columns ignored; a header row names them). An error names the file, line and
/// column for a missing column, a value that is not a number, or a non-positive S or T.
std::vector<Eq5Sample> read_eq5_samples(const std::string& path);
/// Least squares (Eigen); beta_free false fixes beta = 1 as in the paper. An error when there
/// are no more rows than coefficients or the E0 (or, with beta free, the areas) do not vary.
Eq5Fit fit_eq5(const std::vector<Eq5Sample>& samples, bool beta_free);

struct CalibrateOptions {
  std::string table;  ///< results.csv to fit
  std::string out;    ///< fit JSON to write (table mode)
  std::string fit;    ///< fit JSON to read (prediction mode)
  double time = 0, area = 0, e0 = -1;
  bool fixed_beta = false;  ///< predict with the beta = 1 fit
};
int calibrate(const CalibrateOptions& options);

}  // namespace solvo::app
