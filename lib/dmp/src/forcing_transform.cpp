#include "dmp/forcing_transform.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dmp {
namespace {

// A unit vector perpendicular to unit vector u: the coordinate axis least aligned with u, orthogonalized.
Eigen::VectorXd anyPerpendicular(const Eigen::VectorXd& u) {
  Eigen::Index axis = 0;
  u.cwiseAbs().minCoeff(&axis);
  Eigen::VectorXd w = Eigen::VectorXd::Unit(u.size(), axis);
  w -= w.dot(u) * u;
  return w.normalized();
}

}  // namespace

Eigen::MatrixXd minimalRotation(const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
  if (from.size() != to.size() || from.size() < 2)
    throw std::invalid_argument("minimalRotation needs two vectors of the same dimension >= 2");
  const Eigen::Index n = from.size();
  const double cos_theta = from.dot(to);
  Eigen::VectorXd w = to - cos_theta * from;
  const double sin_theta = w.norm();
  Eigen::MatrixXd R = Eigen::MatrixXd::Identity(n, n);
  double theta = 0;
  if (sin_theta < 1e-12) {
    if (cos_theta > 0) return R;  // parallel: no turn
    w = anyPerpendicular(from);   // antiparallel: a pi turn in any plane containing `from`
    theta = M_PI;
  } else {
    theta = std::atan2(sin_theta, cos_theta);
    // One more Gram-Schmidt pass: for nearly (anti)parallel directions the subtraction above cancels, and
    // w keeps a component along `from` of relative size eps/sin(theta), which would make R non-orthogonal.
    w -= from.dot(w) * from;
    w.normalize();
  }
  // Rotation by theta in span{from, w}, identity on its orthogonal complement.
  R += std::sin(theta) * (w * from.transpose() - from * w.transpose()) +
       (std::cos(theta) - 1.0) * (from * from.transpose() + w * w.transpose());
  return R;
}

Eigen::Matrix3d uprightRotation(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector2d a = from.head<2>(), b = to.head<2>();
  // Below this horizontal length (of a unit vector) the heading is noise: the direction is vertical.
  constexpr double kNoHeading = 1e-6;
  if (a.norm() < kNoHeading || b.norm() < kNoHeading) return minimalRotation(from, to);
  const double yaw = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // Same heading now: what is left is a tilt about a horizontal axis, far from antiparallel.
  const Eigen::Matrix3d tilt = minimalRotation(turn * from, to);
  return tilt * turn;
}

Eigen::Matrix3d trackFrame(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d n = direction.normalized();
  Eigen::Vector3d e_c = Eigen::Vector3d::UnitZ() - n.z() * n;
  if (e_c.norm() < 1e-9) e_c = Eigen::Vector3d::UnitX() - n.x() * n;  // vertical track: height undefined
  e_c.normalize();
  const Eigen::Vector3d e_b = e_c.cross(n);
  Eigen::Matrix3d R0;
  R0.row(0) = n.transpose();
  R0.row(1) = e_b.transpose();
  R0.row(2) = e_c.transpose();
  return R0;
}

Eigen::Matrix3d shapeScaling(const Eigen::Vector3d& direction, double b, double c) {
  const Eigen::Matrix3d R0 = trackFrame(direction);
  return R0.transpose() * Eigen::Vector3d(1.0, b, c).asDiagonal() * R0;
}

ForcingTransform forcingTransform(Variant variant, const Eigen::VectorXd& demo_start,
                                  const Eigen::VectorXd& demo_goal, const Eigen::VectorXd& start,
                                  const Eigen::VectorXd& goal, double b, double c, bool upright) {
  const Eigen::Index D = demo_start.size();
  if (demo_goal.size() != D || start.size() != D || goal.size() != D)
    throw std::invalid_argument("start and goal must have the skill's dimension " + std::to_string(D));
  if (!std::isfinite(b) || !std::isfinite(c)) throw std::invalid_argument("scale b,c must be finite");
  const bool scaled = b != 1.0 || c != 1.0;
  if (scaled && variant != Variant::modified)
    throw std::invalid_argument(std::string("shape scale b,c needs the modified variant, not ") + toString(variant));
  if (scaled && D != 3) throw std::invalid_argument("shape scale b,c needs 3 dimensions");

  ForcingTransform out;
  out.rotation = Eigen::MatrixXd::Identity(D, D);
  const Eigen::VectorXd demo_delta = demo_goal - demo_start, delta = goal - start;
  if (variant == Variant::classic) {
    out.matrix = Eigen::MatrixXd::Identity(D, D);
    for (Eigen::Index j = 0; j < D; ++j)
      if (std::abs(demo_delta(j)) > kDegenerateDistance_m) out.matrix(j, j) = delta(j) / demo_delta(j);
    return out;
  }
  const double demo_length = demo_delta.norm(), length = delta.norm();
  const bool demo_ok = demo_length > kDegenerateDistance_m, new_ok = length > kDegenerateDistance_m;
  if (demo_ok && new_ok) {
    out.distance_ratio = length / demo_length;
    if (upright && D == 3)
      out.rotation = uprightRotation(demo_delta / demo_length, delta / length);
    else if (D >= 2)
      out.rotation = minimalRotation(demo_delta / demo_length, delta / length);
    if (D == 1 && demo_delta(0) * delta(0) < 0) out.rotation(0, 0) = -1;  // 1-D: only a sign flip
  } else {
    out.warnings.push_back(std::string(demo_ok ? "start == goal in the rollout" : "start == goal in the demo") +
                           ": using R_g = I, s_g = 1");
  }
  out.matrix = out.distance_ratio * out.rotation;
  if (variant == Variant::modified && scaled) {
    Eigen::Vector3d direction;
    if (new_ok) direction = delta / length;
    else if (demo_ok) direction = demo_delta / demo_length;
    if (new_ok || demo_ok) {
      out.matrix = shapeScaling(direction, b, c) * out.matrix;
    } else {
      out.warnings.push_back("start == goal in both demo and rollout: shape scale ignored");
    }
  }
  return out;
}

}  // namespace dmp
