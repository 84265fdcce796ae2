// The hull surface of the VTK snapshots (bullet_ext/shape_surface.h): a closed, outward surface whose
// area and volume equal the analytic ones of the shapes it comes from.
#include <gtest/gtest.h>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <cmath>

#include "bullet_ext/hull_body.h"
#include "bullet_ext/shape_surface.h"
#include "common/validation.h"

using namespace icebond;
using namespace icebond::btx;

namespace {

// Exact area and volume of the solid of revolution of a (z, r) profile: frustum sides, end discs.
void profileAreaVolume(const hydro::HullProfile& p, double& area, double& volume) {
  const auto& s = p.stations();
  area = M_PI * (s.front().radius * s.front().radius + s.back().radius * s.back().radius);
  volume = 0.0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double h = s[i].z - s[i - 1].z, a = s[i - 1].radius, b = s[i].radius;
    area += M_PI * (a + b) * std::hypot(h, b - a);
    volume += M_PI * h * (a * a + a * b + b * b) / 3.0;
  }
}

}  // namespace

// The Arctic Spar's profile (cylinder, 40-degree cone, cylinder) as Bullet builds it, exact frustums:
// the N-gon surface is inscribed in the circles, so its area is low by at most (2 pi / N)^2 / 6 for the
// discs and (pi / N)^2 / 6 for the sides, 0.07 % at N = 96, and its volume by the disc bound. Stated
// tolerance 0.1 % (the issue asks 1 %).
TEST(ShapeSurface, HullProfileAreaAndVolumeAreTheAnalyticOnes) {
  const double kSlope = 1.0 / std::tan(40.0 * M_PI / 180.0);
  const hydro::HullProfile profile({{-204, 18}, {-3, 18}, {4, 18 + 7 * kSlope}, {20, 18 + 7 * kSlope}});
  for (int segments : {0, 48}) {  // exact frustum, and the convex-hull frustum children
    HullShape shape(profile, segments);
    const hydro::TriangleMesh mesh = shapeSurface(shape, 96);
    EXPECT_NO_THROW(hydro::checkClosedMesh(mesh, "hull surface")) << "segments " << segments;
    double area = 0, volume = 0;
    profileAreaVolume(profile, area, volume);
    if (segments == 0) {
      EXPECT_NEAR(meshArea(mesh) / area, 1.0, 1e-3);
      EXPECT_NEAR(meshVolume(mesh) / volume, 1.0, 1e-3);
      EXPECT_EQ(mesh.vertices.size(), 4u * 96u + 2u) << "one ring per station, one centre per end disc";
    } else {
      // the 48-gon hull children stand alone (their end caps meet inside): the volume still adds up,
      // within the polygon's (2 pi / 48)^2 / 6 and the 1 mm margin offset
      EXPECT_NEAR(meshVolume(mesh) / volume, 1.0, 5e-3);
    }
  }
}

// A radius step (a wide cylinder on a narrow one) gets its annulus; separated pieces stay apart.
TEST(ShapeSurface, RadiusStepsGetTheirAnnulus) {
  btCompoundShape compound(false);
  btCylinderShapeZ narrow(btVector3(2, 2, 1)), wide(btVector3(5, 5, 1));
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(0, 0, -1));
  compound.addChildShape(t, &narrow);
  t.setOrigin(btVector3(0, 0, 1));
  compound.addChildShape(t, &wide);
  const hydro::TriangleMesh mesh = shapeSurface(compound, 256);
  EXPECT_NO_THROW(hydro::checkClosedMesh(mesh, "stepped cylinder"));
  // discs pi 2^2 and pi 5^2, annulus pi (5^2 - 2^2), sides 2 pi 2 * 2 and 2 pi 5 * 2
  const double area = M_PI * (4 + 25 + 21) + 2 * M_PI * (2 * 2 + 5 * 2);
  const double volume = M_PI * (4 * 2 + 25 * 2);
  EXPECT_NEAR(meshArea(mesh) / area, 1.0, 2e-4);  // (2 pi / 256)^2 / 6 = 1e-4
  EXPECT_NEAR(meshVolume(mesh) / volume, 1.0, 2e-4);
}

// Other convex shapes: a box exactly, a sphere from its support points within the N-point hull's error.
TEST(ShapeSurface, ConvexShapesThroughTheirHull) {
  btBoxShape box(btVector3(1, 2, 3));
  box.setMargin(0);
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(10, 0, 0));
  btCompoundShape compound(false);
  compound.addChildShape(t, &box);
  const hydro::TriangleMesh b = shapeSurface(compound, 32);
  EXPECT_NO_THROW(hydro::checkClosedMesh(b, "box"));
  EXPECT_NEAR(meshVolume(b), 2 * 4 * 6, 1e-9);
  EXPECT_NEAR(meshArea(b), 2 * (2 * 4 + 4 * 6 + 2 * 6), 1e-9);
  btSphereShape sphere(2.0);
  const hydro::TriangleMesh s = shapeSurface(sphere, 64);  // 2048 support points
  EXPECT_NO_THROW(hydro::checkClosedMesh(s, "sphere"));
  EXPECT_NEAR(meshVolume(s) / (4.0 / 3.0 * M_PI * 8), 1.0, 5e-3);
  EXPECT_THROW(shapeSurface(sphere, 4), ParameterError);
}
