#include "hydro/hull_dynamics.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "common/validation.h"

namespace icebond::hydro {

namespace {
Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}
}  // namespace

Matrix6d HullMassProperties::rigidBodyMatrix() const {
  const Eigen::Matrix3d s = skew(centreOfGravity);
  Matrix6d m = Matrix6d::Zero();
  m.topLeftCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
  m.topRightCorner<3, 3>() = -mass * s;
  m.bottomLeftCorner<3, 3>() = mass * s;
  m.bottomRightCorner<3, 3>() = inertiaAboutCentreOfGravity - mass * s * s;
  return m;
}

void HullMassProperties::validate() const {
  requirePositive("hull mass", mass);
  if (!centreOfGravity.allFinite()) throw ParameterError("hull centre of gravity is not finite");
  const Eigen::Matrix3d i = inertiaAboutCentreOfGravity;
  if (!i.allFinite() || (i - i.transpose()).norm() > 1e-9 * i.norm())
    throw ParameterError("hull inertia about the centre of gravity must be finite and symmetric");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(i);
  if (es.eigenvalues().minCoeff() <= 0)
    throw ParameterError(
        "hull inertia about the centre of gravity must be positive definite (smallest eigenvalue " +
        std::to_string(es.eigenvalues().minCoeff()) + " kg m^2)");
}

DofLocks DofLocks::freeOnly(std::initializer_list<int> dofs) {
  DofLocks l;
  l.locked.fill(true);
  for (int d : dofs) {
    if (d < 0 || d > 5) throw ParameterError("DOF index " + std::to_string(d) + " out of range [0, 5]");
    l.locked[d] = false;
  }
  return l;
}

bool DofLocks::any() const {
  for (bool b : locked)
    if (b) return true;
  return false;
}

Eigen::Vector3d eulerAngles(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Matrix3d rotationFromEuler(const Eigen::Vector3d& a) {
  return (Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

HullDynamics::HullDynamics(const HullMassProperties& mass, const Matrix6d& addedMassInfinite,
                           const Eigen::Vector3d& gravity, DofLocks locks)
    : m_mass(mass), m_addedMass(addedMassInfinite), m_gravity(gravity), m_locks(locks) {
  m_mass.validate();
  if (!addedMassInfinite.allFinite()) throw ParameterError("added mass A_inf is not finite");
  m_bodyMass = m_mass.rigidBodyMatrix() + m_addedMass;
  Eigen::SelfAdjointEigenSolver<Matrix6d> es(0.5 * (m_bodyMass + m_bodyMass.transpose()));
  if (es.eigenvalues().minCoeff() <= 0)
    throw ParameterError("hull mass M_rb + A_inf is not positive definite");
  updateDerived();
}

void HullDynamics::setPosition(const Vector6d& x, double time) {
  m_state.time = time;
  m_orientation = Eigen::Quaterniond(rotationFromEuler(x.tail<3>()));
  m_state.pose = Eigen::Isometry3d::Identity();
  m_state.pose.linear() = m_orientation.toRotationMatrix();
  m_state.pose.translation() = x.head<3>();
  m_state.velocity.setZero();
  updateDerived();
  m_state.position.tail<3>() = x.tail<3>();  // keep the given angles exactly (yaw branch)
}

void HullDynamics::setVelocity(const Vector6d& v) {
  m_state.velocity = v;
  for (int i = 0; i < 6; ++i)
    if (m_locks.locked[i]) m_state.velocity(i) = 0.0;
}

void HullDynamics::updateDerived() {
  const Eigen::Vector3d previous = m_state.position.tail<3>();
  m_state.position.head<3>() = m_state.pose.translation();
  Eigen::Vector3d e = eulerAngles(m_state.pose.linear());
  // keep yaw (and roll) continuous across +-pi
  for (int k : {0, 2}) {
    while (e(k) - previous(k) > M_PI) e(k) -= 2 * M_PI;
    while (e(k) - previous(k) < -M_PI) e(k) += 2 * M_PI;
  }
  m_state.position.tail<3>() = e;
}

Matrix6d HullDynamics::massMatrixWorld() const {
  const Eigen::Matrix3d r = m_state.pose.linear();
  Matrix6d t = Matrix6d::Zero();
  t.topLeftCorner<3, 3>() = r;
  t.bottomRightCorner<3, 3>() = r;
  return t * m_bodyMass * t.transpose();
}

Vector6d HullDynamics::weightWrench(const Eigen::Isometry3d& pose) const {
  const Eigen::Vector3d w = m_mass.mass * m_gravity;
  const Eigen::Vector3d arm = pose.linear() * m_mass.centreOfGravity;
  Vector6d out;
  out << w, arm.cross(w);
  return out;
}

void HullDynamics::step(const Vector6d& external, double dt) {
  const Eigen::Matrix3d r = m_state.pose.linear();
  const Eigen::Vector3d rg = r * m_mass.centreOfGravity;
  const Eigen::Vector3d omega = m_state.velocity.tail<3>();
  const Eigen::Matrix3d s = skew(m_mass.centreOfGravity);
  const Eigen::Matrix3d inertiaRef =
      r * (m_mass.inertiaAboutCentreOfGravity - m_mass.mass * s * s) * r.transpose();
  Vector6d bias;
  bias << m_mass.mass * omega.cross(omega.cross(rg)), omega.cross(inertiaRef * omega);
  Vector6d f = external + weightWrench() - bias;
  Matrix6d m = massMatrixWorld();
  for (int i = 0; i < 6; ++i) {
    if (!m_locks.locked[i]) continue;
    m.row(i).setZero();
    m.col(i).setZero();
    m(i, i) = 1.0;
    f(i) = 0.0;
  }
  m_acceleration = m.ldlt().solve(f);
  // semi-implicit Euler: velocity first, then pose with the new velocity
  m_state.velocity += dt * m_acceleration;
  for (int i = 0; i < 6; ++i)
    if (m_locks.locked[i]) m_state.velocity(i) = 0.0;
  m_state.pose.translation() += dt * m_state.velocity.head<3>();
  const Eigen::Vector3d w = m_state.velocity.tail<3>();
  const double angle = w.norm() * dt;
  if (angle > 0) m_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized())) * m_orientation;
  m_orientation.normalize();
  m_state.pose.linear() = m_orientation.toRotationMatrix();
  m_state.time += dt;
  updateDerived();
}

void HullDynamics::saveState(StateWriter& out) const {
  out.tag("hull-dynamics");
  saveHullState(out, m_state);
  out.write(m_orientation);
  out.write(m_acceleration);
}

void HullDynamics::loadState(StateReader& in) {
  in.expectTag("hull-dynamics");
  loadHullState(in, m_state);
  in.read(m_orientation);
  in.read(m_acceleration);
}

}  // namespace icebond::hydro
