// The Bullet-facing hull: collision shape of the profile, pose/velocity written back to Bullet,
// a free-decay period through IceWorld's step, and the ice wrench moved to the reference point.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "bullet_ext/bullet_eigen.h"
#include "bullet_ext/hull_body.h"
#include "bullet_ext/ice_world.h"
#include "bullet_ext/shape_contact.h"
#include "hydro/added_mass.h"
#include "hydro/decay_analysis.h"
#include "hydro/hydrostatics.h"

using namespace icebond;
using namespace icebond::btx;

namespace {

const double kSlope = 1.0 / std::tan(40.0 * M_PI / 180.0);  // dr/dz of a 40 deg cone

// cylinder R = 18 m from -60 m to -3 m, 40 deg cone to +4 m, cylinder to +10 m
hydro::HullProfile coneProfile() {
  const double rTop = 18.0 + 7.0 * kSlope;
  return hydro::HullProfile({{-60.0, 18.0}, {-3.0, 18.0}, {4.0, rTop}, {10.0, rTop}});
}

hydro::HullMassProperties floatingMass(const hydro::HullProfile& p, double zG, double rho) {
  hydro::HullMassProperties m;
  m.mass = rho * p.uprightBelow().volume;
  m.centreOfGravity = {0, 0, zG};
  m.inertiaAboutCentreOfGravity = Eigen::Vector3d(m.mass * 400, m.mass * 400, m.mass * 200).asDiagonal();
  return m;
}

}  // namespace

// The compound's children reproduce the profile: a sphere placed 0.3 m outside the cone surface
// (along its normal) with radius 0.5 m overlaps by 0.2 m, within 1e-6 m for the exact frustum
// (segments = 0) and 1 cm for the 128-gon convex hull, normal within 1e-6 / 0.01; the same on the cylinder.
TEST(HullShape, ConeAndCylinderSurfaces) {
  for (int segments : {0, 128}) {
    const double tol = segments == 0 ? 1e-6 : 0.01;
    const hydro::HullProfile p = coneProfile();
    HullShape shape(p, segments);
    ASSERT_EQ(shape.getNumChildShapes(), 3);
    btTransform id;
    id.setIdentity();
    btVector3 lo, hi;
    shape.getAabb(id, lo, hi);
    EXPECT_NEAR(hi.z(), 10.0, 0.1);
    EXPECT_NEAR(lo.z(), -60.0, 0.1);
    EXPECT_NEAR(hi.x(), p.maxRadius(), 0.1);
    const double n = std::sqrt(1 + kSlope * kSlope);
    for (double z : {-2.0, 0.0, 2.5}) {
      for (double angle : {0.0, 0.7, 2.0}) {
        const double rho = p.radiusAt(z) + 0.3 * n;  // 0.3 m from the cone line in the (r, z) plane
        const Eigen::Vector3d centre(rho * std::cos(angle), rho * std::sin(angle), z);
        // closest-point offset along the normal is also 0.3 m, so the nearest surface point is on the cone
        SphereContact best;
        for (int c = 0; c < shape.getNumChildShapes(); ++c) {
          const SphereContact sc =
              sphereVsShape(centre, 0.5, *shape.getChildShape(c), shape.getChildTransform(c));
          if (sc.touching && sc.overlap > best.overlap) best = sc;
        }
        ASSERT_TRUE(best.touching) << "z " << z << " angle " << angle;
        EXPECT_NEAR(best.overlap, 0.2, tol) << "z " << z << " angle " << angle << " segments " << segments;
        const Eigen::Vector3d expectedNormal(std::cos(angle) / n, std::sin(angle) / n, -kSlope / n);
        EXPECT_LT((best.normal - expectedNormal).norm(), tol) << "z " << z << " angle " << angle;
      }
    }
    const SphereContact cyl =
        sphereVsShape({18.3, 0, -30}, 0.5, *shape.getChildShape(0), shape.getChildTransform(0));
    ASSERT_TRUE(cyl.touching);
    EXPECT_NEAR(cyl.overlap, 0.2, 1e-6);
  }
}

// Heave free decay run by IceWorld::step: period 2 pi sqrt((M + A33)/(rho g A_wp)) within 1 %, and the
// Bullet body carries the integrated pose and velocity after every step.
TEST(HullBody, HeaveDecayThroughIceWorld) {
  IceWorldConfig wc;
  wc.timeStep = 0.01;
  IceWorld world(wc);
  const hydro::WaterProperties water;
  HullBodyDef def;
  def.profile = coneProfile();
  def.mass = floatingMass(def.profile, -30.0, water.density);
  def.addedMassInfinite = hydro::stripTheoryAddedMass(def.profile, water.density);
  def.initialPosition(2) = 0.1;
  const ice::Material steel = ice::defaultSteel();
  def.iceMaterial = &steel;
  HullBody& hull = HullBody::create(world, def);
  hull.addLoad(std::make_unique<hydro::LinearHydrostatics>(
      hydro::LinearHydrostatics::fromProfile(def.profile, water)));
  const hydro::UprightDisplacement d = def.profile.uprightBelow();
  const double expected = 2 * M_PI *
                          std::sqrt((def.mass.mass + def.addedMassInfinite(2, 2)) /
                                    (water.density * water.gravity * d.waterplaneArea));
  std::vector<double> t, z;
  const long steps = std::lround(5 * expected / wc.timeStep);
  for (long k = 0; k < steps; ++k) {
    world.step();
    const hydro::HullState& s = hull.state();
    const btTransform& bt = hull.body().getWorldTransform();
    ASSERT_LT((toEigen(bt.getOrigin()) - s.pose.translation()).norm(), 1e-12);
    ASSERT_LT((toEigen(bt.getBasis()) - s.pose.linear()).norm(), 1e-12);
    ASSERT_NEAR(hull.body().getLinearVelocity().z(), s.velocity(2), 1e-12);
    ASSERT_NEAR(s.time, world.time(), 1e-9);
    t.push_back(s.time);
    z.push_back(s.position(2));
  }
  const hydro::DecayEstimate e = hydro::estimateDecay(t, z, 0.0);
  ASSERT_TRUE(e.valid());
  EXPECT_NEAR(e.period, expected, 0.01 * expected);
}

// One ice particle pressed on the hull side at z = -10 m: the hull's ice wrench equals IceWorld's
// force and its moment about the reference point is z F_x - x F_z (1e-9 relative), and with surge
// the only free DOF the hull accelerates at F_x / (M + A11).
TEST(HullBody, IceWrenchAboutReferencePoint) {
  IceWorldConfig wc;
  wc.timeStep = 1e-4;
  wc.particles.gravity = Eigen::Vector3d::Zero();
  IceWorld world(wc);
  const ice::Material steel = ice::defaultSteel();
  HullBodyDef def;
  def.profile = hydro::HullProfile({{-20.0, 5.0}, {10.0, 5.0}});
  def.mass = floatingMass(def.profile, -8.0, 1025.0);
  def.addedMassInfinite = hydro::stripTheoryAddedMass(def.profile, 1025.0);
  def.locks = hydro::DofLocks::freeOnly({0});
  def.iceMaterial = &steel;
  HullBody& hull = HullBody::create(world, def);
  world.particles().setMaterial(0, ice::defaultIce());
  world.particles().addParticle({5.0 + 0.5 - 0.01, 0.0, -10.0}, 0.5);
  world.step();
  const Wrench w = world.iceWrench(hull.body());
  ASSERT_LT(w.force.x(), -1.0);  // the particle pushes the hull towards -x
  const hydro::Vector6d& iw = hull.iceWrench();
  EXPECT_NEAR(iw(0), w.force.x(), 1e-9 * std::abs(w.force.x()));
  const Eigen::Vector3d arm(5.0, 0.0, -10.0);
  const Eigen::Vector3d expectedMoment = arm.cross(w.force);
  EXPECT_NEAR(iw(4), expectedMoment.y(),
              1e-3 * std::abs(expectedMoment.y()));  // contact point within 5 mm of (5,0,-10)
  const double m11 = def.mass.mass + def.addedMassInfinite(0, 0);
  EXPECT_NEAR(hull.state().velocity(0), w.force.x() / m11 * wc.timeStep,
              1e-9 * std::abs(w.force.x() / m11 * wc.timeStep));
  EXPECT_EQ(hull.state().velocity(4), 0.0);
}
