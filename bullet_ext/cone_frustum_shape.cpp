#include "bullet_ext/cone_frustum_shape.h"

#include <algorithm>
#include <cmath>

#include "common/validation.h"

namespace icebond::btx {

ConeFrustumShape::ConeFrustumShape(double bottomRadius, double topRadius, double halfHeight)
    : m_bottomRadius(bottomRadius), m_topRadius(topRadius), m_halfHeight(halfHeight) {
  requireNonNegative("cone frustum bottom radius", bottomRadius);
  requireNonNegative("cone frustum top radius", topRadius);
  requirePositive("cone frustum half height", halfHeight);
  if (bottomRadius <= 0 && topRadius <= 0) throw ParameterError("cone frustum: both radii are zero");
  m_shapeType = CUSTOM_CONVEX_SHAPE_TYPE;
  setMargin(0.0);  // the frustum is exact; no rounding
}

btVector3 ConeFrustumShape::localGetSupportingVertexWithoutMargin(const btVector3& d) const {
  // the support point is on one of the two rims: z e_z + r d_perp / |d_perp|
  const double perp = std::sqrt(d.x() * d.x() + d.y() * d.y());
  const double ux = perp > 0 ? d.x() / perp : 1.0, uy = perp > 0 ? d.y() / perp : 0.0;
  const double top = m_halfHeight * d.z() + m_topRadius * perp;
  const double bottom = -m_halfHeight * d.z() + m_bottomRadius * perp;
  return top >= bottom ? btVector3(m_topRadius * ux, m_topRadius * uy, m_halfHeight)
                       : btVector3(m_bottomRadius * ux, m_bottomRadius * uy, -m_halfHeight);
}

void ConeFrustumShape::batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* dirs, btVector3* out,
                                                                         int count) const {
  for (int k = 0; k < count; ++k) out[k] = localGetSupportingVertexWithoutMargin(dirs[k]);
}

void ConeFrustumShape::calculateLocalInertia(btScalar mass, btVector3& inertia) const {
  // solid frustum, exact: integrate discs r(z) linear in z
  const double a = m_bottomRadius, b = m_topRadius, h = 2 * m_halfHeight;
  const double vol = M_PI * h / 3.0 * (a * a + a * b + b * b);
  const double rho = mass / vol;
  // I_zz = rho pi/10 h (a^5 - b^5)/(a - b) (limit for a = b: rho pi h a^4 / 2)
  const double r5 = std::abs(a - b) > 1e-12 ? (std::pow(a, 5) - std::pow(b, 5)) / (a - b) : 5 * std::pow(a, 4);
  const double izz = rho * M_PI / 10.0 * h * r5;
  // I_xx about the centroid: numerically integrate discs (dI = dm (r^2/4 + z^2))
  const int n = 200;
  double m = 0, mz = 0, ixx = 0;
  for (int k = 0; k < n; ++k) {
    const double z = -m_halfHeight + (k + 0.5) * h / n;
    const double r = a + (b - a) * (k + 0.5) / n;
    const double dm = rho * M_PI * r * r * h / n;
    m += dm;
    mz += dm * z;
    ixx += dm * (r * r / 4.0 + z * z);
  }
  const double zc = mz / m;
  ixx -= m * zc * zc;
  inertia.setValue(ixx, ixx, izz);
}

void ConeFrustumShape::setLocalScaling(const btVector3& scaling) {
  if ((scaling - btVector3(1, 1, 1)).length2() > 1e-24)
    throw ParameterError("ConeFrustumShape does not support local scaling");
}

void ConeFrustumShape::getAabb(const btTransform& t, btVector3& aabbMin, btVector3& aabbMax) const {
  // exact: the AABB of the two rim circles
  aabbMin.setValue(1e300, 1e300, 1e300);
  aabbMax.setValue(-1e300, -1e300, -1e300);
  const btMatrix3x3& basis = t.getBasis();
  const btVector3 axis = basis.getColumn(2);
  for (int rim = 0; rim < 2; ++rim) {
    const double r = rim ? m_topRadius : m_bottomRadius;
    const btVector3 c = t.getOrigin() + axis * (rim ? m_halfHeight : -m_halfHeight);
    for (int d = 0; d < 3; ++d) {
      // a circle of radius r with normal `axis` extends r sqrt(1 - axis_d^2) along world axis d
      const double e = r * std::sqrt(std::max(0.0, 1.0 - axis[d] * axis[d])) + getMargin();
      aabbMin[d] = std::min(aabbMin[d], c[d] - e);
      aabbMax[d] = std::max(aabbMax[d], c[d] + e);
    }
  }
}

}  // namespace icebond::btx
