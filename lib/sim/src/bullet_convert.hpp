#pragma once
// Eigen <-> Bullet conversions. Private to lib/sim: no Bullet type leaves this library.
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>

namespace sim::detail {

inline btVector3 toBt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Vector3d toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btMatrix3x3 toBt(const Eigen::Matrix3d& m) {
  return {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
}
inline Eigen::Matrix3d toEigen(const btMatrix3x3& m) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m[r][c];
  return out;
}

inline btTransform toBt(const Eigen::Isometry3d& t) {
  return btTransform(toBt(Eigen::Matrix3d(t.linear())), toBt(Eigen::Vector3d(t.translation())));
}
inline Eigen::Isometry3d toEigen(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = toEigen(t.getBasis());
  out.translation() = toEigen(t.getOrigin());
  return out;
}

inline Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << x, y, z;
  return t;
}

}  // namespace sim::detail
