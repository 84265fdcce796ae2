// Head-on sphere–sphere and sphere–plane impacts against Hertz theory (contact duration, 2 %)
// and against the input restitution coefficient (2 %).
#include <gtest/gtest.h>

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
