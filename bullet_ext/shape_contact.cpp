#include "bullet_ext/shape_contact.h"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConeShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "bullet_ext/bullet_eigen.h"
#include "bullet_ext/cone_frustum_shape.h"

namespace icebond::btx {
namespace {

SphereContact fromSignedDistance(double signedDistance, double radius, const Eigen::Vector3d& normal,
                                 const Eigen::Vector3d& surfacePoint) {
  SphereContact c;
  c.overlap = radius - signedDistance;
  c.touching = c.overlap > 0.0;
  c.normal = normal;
  c.point = surfacePoint;
  return c;
}

SphereContact vsBox(const Eigen::Vector3d& centre, double radius, const PreparedShape& ps) {
  const Eigen::Isometry3d& t = ps.toWorld;
  const Eigen::Vector3d local = ps.toLocal * centre;
  const Eigen::Vector3d& h = ps.halfExtents;
  const Eigen::Vector3d clamped = local.cwiseMax(-h).cwiseMin(h);
  const Eigen::Vector3d d = local - clamped;
  const double dist = d.norm();
  if (dist > 0.0) return fromSignedDistance(dist, radius, t.linear() * (d / dist), t * clamped);
  // centre inside: leave through the nearest face
  int axis = 0;
  double best = 1e300;
  double sign = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double toPlus = h[a] - local[a], toMinus = h[a] + local[a];
    if (toPlus < best) { best = toPlus; axis = a; sign = 1.0; }
    if (toMinus < best) { best = toMinus; axis = a; sign = -1.0; }
  }
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[axis] = sign;
  Eigen::Vector3d surface = local;
  surface[axis] = sign * h[axis];
  return fromSignedDistance(-best, radius, t.linear() * n, t * surface);
}

SphereContact vsPlane(const Eigen::Vector3d& centre, double radius, const PreparedShape& ps) {
  const double dist = planeSignedDistance(centre, ps);
  return fromSignedDistance(dist, radius, ps.planeNormal, centre - dist * ps.planeNormal);
}

// Solid of revolution about local axis `up` whose half-section in (rho, z) is the convex polygon
// (0, zb) (rb, zb) (rt, zt) (0, zt): cylinders, cones and cone frustums. Exact distance.
SphereContact vsRevolved(const Eigen::Vector3d& centre, double radius, const PreparedShape& ps) {
  const int up = ps.up;
  const double zb = ps.zb, rb = ps.rb, zt = ps.zt, rt = ps.rt;
  const Eigen::Isometry3d& t = ps.toWorld;
  const Eigen::Vector3d local = ps.toLocal * centre;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  axis[up] = 1.0;
  const double z = local[up];
  Eigen::Vector3d radial = local - z * axis;
  const double rho = radial.norm();
  Eigen::Vector3d eRho = Eigen::Vector3d::Zero();
  if (rho > 0.0) eRho = radial / rho;
  else eRho[(up + 1) % 3] = 1.0;
  const Eigen::Vector2d p(rho, z);
  const Eigen::Vector2d v[4] = {{0.0, zb}, {rb, zb}, {rt, zt}, {0.0, zt}};
  // nearest point on the three surface edges (the axis edge is inside the solid)
  double best = 1e300;
  Eigen::Vector2d q = v[0], outward(0, -1);
  bool inside = true;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d a = v[k], b = v[(k + 1) % 4], e = b - a;
    if (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()) < 0.0) inside = false;  // CCW polygon
    if (k == 3) break;
    const double len2 = e.squaredNorm();
    if (len2 == 0.0) continue;
    const double s = std::clamp((p - a).dot(e) / len2, 0.0, 1.0);
    const Eigen::Vector2d c = a + s * e;
    const double d = (p - c).norm();
    if (d < best) {
      best = d;
      q = c;
      outward = Eigen::Vector2d(e.y(), -e.x()).normalized();
    }
  }
  Eigen::Vector2d n2;
  double signedDistance;
  if (!inside && best > 0.0) {
    n2 = (p - q) / best;
    signedDistance = best;
  } else {
    n2 = best > 0.0 ? Eigen::Vector2d((q - p) / best) : outward;
    signedDistance = -best;
  }
  const Eigen::Vector3d n3 = n2.x() * eRho + n2.y() * axis;
  const Eigen::Vector3d q3 = q.x() * eRho + q.y() * axis;
  return fromSignedDistance(signedDistance, radius, t.linear() * n3, t * q3);
}

SphereContact vsConvex(const Eigen::Vector3d& centre, double radius, const btConvexShape& convex,
                       const btTransform& tr) {
  // the sphere is a point with margin = radius: GJK gives the distance between the centre and the
  // convex surface (margin included), EPA the penetration when the centre is inside
  btSphereShape sphere(radius);
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&sphere, &convex, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA.setIdentity();
  input.m_transformA.setOrigin(toBullet(centre));
  input.m_transformB = tr;
  btPointCollector out;
  gjk.getClosestPoints(input, out, nullptr, false);
  SphereContact c;
  if (!out.m_hasResult) return c;
  // out: distance between the sphere surface and the shape surface; normal on B towards A
  const Eigen::Vector3d n = toEigen(out.m_normalOnBInWorld).normalized();
  return fromSignedDistance(double(out.m_distance) + radius, radius, n, toEigen(out.m_pointInWorld));
}

}  // namespace

PreparedShape prepareShape(const btCollisionShape& shape, const btTransform& shapeToWorld) {
  PreparedShape p;
  p.shape = &shape;
  p.pose = shapeToWorld;
  p.toWorld = toEigen(shapeToWorld);
  p.toLocal = p.toWorld.inverse(Eigen::Isometry);
  auto revolved = [&p](int up, double zb, double rb, double zt, double rt) {
    p.kind = PreparedShape::Kind::Revolved;
    p.up = up;
    p.zb = zb; p.rb = rb; p.zt = zt; p.rt = rt;
  };
  switch (shape.getShapeType()) {
    case SPHERE_SHAPE_PROXYTYPE:
      p.kind = PreparedShape::Kind::Sphere;
      p.sphereRadius = static_cast<const btSphereShape&>(shape).getRadius();
      break;
    case BOX_SHAPE_PROXYTYPE:
      p.kind = PreparedShape::Kind::Box;
      p.halfExtents = toEigen(static_cast<const btBoxShape&>(shape).getHalfExtentsWithMargin());
      break;
    case CYLINDER_SHAPE_PROXYTYPE: {
      const auto& c = static_cast<const btCylinderShape&>(shape);
      const int up = c.getUpAxis();
      const double h = c.getHalfExtentsWithMargin()[up];
      revolved(up, -h, c.getRadius(), h, c.getRadius());
      break;
    }
    case CONE_SHAPE_PROXYTYPE: {
      // the geometric cone (apex at +height/2); Bullet's collision margin is not added
      const auto& c = static_cast<const btConeShape&>(shape);
      const double h = 0.5 * c.getHeight();
      revolved(c.getConeUpIndex(), -h, c.getRadius(), h, 0.0);
      break;
    }
    case STATIC_PLANE_PROXYTYPE: {
      const auto& plane = static_cast<const btStaticPlaneShape&>(shape);
      const Eigen::Vector3d localNormal = toEigen(plane.getPlaneNormal()).normalized();
      p.kind = PreparedShape::Kind::Plane;
      p.planeNormal = p.toWorld.linear() * localNormal;
      p.planeOffset = p.planeNormal.dot(p.toWorld * (plane.getPlaneConstant() * localNormal));
      break;
    }
    default:
      if (const auto* f = dynamic_cast<const ConeFrustumShape*>(&shape)) {
        revolved(2, -f->halfHeight(), f->bottomRadius(), f->halfHeight(), f->topRadius());
      } else if (shape.isConvex()) {
        p.kind = PreparedShape::Kind::Convex;
      } else {
        throw std::invalid_argument(std::string("ice contact: unsupported Bullet shape '") + shape.getName() +
                                    "' (use convex shapes, compounds of them, or static planes)");
      }
  }
  return p;
}

SphereContact sphereVsShape(const Eigen::Vector3d& centre, double radius, const btCollisionShape& shape,
                            const btTransform& shapeToWorld) {
  return sphereVsShape(centre, radius, prepareShape(shape, shapeToWorld));
}

bool certainlyApart(const Eigen::Vector3d& centre, double radius, const PreparedShape& ps) {
  if (ps.kind != PreparedShape::Kind::Revolved) return false;
  // outside the bounding cylinder by more than the radius, with a margin far above round-off
  const Eigen::Vector3d local = ps.toLocal * centre;
  const double z = local[ps.up];
  const double x = local[(ps.up + 1) % 3], y = local[(ps.up + 2) % 3];
  const double apart = radius * (1.0 + 1e-9), reach = apart + std::max(ps.rb, ps.rt);
  return z > ps.zt + apart || z < ps.zb - apart || x * x + y * y > reach * reach;
}

SphereContact sphereVsShape(const Eigen::Vector3d& centre, double radius, const PreparedShape& ps) {
  switch (ps.kind) {
    case PreparedShape::Kind::Sphere: {
      const Eigen::Vector3d c = ps.toWorld.translation();
      const Eigen::Vector3d d = centre - c;
      const double dist = d.norm();
      const Eigen::Vector3d n = dist > 0 ? Eigen::Vector3d(d / dist) : Eigen::Vector3d::UnitZ();
      return fromSignedDistance(dist - ps.sphereRadius, radius, n, c + ps.sphereRadius * n);
    }
    case PreparedShape::Kind::Box:
      return vsBox(centre, radius, ps);
    case PreparedShape::Kind::Plane:
      return vsPlane(centre, radius, ps);
    case PreparedShape::Kind::Revolved:
      return vsRevolved(centre, radius, ps);
    case PreparedShape::Kind::Convex:
      break;
  }
  return vsConvex(centre, radius, static_cast<const btConvexShape&>(*ps.shape), ps.pose);
}

double smallestClearance(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii,
                         const btCollisionObject& body) {
  const btCollisionShape& shape = *body.getCollisionShape();
  double clearance = 1e300;
  auto against = [&](const btCollisionShape& part, const btTransform& pose) {
    for (std::size_t i = 0; i < centres.size(); ++i)
      clearance = std::min(clearance, -sphereVsShape(centres[i], radii[i], part, pose).overlap);
  };
  if (shape.isCompound()) {
    const auto& compound = static_cast<const btCompoundShape&>(shape);
    for (int c = 0; c < compound.getNumChildShapes(); ++c)
      against(*compound.getChildShape(c), body.getWorldTransform() * compound.getChildTransform(c));
  } else {
    against(shape, body.getWorldTransform());
  }
  return clearance;
}

}  // namespace icebond::btx
