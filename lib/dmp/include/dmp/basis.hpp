#pragma once
// Gaussian basis functions of the phase s (paper eq. 5, with s in place of x; docs/architecture.md):
//   psi_i(s) = exp(-h_i (s - c_i)^2),   phi_i(s) = psi_i(s) / sum_j psi_j(s).
// Centers are evenly spaced in time, c_i = exp(-alpha * i / (N - 1)), so they are geometric in phase.
// Widths come from the spacing: h_i = -ln(overlap) / (c_{i+1} - c_i)^2, i.e. psi_i falls to `overlap`
// at its neighbour's center (the last basis copies its neighbour's width).
//
// Evaluation is exact to machine precision but not O(N): for each Voronoi cell of the centers we
// precompute the window of bases whose exponent can come within a cutoff (default 40) of the cell's
// own basis (exp(-40) = 4e-18 relative); the others are dropped. Exponents are shifted by their
// minimum before exp(), so phi stays finite even when every psi underflows (s -> 0 during run-on).
#include <Eigen/Core>
#include <vector>

namespace dmp {

/// The static description of a basis (part of the skill file).
struct BasisSpec {
  Eigen::VectorXd centers;  ///< strictly decreasing, in (0, 1]
  Eigen::VectorXd widths;   ///< h_i > 0
  int size() const { return static_cast<int>(centers.size()); }
};

/// Centers evenly spaced in time over [0, tau], widths from the spacing. Throws std::invalid_argument
/// for count < 2, alpha <= 0 or overlap outside (0, 1).
BasisSpec makeBasis(int count, double alpha, double overlap = 0.5);

/// Throws std::invalid_argument describing the first violated condition (sizes, order, range).
void checkBasis(const BasisSpec& basis);

/// The active bases at one phase: phi_i for i in [first, first + count), zero elsewhere.
struct BasisWindow {
  int first = 0;
  int count = 0;
};

/// exp(-40) = 4e-18: the windowed sum equals the full one to machine precision.
inline constexpr double kDefaultExponentCutoff = 40.0;

/// Normalized activations, evaluated without allocation. Built once per skill (allocates there).
class BasisEvaluator {
 public:
  BasisEvaluator() = default;
  /// Bases whose exponent can exceed the cell owner's by more than `exponent_cutoff` anywhere in the
  /// cell are dropped from its window (their terms are below exp(-cutoff) of the owner's).
  explicit BasisEvaluator(const BasisSpec& basis, double exponent_cutoff = kDefaultExponentCutoff);

  /// Writes phi_first .. phi_{first+count-1} to `phi` (capacity >= maxWindow()). s >= 0.
  BasisWindow evaluate(double s, double* phi) const;
  int maxWindow() const { return max_window_; }
  int size() const { return static_cast<int>(centers_.size()); }

  /// The Voronoi cell of the centers that contains s (binary search).
  int cellOf(double s) const;
  /// Same, walking from `hint`: O(1) when s moves by less than a cell between calls (a rollout).
  int cellOf(double s, int hint) const {
    // The same cell as the binary search: cell i is the first whose lower bound is below s.
    const int last = size() - 1;
    int i = hint < 0 ? 0 : hint > last ? last : hint;
    while (i > 0 && !(s <= cell_upper_[i])) --i;
    while (i < last && !(s > cell_upper_[i + 1])) ++i;
    return i;
  }
  /// The bases that matter anywhere in `cell` (exponent within the cutoff of the cell owner's).
  BasisWindow cellWindow(int cell) const { return {first_[cell], count_[cell]}; }
  /// How far any basis's exponent can fall below the cell owner's within `cell` (>= 0). Small for
  /// makeBasis() bases; a basis file with very uneven widths can make it large.
  double cellLead(int cell) const { return lead_[cell]; }
  const double* centers() const { return centers_.data(); }
  const double* widths() const { return widths_.data(); }

 private:
  std::vector<double> centers_, widths_, cell_upper_;  // cell i covers (cell_upper_[i+1], cell_upper_[i]]
  std::vector<int> first_, count_;
  std::vector<double> lead_;
  int max_window_ = 0;
};

}  // namespace dmp
