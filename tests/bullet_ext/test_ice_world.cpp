// IceWorld: particles against ordinary Bullet bodies (reaction onto the body, momentum
// conservation), friction on an incline against rigid-body theory, determinism.
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <gtest/gtest.h>

#include <cmath>
#ifdef ICEBOND_HAVE_OPENMP
#include <omp.h>
#endif

#include "bullet_ext/bullet_eigen.h"
#include "bullet_ext/ice_world.h"

using namespace icebond;
using namespace icebond::btx;

TEST(IceWorld, ParticlePushesDynamicBodyAndConservesMomentum) {
  IceWorldConfig c;
  c.timeStep = 2e-5;
  c.particles.gravity.setZero();
  IceWorld world(c);
  world.setGravity(btVector3(0, 0, 0));
  ice::Material ice = ice::defaultIce();
  ice.restitution = 0.5;
  world.particles().setMaterial(0, ice);
  btTransform pose;
  pose.setIdentity();
  pose.setOrigin(btVector3(1.0, 0.05, -0.02));
  const double boxMass = 500.0;
  btRigidBody& box = world.createBody(std::make_unique<btBoxShape>(btVector3(0.5, 0.5, 0.5)), BodyKind::Dynamic,
                                      boxMass, pose, &ice);
  world.particles().addParticle({0.0, 0.0, 0.0}, 0.38);
  world.particles().store().velocity[0] = {2.0, 0.0, 0.0};
  const double m = world.particles().store().mass[0];
  const Eigen::Vector3d p0 = m * world.particles().store().velocity[0];
  for (int k = 0; k < 5000; ++k) world.step();
  const Eigen::Vector3d p1 = m * world.particles().store().velocity[0] + boxMass * toEigen(box.getLinearVelocity());
  EXPECT_GT(box.getLinearVelocity().x(), 0.1) << "the box must have been pushed";
  EXPECT_LT((p1 - p0).norm(), 1e-9 * p0.norm()) << "momentum before " << p0.transpose() << " after " << p1.transpose();
}

namespace {
// A sphere on a plane inclined by theta about y; returns the acceleration along the slope [m/s^2]
// measured between t = 0.2 s and 0.7 s (after the normal contact has settled).
double slopeAcceleration(double thetaDeg, double mu, bool rotationLocked, double* slip = nullptr) {
  IceWorldConfig c;
  c.timeStep = 5e-5;
  IceWorld world(c);
  const double theta = thetaDeg * M_PI / 180.0;
  ice::Material ice = ice::defaultIce();
  ice.friction = mu;
  world.particles().setMaterial(0, ice);
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()));
  btTransform pose(toBullet(tilt), btVector3(0, 0, 0));
  world.createBody(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), BodyKind::Static, 0, pose, &ice);
  const Eigen::Vector3d normal = tilt * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d downSlope = tilt * Eigen::Vector3d::UnitX();  // rotation about +y tips +x downwards
  const double r = 0.38;
  // start at the static Hertz overlap so the normal contact hardly oscillates
  world.particles().addParticle(r * normal, r);
  if (rotationLocked) world.particles().store().flags[0] |= ice::kParticleNoRotation;
  auto steps = [&](double seconds) {
    for (long k = 0, n = std::lround(seconds / c.timeStep); k < n; ++k) world.step();
  };
  steps(0.2);
  const double v0 = world.particles().store().velocity[0].dot(downSlope);
  steps(0.5);
  const double v1 = world.particles().store().velocity[0].dot(downSlope);
  if (slip) {
    const auto& st = world.particles().store();
    const Eigen::Vector3d contactVelocity = st.velocity[0] + st.angularVelocity[0].cross(-r * normal);
    *slip = contactVelocity.norm();
  }
  const double a = (v1 - v0) / 0.5;
  ::testing::Test::RecordProperty("acceleration_" + std::to_string(int(thetaDeg)) + (rotationLocked ? "_locked" : "_free"),
                                  std::to_string(a));
  return a;
}
constexpr double g = 9.80665;
}  // namespace

TEST(IceWorld, LockedSphereSticksBelowFrictionAngle) {
  // friction angle atan(0.3) = 16.7 deg; at 12 deg a non-rolling sphere must not slide
  const double a = slopeAcceleration(12.0, 0.3, true);
  EXPECT_NEAR(a, 0.0, 1e-3);
}

TEST(IceWorld, LockedSphereSlidesAboveFrictionAngle) {
  const double theta = 25.0 * M_PI / 180.0;
  const double expected = g * (std::sin(theta) - 0.3 * std::cos(theta));
  EXPECT_NEAR(slopeAcceleration(25.0, 0.3, true), expected, 0.02 * expected);
}

TEST(IceWorld, FreeSphereRollsWithoutSlipBelowLimit) {
  // rolling without slip needs tan(theta) <= 7/2 mu; then a = 5/7 g sin(theta)
  const double theta = 20.0 * M_PI / 180.0;
  double slip = 0;
  const double expected = 5.0 / 7.0 * g * std::sin(theta);
  EXPECT_NEAR(slopeAcceleration(20.0, 0.3, false, &slip), expected, 0.02 * expected);
  EXPECT_LT(slip, 1e-3) << "contact point speed";
}

TEST(IceWorld, FreeSphereRollsAndSlidesAboveLimit) {
  // tan(theta) > 7/2 mu (theta > 46.4 deg for mu = 0.3): slides and spins, a = g (sin - mu cos)
  const double theta = 55.0 * M_PI / 180.0;
  double slip = 0;
  const double expected = g * (std::sin(theta) - 0.3 * std::cos(theta));
  EXPECT_NEAR(slopeAcceleration(55.0, 0.3, false, &slip), expected, 0.02 * expected);
  EXPECT_GT(slip, 0.1);
}

TEST(IceWorld, MovingKinematicPlaneLaunchesRestingSphere) {
  // Galilean check: a plane rising at u hits a sphere at rest; in the plane's frame this is an
  // impact at speed u, so the sphere leaves at (1 + e) u.
  IceWorldConfig c;
  c.timeStep = 1e-5;
  c.particles.gravity.setZero();
  IceWorld world(c);
  ice::Material ice = ice::defaultIce();
  ice.restitution = 0.5;
  world.particles().setMaterial(0, ice);
  btTransform pose;
  pose.setIdentity();
  pose.setOrigin(btVector3(0, 0, -0.01));
  btRigidBody& plane = world.createBody(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0),
                                        BodyKind::Kinematic, 0, pose, &ice);
  world.particles().addParticle({0, 0, 0.38}, 0.38);
  const double u = 0.5;
  for (int k = 0; k < 4000; ++k) {
    btTransform t = plane.getWorldTransform();
    t.setOrigin(btVector3(0, 0, -0.01 + u * (world.time() + c.timeStep)));
    plane.getMotionState() ? plane.getMotionState()->setWorldTransform(t) : plane.setWorldTransform(t);
    world.step();
    if (world.particles().store().position[0].z() - 0.38 > plane.getWorldTransform().getOrigin().z() + 0.05) break;
  }
  EXPECT_NEAR(plane.getLinearVelocity().z(), u, 1e-9) << "kinematic velocity from the pose change";
  EXPECT_NEAR(world.particles().store().velocity[0].z(), (1.0 + 0.5) * u, 0.02 * 1.5 * u);
}

namespace {
// A compound of two boxes of half extents `half` centred at `left` and `right` (the world owns the children).
std::unique_ptr<btCompoundShape> twoBoxes(IceWorld& world, const btVector3& half, const btVector3& left,
                                          const btVector3& right) {
  auto compound = std::make_unique<btCompoundShape>();
  for (const btVector3& origin : {left, right}) {
    btBoxShape& box = world.ownShape(std::make_unique<btBoxShape>(half));
    btTransform t;
    t.setIdentity();
    t.setOrigin(origin);
    compound->addChildShape(t, &box);
  }
  return compound;
}
}  // namespace

TEST(IceWorld, CompoundShapeChildrenEachTouchIce) {
  // a compound of two boxes; a sphere resting on each child feels its own face
  IceWorldConfig c;
  c.timeStep = 5e-5;
  IceWorld world(c);
  // the right box sits 1 m higher
  auto compound = twoBoxes(world, btVector3(1, 1, 0.5), btVector3(-2, 0, 0), btVector3(2, 0, 1.0));
  btTransform pose;
  pose.setIdentity();
  const ice::Material ice = ice::defaultIce();
  btRigidBody& body = world.createBody(std::move(compound), BodyKind::Static, 0, pose, &ice);
  world.particles().addParticle({-2, 0, 0.5 + 0.38}, 0.38);
  world.particles().addParticle({2, 0, 1.5 + 0.38}, 0.38);
  for (int k = 0; k < 20000; ++k) world.step();  // 1 s: settle on the faces
  const auto& st = world.particles().store();
  const double m = st.mass[0];
  // static Hertz overlap under the weight: m g = (4/3) Y* sqrt(R) delta^1.5
  const double effY = ice.youngsModulus / (2 * (1 - ice.poissonRatio * ice.poissonRatio));
  const double delta = std::pow(m * 9.80665 / ((4.0 / 3.0) * effY * std::sqrt(0.38)), 2.0 / 3.0);
  EXPECT_NEAR(st.position[0].z(), 0.5 + 0.38 - delta, 1e-6);
  EXPECT_NEAR(st.position[1].z(), 1.5 + 0.38 - delta, 1e-6);
  EXPECT_NEAR(world.iceWrench(body).force.z(), -2 * m * 9.80665, 1e-3 * m * 9.80665);
  EXPECT_EQ(world.iceContactCount(body), 2u);
}

namespace {
// 40 x 40 spheres 1 m apart (no ice–ice contact) sliding and sticking on a compound floor of two
// boxes that overlap for |x| < 3 m, so the six columns of spheres there touch both leaves.
struct FloorRun {
  std::vector<Eigen::Vector3d> position, velocity, angularVelocity;
  Wrench wrench;
  std::size_t contacts = 0;
};
FloorRun slideOnCompoundFloor(const std::vector<int>& threadsPerLeg, int stepsPerLeg) {
  IceWorldConfig c;
  c.timeStep = 5e-5;
  IceWorld world(c);
  auto compound = twoBoxes(world, btVector3(12, 21, 0.5), btVector3(-9, 0, -0.5), btVector3(9, 0, -0.5));
  btTransform pose;
  pose.setIdentity();
  ice::Material ice = ice::defaultIce();
  ice.friction = 0.3;
  world.particles().setMaterial(0, ice);
  btRigidBody& floor = world.createBody(std::move(compound), BodyKind::Static, 0, pose, &ice);
  const double r = 0.38;
  for (int a = 0; a < 40; ++a)
    for (int b = 0; b < 40; ++b) world.particles().addParticle({-19.5 + a, -19.5 + b, r - 1e-4}, r);
  auto& st = world.particles().store();
  for (std::size_t i = 0; i < st.size(); ++i)  // some stick (slow), some slide (fast)
    st.velocity[i] = {(i % 3 == 0 ? 0.5 : 0.002) * std::sin(0.7 * double(i)), 0.002 * std::cos(1.3 * double(i)), 0.0};
  for (int threads : threadsPerLeg) {
#ifdef ICEBOND_HAVE_OPENMP
    omp_set_num_threads(threads);
#else
    (void)threads;
#endif
    for (int k = 0; k < stepsPerLeg; ++k) world.step();
  }
  return {st.position, st.velocity, st.angularVelocity, world.iceWrench(floor), world.iceContactCount(floor)};
}
}  // namespace

// Each thread takes the body contacts of its own particles and keeps their tangential springs in
// its own list; a particle's spring must survive whichever thread held it last step, including
// when the team shrinks or grows. Without ice–ice contact a particle's loads do not depend on the
// team, so every particle ends bitwise as on one thread; the body's wrench (summed per thread)
// agrees to round-off.
TEST(IceWorld, BodyContactHistoryCarriesOverAnyChangeOfThreadTeam) {
  const FloorRun one = slideOnCompoundFloor({1, 1, 1, 1}, 100);
  const FloorRun mixed = slideOnCompoundFloor({2, 1, 2, 2}, 100);
#ifdef ICEBOND_HAVE_OPENMP
  omp_set_num_threads(omp_get_num_procs());
#endif
  ASSERT_EQ(one.position.size(), mixed.position.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < one.position.size(); ++i)
    differ += one.position[i] != mixed.position[i] || one.velocity[i] != mixed.velocity[i] ||
              one.angularVelocity[i] != mixed.angularVelocity[i];
  EXPECT_EQ(differ, 0u) << "particles whose state depends on the thread team";
  EXPECT_EQ(one.contacts, mixed.contacts);
  EXPECT_EQ(one.contacts, 1600u + 240u) << "every sphere touches the floor, those over the overlap both leaves";
  EXPECT_NEAR(mixed.wrench.force.z(), one.wrench.force.z(), 1e-12 * std::abs(one.wrench.force.z()));
  EXPECT_NEAR(mixed.wrench.force.x(), one.wrench.force.x(), 1e-9 * std::abs(one.wrench.force.z()));
}

// A placement mistake is named (issue 28 item 26): a particle that starts inside a body, or inside another
// particle, by more than a tenth of its radius gives one warning on stderr at the first step (and none
// later); particles that only touch give none.
TEST(IceWorld, WarnsOnceOfParticlesStartingDeepInABodyOrEachOther) {
  auto firstSteps = [](double planeOverlap, double pairOverlap) {
    IceWorldConfig c;
    c.timeStep = 1e-5;
    c.particles.gravity.setZero();
    IceWorld world(c);
    world.setGravity(btVector3(0, 0, 0));
    const ice::Material ice = ice::defaultIce();
    world.particles().setMaterial(0, ice);
    btTransform pose;
    pose.setIdentity();
    world.createBody(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), BodyKind::Static, 0, pose, &ice);
    const double r = 0.38;
    world.particles().addParticle({0, 0, r - planeOverlap}, r);
    world.particles().addParticle({5, 0, 2}, r);
    world.particles().addParticle({5 + 2 * r - pairOverlap, 0, 2}, r);
    ::testing::internal::CaptureStderr();
    for (int k = 0; k < 3; ++k) world.step();
    return ::testing::internal::GetCapturedStderr();
  };
  const std::string deepInPlane = firstSteps(0.3 * 0.38, 0.0);
  EXPECT_NE(deepInPlane.find("warning: at the first step a particle overlaps a body by 0.3"), std::string::npos)
      << deepInPlane;
  EXPECT_EQ(deepInPlane.find("warning", deepInPlane.find("warning") + 1), std::string::npos) << "once: " << deepInPlane;
  const std::string deepInEachOther = firstSteps(0.0, 0.2 * 0.38);
  EXPECT_NE(deepInEachOther.find("overlaps another particle by 0.2"), std::string::npos) << deepInEachOther;
  EXPECT_EQ(firstSteps(0.0, 0.0), "") << "touching is not overlapping";
  EXPECT_EQ(firstSteps(0.05 * 0.38, 0.05 * 0.38), "") << "a twentieth of a radius is below the warning";
}
