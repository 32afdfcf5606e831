#pragma once
// Minimum-jerk trajectories through via points (Flash & Hogan 1985): the path that passes through the
// knots at the given times and minimizes the integral of |d^3x/dt^3|^2, at rest (zero velocity and
// acceleration) at both ends. The optimum is a piecewise quintic, C^4 at interior knots; the 6 S
// coefficients of S segments solve one linear system per dimension. Used to synthesize demos.
#include <Eigen/Core>

namespace dmp {

/// knots: D x K positions at strictly increasing knot_times_s (K >= 2). Returns D x n positions at
/// sample_times_s (clamped to the knot span). Throws std::invalid_argument for bad sizes or times.
Eigen::MatrixXd minimumJerk(const Eigen::VectorXd& knot_times_s, const Eigen::MatrixXd& knots,
                            const Eigen::VectorXd& sample_times_s);

}  // namespace dmp
