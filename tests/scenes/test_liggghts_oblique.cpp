// Oblique impacts with restitution-model = liggghts against LIGGGHTS itself (issue 28 item 20): the
// impact scene's sphere-sphere (particle pair kernel) and sphere-plane (Bullet-body contact) cases,
// e = 0.5 and 0.1, a tangential speed that sticks then rolls (0.2 m/s) and one that slides
// throughout (2 m/s). The reference is LIGGGHTS 3.8's result recorded in
// tests/data/liggghts/oblique_impacts.csv (decks and the script that regenerates it beside it; the
// test needs no LIGGGHTS). Sphere 1's tangential velocity and spin after separation must agree within
// 0.5 %; the default law (exact-hertz) is not LIGGGHTS' and is not compared here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "scenes/impact_scene.h"

using namespace icebond;
using namespace icebond::scenes;

namespace {

struct LiggghtsCase {
  bool plane = false;
  double restitution = 0, normalSpeed = 0, tangentialSpeed = 0, dt = 0;
  double restitutionMeasured = 0, tangentialVelocityAfter = 0, spinAfter = 0;  // LIGGGHTS'
};

// (what gtest and ctest print for a case, instead of its bytes)
void PrintTo(const LiggghtsCase& c, std::ostream* os) {
  *os << (c.plane ? "sphere-plane" : "sphere-sphere") << " e " << c.restitution << " vt " << c.tangentialSpeed;
}

std::vector<LiggghtsCase> readCases() {
  std::ifstream in(ICEBOND_TEST_DATA_DIR "/liggghts/oblique_impacts.csv");
  std::vector<LiggghtsCase> cases;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {  // the column names
      header = false;
      continue;
    }
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    std::string mode;
    LiggghtsCase c;
    row >> mode >> c.restitution >> c.normalSpeed >> c.tangentialSpeed >> c.dt >> c.restitutionMeasured >>
        c.tangentialVelocityAfter >> c.spinAfter;
    c.plane = mode == "sphere-plane";
    if (row) cases.push_back(c);
  }
  return cases;
}

std::string caseName(const ::testing::TestParamInfo<LiggghtsCase>& info) {
  const LiggghtsCase& c = info.param;
  char name[96];
  std::snprintf(name, sizeof name, "%s_e%02d_vt%02d", c.plane ? "SpherePlane" : "SphereSphere",
                int(std::lround(10 * c.restitution)), int(std::lround(10 * c.tangentialSpeed)));
  return name;
}

}  // namespace

TEST(LiggghtsObliqueReference, HasEveryCase) {
  // sphere-sphere and sphere-plane, e = 0.5 and 0.1, sticking and sliding: 8 rows
  EXPECT_EQ(readCases().size(), 8u) << "tests/data/liggghts/oblique_impacts.csv";
}

class LiggghtsOblique : public ::testing::TestWithParam<LiggghtsCase> {};
TEST_P(LiggghtsOblique, TangentialVelocityAndSpinMatchLiggghts) {
  const LiggghtsCase& c = GetParam();
  ImpactSetup s;  // the scene's defaults: R 0.38 m, ice::defaultIce(), no gravity
  s.sphereOnPlane = c.plane;
  s.sphere.restitution = c.restitution;
  s.plane.restitution = c.restitution;
  s.approachSpeed = c.normalSpeed;
  s.tangentialSpeed = c.tangentialSpeed;
  s.timeStep = c.dt;
  s.restitutionModel = ice::RestitutionModel::LiggghtsUnclipped;
  const ImpactResult r = runImpact(s);
  std::printf("%s e %.1f vt %.1f: restitution %.5f (LIGGGHTS %.5f), v_t %.6f m/s (%.6f, %+.1e), spin %.5f rad/s "
              "(%.5f, %+.1e)\n",
              c.plane ? "sphere-plane " : "sphere-sphere", c.restitution, c.tangentialSpeed, r.restitution,
              c.restitutionMeasured, r.tangentialVelocityAfter, c.tangentialVelocityAfter,
              r.tangentialVelocityAfter / c.tangentialVelocityAfter - 1, r.spinAfter, c.spinAfter,
              r.spinAfter / c.spinAfter - 1);
  EXPECT_NEAR(r.tangentialVelocityAfter, c.tangentialVelocityAfter, 0.005 * std::abs(c.tangentialVelocityAfter));
  EXPECT_NEAR(r.spinAfter, c.spinAfter, 0.005 * std::abs(c.spinAfter));
  EXPECT_NEAR(r.restitution, c.restitutionMeasured, 0.005 * c.restitutionMeasured);
}
INSTANTIATE_TEST_SUITE_P(Recorded, LiggghtsOblique, ::testing::ValuesIn(readCases()), caseName);
