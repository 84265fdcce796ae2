// One parallel bond (ice/parallel_bond.h, ice/bond_system.h): stiffness of the four modes against
// kn A, ks A, ks J, kn I (Potyondy & Cundall 2004), and failure in pure tension, shear and bending
// at the strengths of the beam-theory criterion (DESIGN.md section 4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "tests/test_support.h"
#include "ice/bond_failure.h"
#include "ice/bond_system.h"
#include "ice/parallel_bond.h"
#include "common/validation.h"
#include "ice/particle_system.h"

using namespace icebond::ice;

// These systems have at most a few hundred particles: one thread inside each test.
using icebond::testing::OneThread;

namespace {

constexpr double kRadius = 0.3798;  // [m], the h = 2 m sheet's particle radius
constexpr double kE = 4e9, kNu = 0.3;

BondStiffness reference() {
  const double r = kRadius, d = 2 * r;
  const double a = M_PI * r * r, i = M_PI * r * r * r * r / 4, j = M_PI * r * r * r * r / 2;
  const double kn = kE / d, ks = kE / (2 * (1 + kNu)) / d;
  return {kn * a, ks * a, ks * j, kn * i};
}

// Pure law: one increment from the unloaded state.
BondUpdate increment(const BondKinematics& k, double dt) {
  BondState s;
  s.restLength = 2 * kRadius;
  s.normal = Eigen::Vector3d::UnitX();
  const BondSection sec = bondSection(kRadius, kRadius, 1.0);
  return advanceParallelBond(s, k, bondStiffness(sec, kE, kNu, kRadius, kRadius), dt);
}

BondKinematics atRest() {
  BondKinematics k;
  k.separation = Eigen::Vector3d(2 * kRadius, 0, 0);
  k.radiusI = k.radiusJ = kRadius;
  return k;
}

}  // namespace

TEST(BondLaw, StiffnessOfTheFourModesIsKnAKsAKsJKnI) {
  const OneThread oneThread;
  const BondStiffness ref = reference();
  const double dt = 1e-5;
  // axial: approach by delta
  {
    BondKinematics k = atRest();
    const double delta = 1e-7;
    k.separation.x() -= delta;
    const BondUpdate u = increment(k, dt);
    EXPECT_NEAR(u.state.normalForce / delta, ref.normal, 1e-8 * ref.normal);  // cancellation in L0 - L
    const BondLoads l = parallelBondLoads(u, {});
    EXPECT_NEAR(l.forceOnJ.x() / delta, ref.normal, 1e-8 * ref.normal);  // pushes j away (+x)
  }
  // shear: j slides along y at the bond centre
  {
    BondKinematics k = atRest();
    k.velocityJ = Eigen::Vector3d(0, 1e-3, 0);
    const BondUpdate u = increment(k, dt);
    const double du = 1e-3 * dt;
    EXPECT_NEAR(-u.state.shearForce.y() / du, ref.shear, 1e-12 * ref.shear);
    EXPECT_EQ(u.state.shearForce.x(), 0.0);
    EXPECT_EQ(u.state.bendMoment.norm(), 0.0);
  }
  // twist: j spins about the bond axis
  {
    BondKinematics k = atRest();
    k.angularVelocityJ = Eigen::Vector3d(2e-3, 0, 0);
    k.angularVelocityI = Eigen::Vector3d(-2e-3, 0, 0);  // no mean spin
    const BondUpdate u = increment(k, dt);
    const double dtheta = 4e-3 * dt;
    EXPECT_NEAR(-u.state.twistMoment / dtheta, ref.twist, 1e-12 * ref.twist);
    EXPECT_EQ(u.state.shearForce.norm(), 0.0);
  }
  // bending: equal and opposite rotations about y (no shear at the bond centre, no mean spin)
  {
    BondKinematics k = atRest();
    k.angularVelocityJ = Eigen::Vector3d(0, 1e-3, 0);
    k.angularVelocityI = Eigen::Vector3d(0, -1e-3, 0);
    const BondUpdate u = increment(k, dt);
    const double dtheta = 2e-3 * dt;
    EXPECT_NEAR(-u.state.bendMoment.y() / dtheta, ref.bend, 1e-12 * ref.bend);
    EXPECT_LT(u.state.shearForce.norm(), 1e-12 * ref.shear * dtheta * kRadius);
  }
}

TEST(BondLaw, LoadsBalanceForceAndAngularMomentum) {
  const OneThread oneThread;
  BondState s;
  s.restLength = 2 * kRadius;
  s.normal = Eigen::Vector3d(1, 0.2, -0.1).normalized();
  s.shearForce = Eigen::Vector3d(0, 3e4, 1e4);
  s.shearForce -= s.shearForce.dot(s.normal) * s.normal;
  s.bendMoment = Eigen::Vector3d(0, -2e3, 5e3);
  s.bendMoment -= s.bendMoment.dot(s.normal) * s.normal;
  s.twistMoment = 700;
  BondKinematics k;
  k.separation = s.normal * (2 * kRadius - 1e-5);
  k.radiusI = k.radiusJ = kRadius;
  k.velocityJ = Eigen::Vector3d(0.01, -0.02, 0.03);
  k.angularVelocityI = Eigen::Vector3d(0.1, 0.0, -0.2);
  const BondSection sec = bondSection(kRadius, kRadius, 1.0);
  const BondStiffness st = bondStiffness(sec, kE, kNu, kRadius, kRadius);
  const BondUpdate u = advanceParallelBond(s, k, st, 1e-5);
  const BondLoads l = parallelBondLoads(u, bondDamping(st, 0.2, 100, 10));
  // angular momentum about the origin with xi = 0, xj = separation
  const Eigen::Vector3d total = l.torqueOnI + l.torqueOnJ + k.separation.cross(l.forceOnJ);
  EXPECT_LT(total.norm(), 1e-9 * (l.torqueOnI.norm() + l.torqueOnJ.norm()));
}

namespace {

// Two bonded spheres held kinematically (fixed flags; the test sets positions and velocities).
struct Pair {
  ParticleSystem system{[] {
    ParticleSystemConfig c;
    c.gravity = Eigen::Vector3d::Zero();
    return c;
  }()};
  std::shared_ptr<BondSystem> bonds;
  Pair(double sigmaC, double tauC, NormalStressMeasure measure = NormalStressMeasure::TensionOnly) {
    BondSystemConfig bc;
    bc.normalStress = measure;
    bonds = std::make_shared<BondSystem>(bc);
    system.addParticle({0, 0, 0}, kRadius);
    system.addParticle({2 * kRadius, 0, 0}, kRadius);
    for (auto& f : system.store().flags) f = kParticleFixed;
    BondType t;
    t.tensileStrength = sigmaC;
    t.shearStrength = tauC;
    const auto type = bonds->addType(t);
    bonds->addBond(system, 0, 1, type);
    system.addInteraction(bonds);
  }
  // Steps with j moving at velocity v and the two spinning at -w/2, +w/2 until the bond breaks.
  // Returns the number of steps taken.
  long runUntilBreak(const Eigen::Vector3d& v, const Eigen::Vector3d& w, double dt, long maxSteps) {
    auto& st = system.store();
    st.velocity[1] = v;
    st.angularVelocity[0] = -0.5 * w;
    st.angularVelocity[1] = 0.5 * w;
    for (long s = 1; s <= maxSteps; ++s) {
      st.position[1] += dt * v;
      system.computeForces(dt);
      system.commit(s * dt);
      if (!bonds->events().empty()) return s;
    }
    return -1;
  }
};

}  // namespace

TEST(BondFailure, PureTensionBreaksAtSigmaC) {
  const OneThread oneThread;
  const double sigmaC = 0.49e6;
  Pair p(sigmaC, 3 * sigmaC);
  const double knPerArea = kE / (2 * kRadius);
  const double strainRate = 1e-3 * sigmaC / knPerArea;  // reach sigma_c in 1000 steps
  const long steps = p.runUntilBreak({strainRate, 0, 0}, Eigen::Vector3d::Zero(), 1.0, 5000);
  ASSERT_GT(steps, 0);
  const BondBreakEvent& e = p.bonds->events().front();
  std::printf("tension: broke at step %ld, sigma %.6e Pa (sigma_c %.6e)\n", steps, e.sigma, sigmaC);
  EXPECT_EQ(e.mode, BondFailureMode::Tension);
  EXPECT_NEAR(e.sigma, sigmaC, 0.01 * sigmaC);
  EXPECT_GE(e.sigma, sigmaC);
  // independent: the stress from the imposed stretch
  const double stretch = (p.system.store().position[1] - p.system.store().position[0]).norm() - 2 * kRadius;
  EXPECT_NEAR(knPerArea * stretch, sigmaC, 0.01 * sigmaC);
  EXPECT_NEAR(e.time, double(steps), 1e-12);
  EXPECT_NEAR(e.position.x(), kRadius + 0.5 * stretch, 1e-12);
  EXPECT_EQ(p.bonds->intactCount(), 0u);
  EXPECT_FALSE(p.system.exclusions().contains(0, 1));
}

TEST(BondFailure, PureShearBreaksAtTauC) {
  const OneThread oneThread;
  const double tauC = 0.3e6;
  Pair p(3 * tauC, tauC);
  const double ksPerArea = kE / (2 * (1 + kNu)) / (2 * kRadius);
  const double rate = 1e-3 * tauC / ksPerArea;
  const long steps = p.runUntilBreak({0, rate, 0}, Eigen::Vector3d::Zero(), 1.0, 5000);
  ASSERT_GT(steps, 0);
  const BondBreakEvent& e = p.bonds->events().front();
  std::printf("shear: broke at step %ld, tau %.6e Pa (tau_c %.6e)\n", steps, e.tau, tauC);
  EXPECT_EQ(e.mode, BondFailureMode::Shear);
  EXPECT_NEAR(e.tau, tauC, 0.01 * tauC);
  const double slide = p.system.store().position[1].y();
  EXPECT_NEAR(ksPerArea * slide, tauC, 0.01 * tauC);
}

TEST(BondFailure, PureBendingBreaksWhenMRoverIEqualsSigmaC) {
  const OneThread oneThread;
  const double sigmaC = 0.67e6;
  Pair p(sigmaC, 3 * sigmaC);
  const double knPerArea = kE / (2 * kRadius);
  // sigma = |M| R / I = kn theta R
  const double rate = 1e-3 * sigmaC / (knPerArea * kRadius);
  const long steps = p.runUntilBreak(Eigen::Vector3d::Zero(), {0, rate, 0}, 1.0, 5000);
  ASSERT_GT(steps, 0);
  const BondBreakEvent& e = p.bonds->events().front();
  std::printf("bending: broke at step %ld, sigma %.6e Pa (sigma_c %.6e), tau %.3e Pa\n", steps, e.sigma, sigmaC, e.tau);
  EXPECT_EQ(e.mode, BondFailureMode::Tension);
  EXPECT_NEAR(e.sigma, sigmaC, 0.01 * sigmaC);
  const double theta = rate * double(steps);
  EXPECT_NEAR(knPerArea * theta * kRadius, sigmaC, 0.01 * sigmaC);
  EXPECT_LT(e.tau, 1e-6 * sigmaC);  // no shear in pure bending
}

TEST(BondFailure, CompressionBreaksOnlyWithTheAbsoluteNormalStressOption) {
  const OneThread oneThread;
  const double sigmaC = 0.49e6;
  const double knPerArea = kE / (2 * kRadius);
  const double rate = 1e-3 * sigmaC / knPerArea;
  Pair tensionOnly(sigmaC, sigmaC);
  EXPECT_LT(tensionOnly.runUntilBreak({-rate, 0, 0}, Eigen::Vector3d::Zero(), 1.0, 3000), 0);
  EXPECT_LT(tensionOnly.bonds->assessment(0).sigma, -1.9 * sigmaC);  // compressed well past sigma_c
  Pair absolute(sigmaC, sigmaC, NormalStressMeasure::Absolute);
  const long steps = absolute.runUntilBreak({-rate, 0, 0}, Eigen::Vector3d::Zero(), 1.0, 3000);
  ASSERT_GT(steps, 0);
  EXPECT_NEAR(absolute.bonds->events().front().sigma, sigmaC, 0.01 * sigmaC);
}

TEST(BondFailure, BadStrengthIsRejectedWithItsName) {
  const OneThread oneThread;
  BondType t;
  t.tensileStrength = -1.0;
  try {
    t.validate();
    FAIL() << "no error";
  } catch (const icebond::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("bond-strength"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
  }
}

// The rotation of stored bond vectors: series below 1e-3 rad, sine and cosine above; both must be
// Eigen's AngleAxis rotation to round-off, on either side of the switch.
TEST(BondLaw, RotationByVectorMatchesAngleAxisOnBothSidesOfTheSeries) {
  const Eigen::Vector3d v(0.3, -1.2, 0.7), axis = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  for (double angle : {0.0, 1e-9, 1e-5, 9.99e-4, 1.001e-3, 0.1, 2.5}) {
    const Eigen::Vector3d expected = Eigen::AngleAxisd(angle, axis) * v;
    const Eigen::Vector3d got = rotateByVector(v, angle * axis);
    EXPECT_LT((got - expected).norm(), 4e-16 * v.norm()) << "angle " << angle;
  }
  // and the smallest rotation onto a new normal takes the old normal exactly there
  const Eigen::Vector3d a = Eigen::Vector3d(1.0, 0.1, 0.0).normalized(), b = Eigen::Vector3d(0.9, 0.2, 0.1).normalized();
  EXPECT_LT((rotateOnto(a, a, b) - b).norm(), 1e-15);
  EXPECT_NEAR(rotateOnto(v, a, b).norm(), v.norm(), 1e-15);
}
