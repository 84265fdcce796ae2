#pragma once
// Sphere-vs-Bullet-shape distance queries for ice–body contact (step phase 5).
// Analytic for spheres, boxes and static planes; GJK/EPA (Bullet's own) for every other convex shape.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <LinearMath/btTransform.h>

#include <vector>

class btCollisionObject;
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

// A shape at a pose with everything a query needs precomputed once (its kind, dimensions and
// transforms), for many queries against one pose: a body's leaf shape in one step. Throws
// std::invalid_argument for a shape ice contact does not support.
struct PreparedShape {
  enum class Kind { Sphere, Box, Plane, Revolved, Convex };
  Kind kind = Kind::Convex;
  const btCollisionShape* shape = nullptr;
  btTransform pose;                                           // shape -> world
  Eigen::Isometry3d toWorld = Eigen::Isometry3d::Identity();  // shape -> world
  Eigen::Isometry3d toLocal = Eigen::Isometry3d::Identity();  // world -> shape
  Eigen::Vector3d halfExtents = Eigen::Vector3d::Zero();      // Box (margin included) [m]
  double sphereRadius = 0.0;                                  // Sphere [m]
  Eigen::Vector3d planeNormal = Eigen::Vector3d::UnitZ();     // Plane: unit normal, world
  double planeOffset = 0.0;                                   // Plane: normal . x on the plane [m]
  // Revolved (cylinder, cone, cone frustum): local axis `up`, section (0,zb)-(rb,zb)-(rt,zt)-(0,zt)
  int up = 2;
  double zb = 0.0, rb = 0.0, zt = 0.0, rt = 0.0;
};
PreparedShape prepareShape(const btCollisionShape& shape, const btTransform& shapeToWorld);
// Signed distance of a point from a prepared plane, positive on its normal's side [m].
inline double planeSignedDistance(const Eigen::Vector3d& p, const PreparedShape& ps) {
  return ps.planeNormal.dot(p) - ps.planeOffset;
}
// True when the sphere cannot touch the shape, by a cheap conservative test that has no false
// positives: for solids of revolution, the centre outside the bounding cylinder by more than the
// radius (1e-9 of it to spare over round-off). False means "ask sphereVsShape". Most candidates of
// a hull's leaves, taken from its bounding box, end here.
bool certainlyApart(const Eigen::Vector3d& centre, double radius, const PreparedShape& ps);
SphereContact sphereVsShape(const Eigen::Vector3d& centre, double radius, const PreparedShape& shape);

// The smallest clearance between any of the spheres and a body's shape (each child of a compound),
// negative where one overlaps it [m]: how a scene places ice a gap from a hull.
double smallestClearance(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii,
                         const btCollisionObject& body);

}  // namespace icebond::btx
