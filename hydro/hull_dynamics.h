#pragma once
// Rigid-hull 6-DOF equation of motion with the full 6x6 mass (DESIGN.md sections 1 and 4):
//   (M_rb + A_inf) [a_o; alpha] + [m w x (w x r_G); w x (I_o w)] = F_loads + F_weight,
// written for the reference point o (0,0,0 at rest), generalized velocity [v_o; w] in world axes
// (Fossen, "Handbook of Marine Craft Hydrodynamics and Motion Control", 2011, eq. 3.29 and 3.44):
//   M_rb = [ m I   -m [r_G]x ;  m [r_G]x   I_o ],  I_o = I_G - m [r_G]x [r_G]x,
// with r_G and I_o rotated into world axes at the current pose, and A_inf (a hull-fixed matrix)
// rotated the same way. The weight m g acts at the rotated centre of gravity, so the gravity part of
// the pitch/roll restoring (-m g z_G) comes out exactly and is not in the hydrostatic matrix.
// Added-mass Coriolis terms are neglected (motions are small; as in the linear Cummins equation).
// Integration: semi-implicit (symplectic) Euler, as for the particles; orientation as a quaternion.
// Locked DOFs keep their initial position and zero velocity (their rows are removed from the solve).
#include <array>
#include <initializer_list>

#include "hydro/hull_load.h"

namespace icebond::hydro {

struct HullMassProperties {
  double mass = 0.0;                                          // m [kg]
  Eigen::Vector3d centreOfGravity = Eigen::Vector3d::Zero();  // r_G from the reference point, hull frame [m]
  Eigen::Matrix3d inertiaAboutCentreOfGravity = Eigen::Matrix3d::Zero();  // I_G, hull axes [kg m^2]
  // M_rb about the reference point in hull axes [kg, kg m, kg m^2]
  Matrix6d rigidBodyMatrix() const;
  void validate() const;
};

struct DofLocks {
  std::array<bool, 6> locked{};  // true: the DOF is held (surge..yaw)
  static DofLocks none() { return {}; }
  static DofLocks freeOnly(std::initializer_list<int> dofs);
  bool any() const;
};

// Euler angles (roll, pitch, yaw) [rad] of R = Rz(yaw) Ry(pitch) Rx(roll), and back.
Eigen::Vector3d eulerAngles(const Eigen::Matrix3d& rotation);
Eigen::Matrix3d rotationFromEuler(const Eigen::Vector3d& rollPitchYaw);

class HullDynamics {
 public:
  HullDynamics(const HullMassProperties& mass, const Matrix6d& addedMassInfinite,
               const Eigen::Vector3d& gravity, DofLocks locks = {});

  // Generalized position [m, rad] (angles as roll, pitch, yaw); velocity set to zero.
  void setPosition(const Vector6d& position, double time = 0.0);
  void setVelocity(const Vector6d& velocity);
  const HullState& state() const { return m_state; }
  const DofLocks& locks() const { return m_locks; }
  const HullMassProperties& massProperties() const { return m_mass; }
  const Matrix6d& addedMassInfinite() const { return m_addedMass; }

  // (M_rb + A_inf) in world axes at the current pose.
  Matrix6d massMatrixWorld() const;
  // Weight as a wrench about the reference point [N, N m].
  Vector6d weightWrench() const { return weightWrench(m_state.pose); }
  Vector6d weightWrench(const Eigen::Isometry3d& pose) const;  // with the hull at `pose`
  // Advances by dt under the summed external wrench (the weight is added here).
  void step(const Vector6d& externalWrench, double dt);
  const Vector6d& lastAcceleration() const { return m_acceleration; }
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

 private:
  void updateDerived();

  HullMassProperties m_mass;
  Matrix6d m_bodyMass;        // M_rb + A_inf, hull axes
  Matrix6d m_addedMass;       // A_inf, hull axes
  Eigen::Vector3d m_gravity;  // [m/s^2]
  DofLocks m_locks;
  HullState m_state;
  Eigen::Quaterniond m_orientation = Eigen::Quaterniond::Identity();
  Vector6d m_acceleration = Vector6d::Zero();  // [m/s^2, rad/s^2]
};

}  // namespace icebond::hydro
