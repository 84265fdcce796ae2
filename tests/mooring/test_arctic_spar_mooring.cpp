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
