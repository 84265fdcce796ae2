// The two tangential rules of ice/hertz_mindlin.h on single contacts (docs/contact.md):
// - the default (exact-hertz, linear-spring): the damped force -kt s - gamma_t vt is capped at mu Fn,
//   and on the cap the spring is put back so that -kt s - gamma_t vt is the capped force;
// - LIGGGHTS' (restitution-model = liggghts): the spring force kt |s| alone is compared with mu |Fn|;
//   sliding, the spring is scaled onto the cone and Ft = -kt s, undamped; sticking, Ft = -kt s -
//   gamma_t vt, not capped (so it may exceed mu |Fn| by the damping).
#include <gtest/gtest.h>

#include "ice/hertz_mindlin.h"

using namespace icebond::ice;

namespace {
struct Case {
  HertzPairMaterial pm;
  double radius = 0.38, mass = 206.9, overlap = 1e-3, dt = 1e-5;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d velocity = Eigen::Vector3d(2.0, 0.0, -0.1);  // sliding along +x, approaching
  HertzCoefficients c;
  explicit Case(RestitutionModel model) {
    pm = combineMaterials(defaultIce(), defaultIce(), model, 0.5, 0.3);
    c = hertzCoefficients(pm, radius, mass, overlap);
  }
  double normalForce() const { return c.kn * overlap - c.gammaN * velocity.dot(normal); }
};
}  // namespace

TEST(HertzMindlinTangential, LiggghtsRuleSticksOnTheSpringAndDampsWithoutCap) {
  Case k(RestitutionModel::LiggghtsUnclipped);
  ASSERT_EQ(k.pm.tangentialLaw, TangentialLaw::LiggghtsSpringCap);
  const double fn = k.normalForce();
  // a spring force a tenth of the cap, opposite to the slip: sticks by the spring, the damping of the
  // 2 m/s slip takes the force beyond mu Fn
  Eigen::Vector3d spring(-0.1 * 0.3 * fn / k.c.kt - 2.0 * k.dt, 0.0, 0.0);
  const Eigen::Vector3d before = spring;
  const ContactOutput out = hertzMindlinContact(k.pm, k.radius, k.mass, k.overlap, k.normal, k.velocity, spring, k.dt);
  const Eigen::Vector3d s = before + Eigen::Vector3d(2.0, 0.0, 0.0) * k.dt;  // the spring this step
  EXPECT_FALSE(out.sliding);
  EXPECT_NEAR(spring.x(), s.x(), 1e-15);
  const Eigen::Vector3d ft = out.force - out.normalForce * k.normal;
  EXPECT_NEAR(ft.x(), -k.c.kt * s.x() - k.c.gammaT * 2.0, 1e-9 * std::abs(ft.x()));
  EXPECT_GT(ft.norm(), 0.3 * std::abs(fn)) << "LIGGGHTS does not cap the damped force of a sticking contact";
  // the default rule caps the same contact
  Case d(RestitutionModel::LinearSpringClosedForm);
  Eigen::Vector3d spring2 = before;
  const ContactOutput out2 = hertzMindlinContact(d.pm, d.radius, d.mass, d.overlap, d.normal, d.velocity, spring2, d.dt);
  EXPECT_TRUE(out2.sliding);
  EXPECT_NEAR((out2.force - out2.normalForce * d.normal).norm(), 0.3 * out2.normalForce, 1e-9 * out2.normalForce);
}

TEST(HertzMindlinTangential, LiggghtsRuleSlidesOnTheConeWithoutDamping) {
  Case k(RestitutionModel::LiggghtsUnclipped);
  const double fn = k.normalForce();
  // a spring force three times the cap, across the slip (along +y): slides; the force is the scaled
  // spring's alone (no component along the slip), and the spring is left on the cone
  Eigen::Vector3d spring(0.0, 3.0 * 0.3 * fn / k.c.kt, 0.0);
  const ContactOutput out = hertzMindlinContact(k.pm, k.radius, k.mass, k.overlap, k.normal, k.velocity, spring, k.dt);
  EXPECT_TRUE(out.sliding);
  const Eigen::Vector3d ft = out.force - out.normalForce * k.normal;
  EXPECT_NEAR(ft.norm(), 0.3 * std::abs(out.normalForce), 1e-9 * std::abs(out.normalForce));
  EXPECT_NEAR(k.c.kt * spring.norm(), 0.3 * std::abs(out.normalForce), 1e-9 * std::abs(out.normalForce));
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(ft[a], -k.c.kt * spring[a], 1e-9 * ft.norm()) << "axis " << a;
  // the spring had gained 2 m/s dt along x before the cap: the force's x part is that share of the
  // spring force, not the damping's (which would be gamma_t 2 m/s)
  EXPECT_LT(std::abs(ft.x()), 0.1 * k.c.gammaT * 2.0);
}

TEST(HertzMindlinTangential, LiggghtsRuleAllowsAPullingNormalForce) {
  // separating fast: the unclipped damped normal force pulls; the cap uses |Fn|
  Case k(RestitutionModel::LiggghtsUnclipped);
  k.velocity = Eigen::Vector3d(0.5, 0.0, 5.0);
  Eigen::Vector3d spring(2e-3, 0.0, 0.0);
  const ContactOutput out = hertzMindlinContact(k.pm, k.radius, k.mass, k.overlap, k.normal, k.velocity, spring, k.dt);
  ASSERT_LT(out.normalForce, 0.0);
  EXPECT_TRUE(out.sliding);
  EXPECT_NEAR((out.force - out.normalForce * k.normal).norm(), 0.3 * -out.normalForce, 1e-9 * -out.normalForce);
}
