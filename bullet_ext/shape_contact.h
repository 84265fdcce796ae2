#pragma once
// Sphere-vs-Bullet-shape distance queries for ice–body contact (step phase 5).
// Analytic for spheres, boxes and static planes; GJK/EPA (Bullet's own) for every other convex shape.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <LinearMath/btTransform.h>

class btCollisionShape;
class btConvexShape;

namespace icebond::btx {

// Contact of a sphere with a convex (or plane) shape.
struct SphereContact {
  bool touching = false;
  double overlap = 0.0;                               // R - distance(centre, surface) [m], > 0 in contact
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();   // unit, from the shape towards the sphere centre
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    // contact point on the shape surface [m], world
};

// Distance query between a sphere (centre, radius) and one non-compound shape at a world transform.
// Exact (analytic) for btSphereShape, btBoxShape, btStaticPlaneShape, btCylinderShape (X/Y/Z),
// btConeShape (X/Y/Z, the geometric cone without Bullet's margin) and ConeFrustumShape; any other
// btConvexShape goes through Bullet's GJK (separated) / EPA (penetrating), with its collision
// margin part of its surface (accuracy ~1e-6 m in distance, ~1e-4 in the normal).
SphereContact sphereVsShape(const Eigen::Vector3d& centre, double radius, const btCollisionShape& shape,
                            const btTransform& shapeToWorld);

// A shape at a pose with its transforms precomputed, for many queries against one pose (a body's
// leaf shape in one step).
struct PreparedShape {
  const btCollisionShape* shape = nullptr;
  btTransform pose;                                           // shape -> world
  Eigen::Isometry3d toWorld = Eigen::Isometry3d::Identity();  // shape -> world
  Eigen::Isometry3d toLocal = Eigen::Isometry3d::Identity();  // world -> shape
};
PreparedShape prepareShape(const btCollisionShape& shape, const btTransform& shapeToWorld);
SphereContact sphereVsShape(const Eigen::Vector3d& centre, double radius, const PreparedShape& shape);

}  // namespace icebond::btx
