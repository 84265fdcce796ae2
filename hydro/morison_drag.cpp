#include "hydro/morison_drag.h"

#include <algorithm>
#include <cmath>

#include "common/validation.h"

namespace icebond::hydro {

void MorisonOptions::validate() const {
  requireRange("water-density", waterDensity, 1.0, true, 2000.0, true);
  requireRange("drag-coefficient", dragCoefficient, 0.0, true, 10.0, true);
  requireRange("keel-drag-coefficient", keelDragCoefficient, 0.0, true, 20.0, true);
  requireRange("drag-strip-length", stripLength, 0.01, true, 1000.0, true);
  if (!current.allFinite()) throw ParameterError("parameter 'current' is not finite");
}

MorisonDrag::MorisonDrag(const HullProfile& profile, const MorisonOptions& options) : m_options(options) {
  m_options.validate();
  // strips over the whole hull that can get wet: the wetted length is decided per step
  m_strips = profile.strips(m_options.stripLength, profile.top());
  m_keelZ = profile.bottom();
  m_keelArea = M_PI * std::pow(profile.radiusAt(profile.bottom()), 2);
}

Vector6d MorisonDrag::wrench(const HullState& state) {
  const Eigen::Vector3d ref = state.pose.translation();
  const Eigen::Vector3d axis = state.pose.linear().col(2);
  const Eigen::Vector3d v = state.velocity.head<3>();
  const Eigen::Vector3d w = state.velocity.tail<3>();
  const double half = 0.5 * m_options.waterDensity;
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (const HullStrip& s : m_strips) {
    // wetted part of the strip along the axis
    const double z0 = ref.z() + axis.z() * s.zLow, z1 = ref.z() + axis.z() * s.zHigh;
    double lo = s.zLow, hi = s.zHigh;
    if (z0 >= 0 && z1 >= 0) continue;
    if (z1 > 0)
      hi = s.zLow + (s.zHigh - s.zLow) * (-z0) / (z1 - z0);
    else if (z0 > 0)
      lo = s.zLow + (s.zHigh - s.zLow) * (z0) / (z0 - z1);
    const double length = hi - lo;
    if (length <= 0) continue;
    const Eigen::Vector3d arm = axis * (0.5 * (lo + hi));
    const Eigen::Vector3d rel = m_options.current - (v + w.cross(arm));
    const Eigen::Vector3d un = rel - rel.dot(axis) * axis;
    const Eigen::Vector3d f = half * m_options.dragCoefficient * s.diameter * length * un.norm() * un;
    force += f;
    moment += arm.cross(f);
  }
  if (m_options.keelDragCoefficient > 0 && ref.z() + axis.z() * m_keelZ < 0) {
    const Eigen::Vector3d arm = axis * m_keelZ;
    const double ua = (m_options.current - (v + w.cross(arm))).dot(axis);
    const Eigen::Vector3d f = half * m_options.keelDragCoefficient * m_keelArea * std::abs(ua) * ua * axis;
    force += f;
    moment += arm.cross(f);
  }
  m_last << force, moment;
  return m_last;
}

}  // namespace icebond::hydro
