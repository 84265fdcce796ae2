#pragma once
// A solid cone frustum about the local z axis: radius bottomRadius at z = -halfHeight, topRadius at
// z = +halfHeight (either may be zero: a cone). Bullet has no frustum shape; hull profiles (the
// spar's 40-degree ice cone) need one. Bullet-vs-Bullet collisions use its support function
// (GJK); ice contact uses the exact distance (shape_contact.h).
#include <BulletCollision/CollisionShapes/btConvexInternalShape.h>

namespace icebond::btx {

class ConeFrustumShape : public btConvexInternalShape {
 public:
  ConeFrustumShape(double bottomRadius, double topRadius, double halfHeight);

  double bottomRadius() const { return m_bottomRadius; }  // [m] at z = -halfHeight
  double topRadius() const { return m_topRadius; }        // [m] at z = +halfHeight
  double halfHeight() const { return m_halfHeight; }      // [m]

  btVector3 localGetSupportingVertexWithoutMargin(const btVector3& dir) const override;
  void batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* dirs, btVector3* out,
                                                         int count) const override;
  void calculateLocalInertia(btScalar mass, btVector3& inertia) const override;
  const char* getName() const override { return "ConeFrustum"; }
  void setLocalScaling(const btVector3& scaling) override;
  void getAabb(const btTransform& t, btVector3& aabbMin, btVector3& aabbMax) const override;
  int getNumPreferredPenetrationDirections() const override { return 0; }
  void getPreferredPenetrationDirection(int, btVector3&) const override {}

 private:
  double m_bottomRadius, m_topRadius, m_halfHeight;
};

}  // namespace icebond::btx
