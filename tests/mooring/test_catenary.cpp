// The analytic elastic catenary (Jonkman 2007): the closed-form span equations against an
// independent piecewise integration of the line shape, the analytic stiffness against finite
// differences of the solver, and the input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/validation.h"
#include "mooring/catenary.h"

using namespace icebond::mooring;

namespace {

struct Case {
  const char* name;
  double length, weight, ea, friction, x, z;
};

// grounded (frictionless, friction with and without a slack end), fully suspended, nearly taut
const Case kCases[] = {
    {"grounded", 100.0, 370.0, 1e8, 0.0, 80.0, 45.0},
    {"grounded_friction_slack", 100.0, 370.0, 1e8, 1.0, 70.0, 45.0},
    {"grounded_friction_taut", 100.0, 370.0, 1e6, 0.05, 85.0, 45.0},
    {"suspended", 100.0, 370.0, 1e8, 0.0, 86.0, 45.0},
    {"nearly_taut", 100.0, 370.0, 1e7, 0.0, 87.0, 50.0},
};

CatenaryLine makeLine(const Case& c) {
  CatenaryLine l;
  l.unstretchedLength = c.length;
  l.submergedWeightPerLength = c.weight;
  l.axialStiffness = c.ea;
  l.seabedFrictionCoefficient = c.friction;
  return l;
}

}  // namespace

TEST(MooringCatenary, ShapeEndpointReproducesSpansAndTopTension) {
  for (const auto& c : kCases) {
    SCOPED_TRACE(c.name);
    const CatenaryLine line = makeLine(c);
    const CatenarySolution s = solveCatenary(line, c.x, c.z);
    std::vector<double> arc = {0.0, 0.5 * c.length, c.length}, xs, zs, ts;
    catenaryShape(line, s, arc, xs, zs, &ts);
    // the shape integrates tension/EA and the catenary piecewise: an independent route to the spans
    EXPECT_NEAR(xs[2], c.x, 1e-9 * c.length);
    EXPECT_NEAR(zs[2], c.z, 1e-9 * c.length);
    EXPECT_NEAR(xs[0], 0.0, 1e-12);
    EXPECT_NEAR(ts[2], s.topTension(), 1e-9 * s.topTension());
    EXPECT_GT(s.horizontalForce, 0.0);
  }
  // the regimes are what the case names say
  EXPECT_GT(solveCatenary(makeLine(kCases[0]), kCases[0].x, kCases[0].z).groundedLength, 5.0);
  EXPECT_EQ(solveCatenary(makeLine(kCases[3]), kCases[3].x, kCases[3].z).groundedLength, 0.0);
  EXPECT_GT(solveCatenary(makeLine(kCases[3]), kCases[3].x, kCases[3].z).anchorVerticalForce, 0.0);
  const auto taut = solveCatenary(makeLine(kCases[4]), kCases[4].x, kCases[4].z);
  EXPECT_GT(taut.horizontalForce, 2.0 * kCases[4].weight * kCases[4].length);
}

TEST(MooringCatenary, GroundedFrictionReducesAnchorTension) {
  const Case& c = kCases[2];
  const auto s = solveCatenary(makeLine(c), c.x, c.z);
  ASSERT_GT(s.groundedLength, 0.0);
  EXPECT_NEAR(s.anchorHorizontalForce, s.horizontalForce - c.friction * c.weight * s.groundedLength,
              1e-9 * s.horizontalForce);
  const Case& slack = kCases[1];
  EXPECT_EQ(solveCatenary(makeLine(slack), slack.x, slack.z).anchorHorizontalForce, 0.0);
}

TEST(MooringCatenary, ForceJacobianMatchesFiniteDifferenceOfTheSolver) {
  for (const auto& c : kCases) {
    SCOPED_TRACE(c.name);
    const CatenaryLine line = makeLine(c);
    const auto s = solveCatenary(line, c.x, c.z);
    const Eigen::Matrix2d k = catenaryForceJacobian(line, s);
    const double h = 1e-4;
    for (int j = 0; j < 2; ++j) {
      const double xp = c.x + (j == 0 ? h : 0), zp = c.z + (j == 1 ? h : 0);
      const double xm = c.x - (j == 0 ? h : 0), zm = c.z - (j == 1 ? h : 0);
      const auto p = solveCatenary(line, xp, zp), m = solveCatenary(line, xm, zm);
      const double dH = (p.horizontalForce - m.horizontalForce) / (2 * h);
      const double dV = (p.verticalForce - m.verticalForce) / (2 * h);
      const double scale = k.col(j).norm();
      EXPECT_NEAR(k(0, j), dH, 1e-5 * scale);
      EXPECT_NEAR(k(1, j), dV, 1e-5 * scale);
    }
  }
}

TEST(MooringCatenary, BadInputNamesTheParameter) {
  CatenaryLine line = makeLine(kCases[0]);
  line.axialStiffness = -1e8;
  try {
    solveCatenary(line, 80, 45);
    FAIL() << "negative EA accepted";
  } catch (const icebond::ParameterError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("axialStiffness"), std::string::npos) << m;
    EXPECT_NE(m.find("-100000000"), std::string::npos) << m;
    EXPECT_NE(m.find("allowed"), std::string::npos) << m;
  }
  line = makeLine(kCases[0]);
  try {
    solveCatenary(line, 150.0, 45.0);  // chord 156.6 m > 1.1 * 100 m
    FAIL() << "too-short line accepted";
  } catch (const icebond::ParameterError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unstretchedLength"), std::string::npos) << m;
    EXPECT_NE(m.find("too short"), std::string::npos) << m;
  }
  EXPECT_THROW(solveCatenary(line, 80.0, -5.0), icebond::ParameterError);  // fairlead below the anchor
  try {
    solveCatenary(line, 30.0, 45.0);  // 100 m of chain cannot hang over 30 m + 45 m
    FAIL() << "too-long line accepted";
  } catch (const icebond::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("too long"), std::string::npos) << e.what();
  }
}

TEST(MooringCatenary, SolverConvergesOverTheWholeRangeOfGeometries) {
  // slack to taut, shallow to steep, stiff and soft lines: every solve reproduces its spans
  int solved = 0;
  for (double ea : {1e6, 1e8, 1e11}) {
    for (double friction : {0.0, 0.5}) {
      CatenaryLine line;
      line.unstretchedLength = 100.0;
      line.submergedWeightPerLength = 370.0;
      line.axialStiffness = ea;
      line.seabedFrictionCoefficient = friction;
      for (double x = 2.0; x <= 110.0; x += 4.0) {
        for (double z = 2.0; z <= 104.0; z += 6.0) {
          if (std::hypot(x, z) > 1.09 * line.unstretchedLength) continue;  // too short
          if (x + z < 1.002 * line.unstretchedLength) continue;             // too long: piles up slack
          SCOPED_TRACE("EA " + std::to_string(ea) + " x " + std::to_string(x) + " z " + std::to_string(z));
          const CatenarySolution s = solveCatenary(line, x, z);
          const Eigen::Vector2d spans = catenarySpans(line, s.horizontalForce, s.verticalForce);
          ASSERT_NEAR(spans(0), x, 1e-8 * 100);
          ASSERT_NEAR(spans(1), z, 1e-8 * 100);
          ASSERT_GT(s.horizontalForce, 0.0);
          ++solved;
        }
      }
    }
  }
  EXPECT_GT(solved, 1000);
}
