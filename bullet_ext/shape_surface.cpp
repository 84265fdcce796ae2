#include "bullet_ext/shape_surface.h"

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btPolyhedralConvexShape.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "bullet_ext/bullet_eigen.h"
#include "bullet_ext/cone_frustum_shape.h"
#include "common/validation.h"

namespace icebond::btx {
namespace {

using hydro::TriangleMesh;

// A child that is a body of revolution about the compound's z axis: its two end circles.
struct RevolutionPiece {
  double z0 = 0.0, r0 = 0.0, z1 = 0.0, r1 = 0.0;  // bottom and top [m]
};

bool onAxisUnrotated(const btTransform& t) {
  const Eigen::Matrix3d d = toEigen(t.getBasis()) - Eigen::Matrix3d::Identity();
  return d.cwiseAbs().maxCoeff() < 1e-12 && std::hypot(t.getOrigin().x(), t.getOrigin().y()) < 1e-12;
}

bool revolutionPiece(const btCollisionShape& shape, const btTransform& t, RevolutionPiece& out) {
  if (!onAxisUnrotated(t)) return false;
  const double zc = t.getOrigin().z();
  if (const auto* f = dynamic_cast<const ConeFrustumShape*>(&shape)) {
    out = {zc - f->halfHeight(), f->bottomRadius(), zc + f->halfHeight(), f->topRadius()};
    return true;
  }
  if (shape.getShapeType() == CYLINDER_SHAPE_PROXYTYPE) {
    const auto& c = static_cast<const btCylinderShape&>(shape);
    if (c.getUpAxis() != 2) return false;
    const btVector3 h = c.getHalfExtentsWithMargin();
    if (h.x() != h.y()) return false;
    out = {zc - h.z(), h.x(), zc + h.z(), h.x()};
    return true;
  }
  return false;
}

// Revolves the meridian (z, r) (r = 0 only at its ends: the axis) about z, appending to `mesh` at
// transform t: outward normals when the meridian runs from the bottom of the axis, outwards, up and back in.
void revolve(const std::vector<Eigen::Vector2d>& meridian, const btTransform& t, int n, TriangleMesh& mesh) {
  std::vector<int> ringStart(meridian.size());
  for (std::size_t m = 0; m < meridian.size(); ++m) {
    ringStart[m] = int(mesh.vertices.size());
    const double z = meridian[m].x(), r = meridian[m].y();
    if (r == 0.0) {
      mesh.vertices.push_back(toEigen(t * btVector3(0.0, 0.0, z)));
      continue;
    }
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * M_PI * k / n;
      mesh.vertices.push_back(toEigen(t * btVector3(r * std::cos(a), r * std::sin(a), z)));
    }
  }
  auto vertex = [&](std::size_t m, int k) { return meridian[m].y() == 0.0 ? ringStart[m] : ringStart[m] + k % n; };
  for (std::size_t m = 0; m + 1 < meridian.size(); ++m)
    for (int k = 0; k < n; ++k) {
      const int a0 = vertex(m, k), a1 = vertex(m, k + 1), b0 = vertex(m + 1, k), b1 = vertex(m + 1, k + 1);
      if (a0 != a1) mesh.triangles.push_back({a0, a1, b1});
      if (b0 != b1) mesh.triangles.push_back({a0, b1, b0});
    }
}

// Joins pieces that touch end to end into meridians and revolves each (at transform t) into `mesh`.
void revolvePieces(std::vector<RevolutionPiece> pieces, const btTransform& t, int n, TriangleMesh& mesh) {
  std::sort(pieces.begin(), pieces.end(), [](const auto& a, const auto& b) { return a.z0 < b.z0; });
  std::size_t i = 0;
  while (i < pieces.size()) {
    std::vector<Eigen::Vector2d> meridian = {{pieces[i].z0, 0.0}, {pieces[i].z0, pieces[i].r0}};
    std::size_t j = i;
    for (;; ++j) {
      const auto& p = pieces[j];
      if (j > i && p.r0 != meridian.back().y()) meridian.emplace_back(p.z0, p.r0);  // a step in radius
      meridian.emplace_back(p.z1, p.r1);
      const double tol = 1e-9 * std::max(1.0, std::abs(p.z1));
      if (j + 1 == pieces.size() || std::abs(pieces[j + 1].z0 - p.z1) > tol) break;
    }
    meridian.emplace_back(pieces[j].z1, 0.0);
    revolve(meridian, t, n, mesh);
    i = j + 1;
  }
}

// Convex hull of points, triangulated with outward normals, appended to `mesh` at transform t.
void appendConvexHull(const std::vector<btVector3>& points, const btTransform& t, TriangleMesh& mesh) {
  btConvexHullComputer hull;
  hull.compute(&points[0].x(), sizeof(btVector3), int(points.size()), 0.0, 0.0);
  if (hull.vertices.size() < 4) throw ParameterError("shape surface: a convex child has fewer than 4 hull vertices");
  const int base = int(mesh.vertices.size());
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int v = 0; v < hull.vertices.size(); ++v) {
    mesh.vertices.push_back(toEigen(t * hull.vertices[v]));
    centre += mesh.vertices.back();
  }
  centre /= double(hull.vertices.size());
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    std::vector<int> ring;
    const btConvexHullComputer::Edge* e = first;
    do {
      ring.push_back(base + e->getSourceVertex());
      e = e->getNextEdgeOfFace();
    } while (e != first);
    for (std::size_t k = 1; k + 1 < ring.size(); ++k) {
      std::array<int, 3> tri = {ring[0], int(ring[k]), int(ring[k + 1])};
      const Eigen::Vector3d& a = mesh.vertices[tri[0]];
      const Eigen::Vector3d normal = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a);
      if (normal.dot(a - centre) < 0.0) std::swap(tri[1], tri[2]);
      mesh.triangles.push_back(tri);
    }
  }
}

void appendConvex(const btConvexShape& shape, const btTransform& t, int n, TriangleMesh& mesh) {
  std::vector<btVector3> points;
  if (const auto* poly = dynamic_cast<const btPolyhedralConvexShape*>(&shape)) {
    for (int v = 0; v < poly->getNumVertices(); ++v) {
      btVector3 p;
      poly->getVertex(v, p);
      points.push_back(p);
    }
  } else {
    // support points over a Fibonacci sphere of directions (the margin included: a sphere is all margin)
    const int count = std::max(64, n * n / 2);
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < count; ++k) {
      const double z = 1.0 - 2.0 * (k + 0.5) / count, r = std::sqrt(1.0 - z * z), a = golden * k;
      points.push_back(shape.localGetSupportingVertex(btVector3(r * std::cos(a), r * std::sin(a), z)));
    }
  }
  appendConvexHull(points, t, mesh);
}

void appendShape(const btCollisionShape& shape, const btTransform& t, int n, TriangleMesh& mesh) {
  if (shape.isCompound()) {
    const auto& compound = static_cast<const btCompoundShape&>(shape);
    std::vector<RevolutionPiece> pieces;
    for (int c = 0; c < compound.getNumChildShapes(); ++c) {
      const btCollisionShape& child = *compound.getChildShape(c);
      const btTransform local = compound.getChildTransform(c);
      RevolutionPiece piece;
      if (revolutionPiece(child, local, piece))
        pieces.push_back(piece);
      else
        appendShape(child, t * local, n, mesh);
    }
    if (!pieces.empty()) revolvePieces(std::move(pieces), t, n, mesh);
    return;
  }
  RevolutionPiece piece;
  if (revolutionPiece(shape, btTransform::getIdentity(), piece)) {
    revolvePieces({piece}, t, n, mesh);
    return;
  }
  if (!shape.isConvex())
    throw ParameterError(std::string("shape surface: shape '") + shape.getName() +
                         "' is neither convex nor a compound of convex shapes");
  appendConvex(static_cast<const btConvexShape&>(shape), t, n, mesh);
}

}  // namespace

hydro::TriangleMesh shapeSurface(const btCollisionShape& shape, int circleSegments) {
  requireRange("shape surface circle segments", circleSegments, 8, true, 4096, true);
  TriangleMesh mesh;
  appendShape(shape, btTransform::getIdentity(), circleSegments, mesh);
  return mesh;
}

double meshArea(const hydro::TriangleMesh& mesh) {
  double a = 0.0;
  for (const auto& t : mesh.triangles)
    a += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
  return a;
}

double meshVolume(const hydro::TriangleMesh& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.triangles)
    v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  return v;
}

}  // namespace icebond::btx
