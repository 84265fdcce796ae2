// The reference Arctic Spar mooring: the design calculation meets its two targets, checked
// independently of the design loop.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "mooring/arctic_spar_mooring.h"

using namespace icebond::mooring;

TEST(MooringArcticSpar, DesignMeetsSurgePeriodAndLine8Tension) {
  const ArcticSparMooringDesign d = designArcticSparMooring();
  std::cout << d.report();
  ASSERT_EQ(d.config.lines.size(), 14u);
  // layout: line 1 at +x, line 8 at -x, counter-clockwise, 360/14 deg apart
  EXPECT_NEAR(d.config.lines[0].anchor.y(), 0.0, 1e-9);
  EXPECT_GT(d.config.lines[0].anchor.x(), 0.0);
  EXPECT_NEAR(d.config.lines[7].anchor.x(), -d.anchorRadius, 1e-6);
  EXPECT_GT(d.config.lines[1].anchor.y(), 0.0);
  EXPECT_NEAR(std::atan2(d.config.lines[1].fairlead.y(), d.config.lines[1].fairlead.x()), 2 * M_PI / 14, 1e-12);
  // independent check: a fresh quasi-static system, surge period from its stiffness
  MooringSystemConfig c = d.config;
  c.model = MooringModel::QuasiStaticCatenary;
  MooringSystem system(c);
  const double k11 = system.stiffness(Eigen::Isometry3d::Identity())(0, 0);
  const auto& in = d.inputs;
  const double addedMass = 1025.0 * M_PI * 18.0 * 18.0 * 204.0;
  const double period = 2 * M_PI * std::sqrt((2.11e8 + addedMass) / k11);
  EXPECT_NEAR(period, 272.3, 0.003 * 272.3);
  // line 8 at the mean offset: the offset balances the ice load, tension 3.33 MN
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().x() = d.meanOffset;
  EXPECT_NEAR(system.staticWrench(pose)(0), -in.meanIceLoad, 1e-6 * in.meanIceLoad);
  EXPECT_NEAR(system.staticSolutions(pose)[7].topTension(), 3.33e6, 0.003 * 3.33e6);
  // equal pretensions, no net horizontal force at rest
  const auto rest = system.staticSolutions(Eigen::Isometry3d::Identity());
  for (const auto& s : rest) EXPECT_NEAR(s.topTension(), rest[0].topTension(), 1e-9 * rest[0].topTension());
  EXPECT_LT(system.staticWrench(Eigen::Isometry3d::Identity()).head<2>().norm(), 1e-6 * rest[0].topTension());
  // every line keeps chain on the seabed at the mean offset (anchors see no uplift)
  for (const auto& s : system.staticSolutions(pose)) EXPECT_GT(s.groundedLength, 50.0);
}

TEST(MooringArcticSpar, SettledLumpedMassLinesCarryTheDesignPretension) {
  ArcticSparMooringDesignInputs in;
  in.segmentCount = 30;  // keeps the test fast; the scene runs the default
  const ArcticSparMooringDesign d = designArcticSparMooring(in);
  auto system = makeArcticSparMooring(d, MooringModel::LumpedMass, Eigen::Isometry3d::Identity(), 80.0);
  HullState rest;
  const Vector6d w = system->wrench(rest);
  const auto t = system->values();
  std::printf("lumped-mass pretension %.5g N (catenary %.5g N, %.3f %%), vertical load %.5g N (catenary %.5g N)\n",
              t[7], d.pretension, 100 * (t[7] / d.pretension - 1), -w(2), d.verticalLoadOnHull);
  for (int i = 0; i < 14; ++i) EXPECT_NEAR(t[i], d.pretension, 0.01 * d.pretension) << "line " << i + 1;
  EXPECT_NEAR(-w(2), d.verticalLoadOnHull, 0.01 * d.verticalLoadOnHull);
  EXPECT_LT(w.head<2>().norm(), 1e-4 * d.pretension);
}

namespace {
// The hull design's numbers as its own scene prints them for the mooring vertical load of this
// design (icebond run free-decay ... --set mooring-vertical-load=3.969e7; docs/hydro.md):
ArcticSparMooringDesignInputs withHullCoupling() {
  ArcticSparMooringDesignInputs in;
  in.hullMass = 2.09453e8;                    // rho V - F_v / g
  in.surgeAddedMassOverride = 2.13501e8;      // strip theory incl. the cone
  in.hullCentreOfGravityZ = -121.034;
  in.pitchRadiusOfGyration = 61.0;
  in.surgePitchAddedMass = -2.17101e10;
  in.pitchAddedMass = 2.95249e12;
  in.hullPitchStiffness = 4.01944e10 - 70.0 * 3.969e7;  // C55 without the mooring's -zf F_v term
  return in;
}
}  // namespace

TEST(MooringArcticSpar, CoupledSurgePitchPeriodsAgreeWithTheHullDesignAndCanBeTargeted) {
  ArcticSparMooringDesignInputs in = withHullCoupling();
  // cross-check of the eigenproblem with the hull design's own stand-in: a point spring
  // k = 227,410 N/m at z = -70 m (K15 = k zf, K55 = k zf^2, plus the -zf F_v term) gives 272.3 s and 39.0 s
  const double k = 227410.2347, zf = -70.0;
  ArcticSparMooringDesignInputs spring = in;
  spring.hullPitchStiffness = 4.01944e10;
  const Eigen::Vector2d standIn = surgePitchPeriods(spring, k, k * zf, k * zf * zf);
  EXPECT_NEAR(standIn(0), 272.3, 0.002 * 272.3);
  EXPECT_NEAR(standIn(1), 39.0, 0.002 * 39.0);
  // the catenary design with the simple target, evaluated coupled
  const ArcticSparMooringDesign simple = designArcticSparMooring(in);
  // and designed for the coupled surge period
  in.targetCoupledSurgePeriod = true;
  const ArcticSparMooringDesign coupled = designArcticSparMooring(in);
  std::printf("coupled periods: simple target surge %.2f s pitch %.2f s (K11 %.0f N/m); coupled target surge %.2f s "
              "pitch %.2f s (K11 %.0f N/m, chain %.1f mm, line 8 %.4g N)\n",
              simple.coupledSurgePeriod, simple.coupledPitchPeriod, simple.surgeStiffness, coupled.coupledSurgePeriod,
              coupled.coupledPitchPeriod, coupled.surgeStiffness, 1000 * coupled.chainNominalDiameter,
              coupled.line8TensionAtMeanOffset);
  EXPECT_NEAR(simple.coupledSurgePeriod, 272.3, 0.03 * 272.3);  // the free-decay tolerance
  EXPECT_NEAR(coupled.coupledSurgePeriod, 272.3, 1e-4 * 272.3);
  EXPECT_NEAR(coupled.line8TensionAtMeanOffset, 3.33e6, 1e-4 * 3.33e6);
}
