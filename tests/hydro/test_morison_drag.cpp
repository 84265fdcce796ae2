// Morison drag against 1/2 rho Cd D L U^2 for a cylinder in a uniform current and a moving hull.
#include <gtest/gtest.h>

#include <cmath>

#include "hydro/morison_drag.h"
#include "common/validation.h"

using namespace icebond::hydro;

TEST(HullMorisonDrag, SteadyCurrentOnCylinder) {
  const HullProfile p({{-20.0, 5.0}, {10.0, 5.0}});
  MorisonOptions o;
  o.dragCoefficient = 0.8;
  o.current = {1.5, 0, 0};
  MorisonDrag drag(p, o);
  HullState s;
  const Vector6d w = drag.wrench(s);
  const double f = 0.5 * o.waterDensity * 0.8 * 10.0 * 20.0 * 1.5 * 1.5;
  EXPECT_NEAR(w(0), f, 1e-9 * f);
  EXPECT_NEAR(w(4), f * -10.0, 1e-9 * f * 10);  // resultant at mid-draft, M_y = z F_x
  EXPECT_NEAR(w(2), 0.0, 1e-9);
}

TEST(HullMorisonDrag, OpposesHeaveThroughTheKeelAndSurgeThroughTheStrips) {
  const HullProfile p({{-20.0, 5.0}, {10.0, 5.0}});
  MorisonOptions o;
  o.dragCoefficient = 1.0;
  o.keelDragCoefficient = 2.0;
  MorisonDrag drag(p, o);
  HullState s;
  s.velocity << 0.5, 0, -0.4, 0, 0, 0;
  const Vector6d w = drag.wrench(s);
  EXPECT_NEAR(w(0), -0.5 * 1025 * 1.0 * 10 * 20 * 0.25, 1e-6);
  EXPECT_NEAR(w(2), 0.5 * 1025 * 2.0 * M_PI * 25 * 0.16, 1e-6);
  // half the hull out of the water: half the strip force
  s.pose.translation() = Eigen::Vector3d(0, 0, 10.0);
  s.velocity << 0.5, 0, 0, 0, 0, 0;
  EXPECT_NEAR(drag.wrench(s)(0), -0.5 * 1025 * 1.0 * 10 * 10 * 0.25, 1e-6);
}

TEST(HullMorisonDrag, RejectsBadCoefficient) {
  const HullProfile p({{-20.0, 5.0}, {10.0, 5.0}});
  MorisonOptions o;
  o.dragCoefficient = -1;
  try {
    MorisonDrag d(p, o);
    FAIL();
  } catch (const icebond::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("drag-coefficient"), std::string::npos);
  }
}
