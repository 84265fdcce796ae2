// Head-on sphere–sphere and sphere–plane impacts against Hertz theory (contact duration, 2 %)
// and against the input restitution coefficient (2 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "scenes/impact_scene.h"

using namespace icebond;
using namespace icebond::scenes;

namespace {
ImpactSetup setup(bool plane, double e) {
  ImpactSetup s;
  s.sphereOnPlane = plane;
  s.sphere.restitution = e;
  s.plane.restitution = e;
  s.timeStep = 5e-6;  // ~900 steps per contact at 1 m/s
  return s;
}
}  // namespace

class ImpactDuration : public ::testing::TestWithParam<bool> {};
TEST_P(ImpactDuration, MatchesHertzTheoryForNearlyElasticImpact) {
  for (double speed : {0.2, 1.0, 3.0}) {
    ImpactSetup s = setup(GetParam(), 0.999);
    s.approachSpeed = speed;
    const ImpactResult r = runImpact(s);
    EXPECT_NEAR(r.contactDuration, r.hertzContactDuration, 0.02 * r.hertzContactDuration) << "speed " << speed;
  }
}
INSTANTIATE_TEST_SUITE_P(SphereSphereAndPlane, ImpactDuration, ::testing::Values(false, true));

class ImpactRestitution : public ::testing::TestWithParam<std::tuple<bool, double>> {};
TEST_P(ImpactRestitution, MeasuredEqualsInput) {
  const auto [plane, e] = GetParam();
  const ImpactResult r = runImpact(setup(plane, e));
  EXPECT_NEAR(r.restitution, e, 0.02 * e);
}
INSTANTIATE_TEST_SUITE_P(Sweep, ImpactRestitution,
                         ::testing::Combine(::testing::Values(false, true), ::testing::Values(0.1, 0.5, 0.9)));

TEST(ImpactRestitution, RestitutionDoesNotDependOnSpeed) {
  // the Hertz contact with sqrt(S m*) damping has a speed-independent restitution
  for (double v : {0.1, 3.0}) {
    ImpactSetup s = setup(false, 0.5);
    s.approachSpeed = v;
    EXPECT_NEAR(runImpact(s).restitution, 0.5, 0.01) << "speed " << v;
  }
}

TEST(ImpactRestitution, SeedClosedFormUnderDampsTheHertzContact) {
  // documents why IceBond does not use beta = ln e / sqrt(ln^2 e + pi^2) by default: with Hertz
  // stiffness it rebounds with e ~ 0.25 for an input of 0.1 (docs/contact.md)
  ImpactSetup s = setup(false, 0.1);
  s.restitutionModel = ice::RestitutionModel::LinearSpringClosedForm;
  const double e = runImpact(s).restitution;
  EXPECT_GT(e, 0.2);
  EXPECT_LT(e, 0.3);
}

namespace {
// Exit speed over approach speed of the head-on Hertz contact with the closed-form beta and LIGGGHTS'
// unclipped normal force, integrated here in dimensional form (RK4), independently of the scene:
//   m* d'' = -(4/3) Y* sqrt(R*) d^(3/2) + 2 sqrt(5/6) beta sqrt(2 Y* sqrt(R* d) m*) d'
double unclippedHertzRestitution(double e, double m, double radius, double young, double v0) {
  const double beta = std::log(e) / std::sqrt(std::log(e) * std::log(e) + M_PI * M_PI);
  auto accel = [&](double d, double v) {
    if (d <= 0.0) return 0.0;
    const double sn = 2.0 * young * std::sqrt(radius * d);
    const double gamma = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(sn * m);
    return (-(4.0 / 3.0) * young * std::sqrt(radius) * d * std::sqrt(d) - gamma * v) / m;
  };
  const double tc = 2.868 * std::pow(m * m / (radius * young * young * v0), 0.2);
  const double h = tc / 200000.0;
  double d = 0.0, v = v0;
  for (int n = 0; n < 10'000'000; ++n) {
    const double k1d = v, k1v = accel(d, v);
    const double k2d = v + 0.5 * h * k1v, k2v = accel(d + 0.5 * h * k1d, v + 0.5 * h * k1v);
    const double k3d = v + 0.5 * h * k2v, k3v = accel(d + 0.5 * h * k2d, v + 0.5 * h * k2v);
    const double k4d = v + h * k3v, k4v = accel(d + h * k3d, v + h * k3v);
    d += h / 6.0 * (k1d + 2 * k2d + 2 * k3d + k4d);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (d <= 0.0 && n > 0) return -v / v0;
  }
  return std::nan("");
}
}  // namespace

// restitution-model = liggghts (LIGGGHTS' default law, limitForce off): the damped normal force may pull
// at the end of the contact, so an input of 0.1 rebounds much lower than the clipped law's 0.25. The
// simulated rebound, sphere-sphere (particle pair kernel) and sphere-plane (Bullet body contact), equals
// the law's own integrated above within 2 %.
TEST(ImpactRestitution, LiggghtsUnclippedLawReboundsAsItsOde) {
  for (bool plane : {false, true}) {
    ImpactSetup s = setup(plane, 0.1);
    s.restitutionModel = ice::RestitutionModel::LiggghtsUnclipped;
    const ImpactResult r = runImpact(s);
    const double expected =
        unclippedHertzRestitution(0.1, r.effectiveMass, r.effectiveRadius, r.effectiveYoung, s.approachSpeed);
    std::printf("liggghts law, %s: rebound %.4f, its ODE %.4f (clipped law: 0.25)\n", plane ? "plane" : "sphere",
                r.restitution, expected);
    EXPECT_NEAR(r.restitution, expected, 0.02 * expected);
    EXPECT_LT(r.restitution, 0.2);
  }
}

// An elastic oblique impact on a plane that slides throughout (issue 28 item 21): Coulomb friction gives
// the tangential impulse mu J_n with J_n = m (1 + e) v_n, so the centre loses mu (1 + e) v_n of its
// tangential speed and gains the spin (5/2) mu (1 + e) v_n / R (I = 2/5 m R^2); the slip stays positive
// (v_t - 3.5 mu (1 + e) v_n = 0.65 m/s), so the closed form holds. Tolerance 1 % of the change (the
// lever arm is R - delta/2, not R: 0.2 % less spin). With damping (e < 1) the measured tangential
// impulse falls below mu J_n (86 % at e = 0.5, 25 % at e = 0.2; issue 28 note, not yet explained),
// so this test is elastic.
TEST(ImpactOblique, ElasticSlidingImpactOnAPlaneGivesTheCoulombImpulse) {
  ImpactSetup s = setup(true, 1.0);
  s.tangentialSpeed = 1.0;
  s.sphere.friction = 0.05;
  s.plane.friction = 0.05;
  const ImpactResult r = runImpact(s);
  const double mu = 0.05, vn = s.approachSpeed, dv = mu * (1.0 + r.restitution) * vn;
  std::printf("oblique: e %.4f, v_t %.5f (expected %.5f), spin %.4f rad/s (expected %.4f), slip %.4f m/s\n",
              r.restitution, r.tangentialVelocityAfter, 1.0 - dv, r.spinAfter, 2.5 * dv / s.radius, r.contactSlipAfter);
  EXPECT_NEAR(r.restitution, 1.0, 0.01);
  EXPECT_NEAR(1.0 - r.tangentialVelocityAfter, dv, 0.01 * dv);
  EXPECT_NEAR(r.spinAfter, 2.5 * dv / s.radius, 0.01 * 2.5 * dv / s.radius);
  EXPECT_NEAR(r.contactSlipAfter, r.tangentialVelocityAfter - r.spinAfter * s.radius, 1e-3 * dv);
  EXPECT_GT(r.contactSlipAfter, 0.5);
}
