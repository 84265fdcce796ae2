#include "hydro/simple_loads.h"

#include "common/validation.h"

namespace icebond::hydro {

ConstantForce::ConstantForce(const Eigen::Vector3d& force, const Eigen::Vector3d& pointInHull,
                             std::string label)
    : m_force(force), m_point(pointInHull), m_label(std::move(label)) {
  if (!force.allFinite() || !pointInHull.allFinite())
    throw ParameterError("constant force: non-finite force or point");
}

Vector6d ConstantForce::restWrench(const HullState& state) const {
  const Eigen::Vector3d arm = state.pose.linear() * m_point;
  Vector6d w;
  w << m_force, arm.cross(m_force);
  return w;
}

void LinearSpringOptions::validate() const {
  for (int k = 0; k < 3; ++k)
    requireNonNegative("spring stiffness " + std::string(1, "xyz"[k]), stiffness(k));
  requireNonNegative("yaw-stiffness", yawStiffness);
  if (!pointInHull.allFinite()) throw ParameterError("spring attachment point is not finite");
}

LinearSpring::LinearSpring(const LinearSpringOptions& options) : m_options(options) { m_options.validate(); }

Vector6d LinearSpring::wrench(const HullState& state) {
  const Vector6d w = restWrench(state);
  m_lastFx = w(0);
  return w;
}

Vector6d LinearSpring::restWrench(const HullState& state) const {
  const Eigen::Vector3d arm = state.pose.linear() * m_options.pointInHull;
  const Eigen::Vector3d p = state.pose.translation() + arm;
  const Eigen::Vector3d f = -m_options.stiffness.cwiseProduct(p - m_options.pointInHull);
  Vector6d w;
  w << f, arm.cross(f);
  w(5) -= m_options.yawStiffness * state.position(5);
  return w;
}

Vector6d LinearQuadraticDamping::wrench(const HullState& s) {
  return -(m_linear * s.velocity) - m_quadratic * s.velocity.cwiseAbs().cwiseProduct(s.velocity);
}

}  // namespace icebond::hydro
