#include "hydro/hydrostatics.h"

#include "common/validation.h"

namespace icebond::hydro {

void WaterProperties::validate() const {
  requireRange("water-density", density, 1.0, true, 2000.0, true);
  requireRange("gravity", gravity, 0.0, true, 100.0, true);
}

Matrix6d buoyancyStiffness(const HullProfile& profile, const WaterProperties& water) {
  const UprightDisplacement d = profile.uprightBelow(0.0);
  const double rg = water.density * water.gravity;
  Matrix6d c = Matrix6d::Zero();
  c(2, 2) = rg * d.waterplaneArea;
  c(3, 3) = c(4, 4) = rg * (d.waterplaneInertia + d.volume * d.centroidZ);
  return c;
}

Matrix6d gravityStiffness(double mass, double zG, double gravity) {
  Matrix6d c = Matrix6d::Zero();
  c(3, 3) = c(4, 4) = -mass * gravity * zG;
  return c;
}

LinearHydrostatics::LinearHydrostatics(const Matrix6d& stiffness, const Vector6d& restForce, std::string label)
    : m_stiffness(stiffness), m_restForce(restForce), m_label(std::move(label)) {}

LinearHydrostatics LinearHydrostatics::fromProfile(const HullProfile& profile, const WaterProperties& water) {
  water.validate();
  Vector6d f0 = Vector6d::Zero();
  f0(2) = water.density * water.gravity * profile.uprightBelow(0.0).volume;
  return LinearHydrostatics(buoyancyStiffness(profile, water), f0);
}

Vector6d LinearHydrostatics::restWrench(const HullState& state) const {
  return m_restForce - m_stiffness * state.position;
}

NonlinearBuoyancy::NonlinearBuoyancy(HullProfile profile, const WaterProperties& water)
    : m_profile(std::move(profile)), m_water(water) {
  m_water.validate();
}

Vector6d NonlinearBuoyancy::wrench(const HullState& state) {
  m_lastVolume = m_profile.submerged(state.pose).volume;
  return restWrench(state);
}

Vector6d NonlinearBuoyancy::restWrench(const HullState& state) const {
  const SubmergedVolume sub = m_profile.submerged(state.pose);
  const Eigen::Vector3d force(0, 0, m_water.density * m_water.gravity * sub.volume);
  const Eigen::Vector3d arm = sub.centroid - state.pose.translation();
  Vector6d w;
  w << force, arm.cross(force);
  return w;
}

}  // namespace icebond::hydro
