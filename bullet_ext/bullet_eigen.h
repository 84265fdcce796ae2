#pragma once
// Conversions between Bullet (btScalar = double) and Eigen types.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

static_assert(sizeof(btScalar) == 8, "IceBond needs Bullet in double precision (pkg-config bullet-float64)");

namespace icebond::btx {

inline Eigen::Vector3d toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline btVector3 toBullet(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Quaterniond toEigen(const btQuaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }
inline btQuaternion toBullet(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }
inline Eigen::Matrix3d toEigen(const btMatrix3x3& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}
inline Eigen::Isometry3d toEigen(const btTransform& t) {
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.linear() = toEigen(t.getBasis());
  r.translation() = toEigen(t.getOrigin());
  return r;
}
inline btTransform toBullet(const Eigen::Isometry3d& t) {
  btMatrix3x3 b;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) b[i][j] = t.linear()(i, j);
  return btTransform(b, toBullet(Eigen::Vector3d(t.translation())));
}

}  // namespace icebond::btx
