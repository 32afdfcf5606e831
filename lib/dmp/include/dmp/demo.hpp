#pragma once
// Demonstrations: CSV in, smoothed positions and their first two derivatives out.
// CSV (docs/architecture.md): a header row whose first column is `t` (s), then one column per dimension (m); any
// sample rate. Non-uniform time is resampled (linearly) onto a uniform grid with the same sample count.
// Derivatives come from a Savitzky-Golay filter (local least-squares polynomial, degree 3 by default,
// window in seconds): noise-robust, unlike raw finite differences. Windows at the ends are shifted
// inwards, so every sample has a full-size fit.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace dmp {

struct Demo {
  std::string source;                ///< file path, for messages and reports
  std::vector<std::string> columns;  ///< dimension names (the header without `t`)
  Eigen::VectorXd t_s;               ///< strictly increasing
  Eigen::MatrixXd position;          ///< D x n, metres
};

/// Throws common::InputError naming the file, line and column for: missing `t`, fewer than 2
/// columns, ragged rows, non-numbers, NaN/Inf, non-increasing time, fewer than 3 rows.
Demo readDemoCsv(const std::string& path);
Demo parseDemoCsv(const std::string& text, const std::string& source);
/// CSV text with full round-trip precision.
std::string formatDemoCsv(const Demo& demo);

struct SmoothingOptions {
  double window_s = 0;  ///< Savitzky-Golay window length; 0 = auto (5 % of the duration, >= 2 deg + 1 samples)
  int degree = 3;
};

struct PreparedDemo {
  std::string source;
  Eigen::VectorXd t_s;  ///< uniform, from 0
  double dt_s = 0, duration_s = 0;
  Eigen::MatrixXd position, velocity, acceleration;  ///< D x n, smoothed
  Eigen::VectorXd raw_t_s;                          ///< original times, shifted to start at 0
  Eigen::MatrixXd raw_position;                     ///< original samples
  Eigen::VectorXd start, goal;                      ///< smoothed first and last samples
  double window_s = 0;                              ///< window actually used
};

PreparedDemo prepareDemo(const Demo& demo, const SmoothingOptions& options = {});

}  // namespace dmp
