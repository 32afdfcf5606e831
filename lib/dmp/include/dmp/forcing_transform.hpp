#pragma once
// How a variant maps the learned forcing f(s) (reference-demo frame) onto a new start x0 and goal g:
// the transformation system is tau dv/dt = k (g - x) - d v + M f(s), with
//   classic:  M = diag(sigma_j), sigma_j = (g - x0)_j / (g_d - x0_d)_j  (Ijspeert's (g - x0) scaling,
//             with weights normalized by the demo's); sigma_j = 1 where the demo's component is ~0
//   rotation: M = s_g R_g                      (eq. 6-9)
//   modified: M = s_g L(b, c) R_g              (eq. 13),   L(b, c) = R0^T diag(1, b, c) R0  (eq. 12)
// s_g = |g - x0| / |g_d - x0_d|; R_g is the minimal rotation taking n_d onto n (a pi turn about an axis
// perpendicular to n_d when they are antiparallel), or with `upright` (3-D) the turn about world z that takes n_d's
// heading onto n's followed by the minimal tilt (uprightRotation). R0's rows are (n, e_b, e_c): e_c is the
// perpendicular to n closest to world z (height; world x if n is vertical), e_b = e_c x n (width).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "dmp/variant.hpp"

namespace dmp {

/// Start-goal distances below this count as "start == goal" (metres).
inline constexpr double kDegenerateDistance_m = 1e-9;

/// Minimal rotation taking unit vector `from` onto unit vector `to`, any dimension >= 2: a rotation in
/// the plane they span. Orthonormal with det +1. Antiparallel: a pi turn in a plane containing `from`.
Eigen::MatrixXd minimalRotation(const Eigen::VectorXd& from, const Eigen::VectorXd& to);

/// A rotation taking unit 3-D `from` onto unit `to` that keeps world z up: the turn about z between their headings
/// (their directions in the xy plane), then the minimal rotation in the vertical plane of `to`. For nearly opposite
/// headings the minimal rotation's axis is set by the directions' small z parts and may lie in the table plane,
/// turning a demonstration's arc upside down; this one turns it about z. A vertical `from` or `to` (no heading):
/// the minimal rotation.
Eigen::Matrix3d uprightRotation(const Eigen::Vector3d& from, const Eigen::Vector3d& to);

/// L(b, c) for a 3-D start->goal direction `direction` (unit): scales the width and height
/// perpendiculars by b and c, leaves the along-track component alone.
Eigen::Matrix3d shapeScaling(const Eigen::Vector3d& direction, double b, double c);

/// The rows (n, e_b, e_c) of R0 for a unit 3-D direction (see above).
Eigen::Matrix3d trackFrame(const Eigen::Vector3d& direction);

struct ForcingTransform {
  Eigen::MatrixXd matrix;  ///< M, D x D
  double distance_ratio = 1;  ///< s_g (1 for classic)
  Eigen::MatrixXd rotation;   ///< R_g (identity for classic)
  std::vector<std::string> warnings;  ///< fallbacks taken (start == goal, ...)
};

/// M for `variant` taking the demo's (x0_d, g_d) to (x0, g), with shape scale (b, c). Throws
/// std::invalid_argument for a non-unit scale with a variant other than modified or dimension != 3.
ForcingTransform forcingTransform(Variant variant, const Eigen::VectorXd& demo_start,
                                  const Eigen::VectorXd& demo_goal, const Eigen::VectorXd& start,
                                  const Eigen::VectorXd& goal, double b = 1.0, double c = 1.0, bool upright = false);

}  // namespace dmp
