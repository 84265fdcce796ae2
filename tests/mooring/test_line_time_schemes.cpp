// The lumped-mass line's time schemes (mooring/lumped_mass_line.h): a mass hanging on one taut segment is
// a damped oscillator with a closed-form solution, m z'' + c z' + k z = -(k l + w). Every scheme follows
// it, and its error falls with the step as the scheme's order says: 1 for forward and symplectic Euler,
// 2 for Heun and RK2 (midpoint), 4 for RK4 (error ratio 2^p when the step halves). MoorDyn files naming
// RK2 or RK4 run, and give the elastic catenary at rest like the default scheme.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <sstream>

#include "common/validation.h"
#include "mooring/lumped_mass_line.h"
#include "mooring/moordyn_reader.h"
#include "mooring/mooring_system.h"

using namespace icebond::mooring;

namespace {

struct Oscillator {
  double m, c, k, zEquilibrium;
};

// One segment (node 0 fixed at the origin, node 1 free below it): no drag, no seabed within reach.
LumpedMassLine hangingMass(Oscillator& o) {
  LineProperties p;
  p.diameter = 0.1;
  p.massPerLength = 100.0;
  p.axialStiffness = 1e6;
  p.internalDamping = 2e4;
  p.normalDragCoefficient = 0.0;
  p.tangentialDragCoefficient = 0.0;
  p.tangentialAddedMassCoefficient = 0.5;
  MooringEnvironment env;
  env.waterDepth = 1000.0;
  // (the stable-step estimate counts the seabed's damping on every node, which would overdamp the
  // highest mode: without it the mode is underdamped, where the schemes' stability regions differ most)
  env.seabedDamping = 0.0;
  const double l = 10.0;
  LumpedMassLine line(p, env, l, 1);
  line.setEndCondition(LineEnd::A, EndCondition::Fixed);
  line.setEndCondition(LineEnd::B, EndCondition::Free);
  // node 1 carries half the segment: its mass, added mass along the (vertical) tangent, and weight
  const double area = p.crossSectionArea();
  o.m = p.massPerLength * l / 2 + env.waterDensity * area * l / 2 * p.tangentialAddedMassCoefficient;
  o.k = p.axialStiffness / l;
  o.c = p.internalDamping / l;
  const double w = p.submergedWeightPerLength(env.waterDensity, env.gravity) * l / 2;
  o.zEquilibrium = -l - w / o.k;
  return line;
}

// z(t) of the underdamped oscillator released at rest from z0
double exactZ(const Oscillator& o, double z0, double t) {
  const double omega0 = std::sqrt(o.k / o.m), zeta = o.c / (2 * std::sqrt(o.k * o.m));
  const double omegaD = omega0 * std::sqrt(1 - zeta * zeta), a = z0 - o.zEquilibrium;
  return o.zEquilibrium + a * std::exp(-zeta * omega0 * t) * (std::cos(omegaD * t) + zeta * omega0 / omegaD * std::sin(omegaD * t));
}

double errorAfter(LineTimeScheme scheme, double dt, double tEnd) {
  Oscillator o{};
  LumpedMassLine line = hangingMass(o);
  line.setTimeScheme(scheme);
  const double z0 = o.zEquilibrium - 0.05;  // stays taut: the stretch is 0.06 m at equilibrium
  line.setShape({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, z0)});
  const long steps = std::lround(tEnd / dt);
  for (long s = 0; s < steps; ++s) line.step(dt);
  return std::abs(line.nodePosition(1).z() - exactZ(o, z0, steps * dt));
}

}  // namespace

TEST(LineTimeSchemes, HangingMassConvergesAtEachSchemesOrder) {
  Oscillator o{};
  hangingMass(o);
  const double period = 2 * M_PI / std::sqrt(o.k / o.m);
  const double tEnd = 3 * period, dt = period / 200;
  const struct {
    LineTimeScheme scheme;
    double order;
  } cases[] = {{LineTimeScheme::SymplecticEuler, 1}, {LineTimeScheme::Euler, 1}, {LineTimeScheme::Heun, 2},
               {LineTimeScheme::RK2, 2}, {LineTimeScheme::RK4, 4}};
  for (const auto& c : cases) {
    SCOPED_TRACE(lineTimeSchemeName(c.scheme));
    const double e1 = errorAfter(c.scheme, dt, tEnd), e2 = errorAfter(c.scheme, dt / 2, tEnd);
    const double observed = std::log2(e1 / e2);
    EXPECT_NEAR(observed, c.order, 0.3) << "errors " << e1 << " and " << e2 << " m";
    EXPECT_LT(e2, 0.05 * 0.05) << "within 5 % of the 0.05-m release amplitude";
  }
}

// The scheme's stability polynomial sets the step: on a lightly damped line RK4 allows a larger one than
// RK2, which allows a larger one than forward Euler (whose region barely reaches the imaginary axis); and
// each runs stably at its stableTimeStep().
TEST(LineTimeSchemes, StableStepsFollowTheStabilityRegions) {
  Oscillator o{};
  double steps[5];
  const LineTimeScheme schemes[] = {LineTimeScheme::SymplecticEuler, LineTimeScheme::Euler, LineTimeScheme::Heun,
                                    LineTimeScheme::RK2, LineTimeScheme::RK4};
  for (int k = 0; k < 5; ++k) {
    LumpedMassLine line = hangingMass(o);
    line.setTimeScheme(schemes[k]);
    steps[k] = line.stableTimeStep();
    line.setShape({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, o.zEquilibrium - 0.05)});
    for (int s = 0; s < 20000; ++s) line.step(steps[k]);
    EXPECT_NEAR(line.nodePosition(1).z(), o.zEquilibrium, 1e-6) << lineTimeSchemeName(schemes[k]) << " settles";
  }
  EXPECT_DOUBLE_EQ(steps[2], steps[3]) << "Heun and RK2 share their stability polynomial";
  EXPECT_GT(steps[4], steps[3]);
  EXPECT_GT(steps[3], steps[1]);
}

namespace {
std::string withScheme(const std::string& scheme) {
  std::ifstream in(std::string(ICEBOND_TEST_DATA_DIR) + "/mooring/three_line_chain.dat");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string options = "---------------------- OPTIONS -----------------------------------------\n";
  s.insert(s.find(options) + options.size(), scheme + "      tScheme      - time integrator\n");
  return s;
}
}  // namespace

// A MoorDyn file's tScheme: each explicit one-step scheme is read and, settled for 30 s and run 5 s more
// with the fairleads held, keeps the elastic catenary's fairlead tension within 0.1 % (as the default scheme does,
// MooringDriver.AtRestMatchesTheAnalyticCatenary); the multi-step and implicit schemes are refused by name.
TEST(LineTimeSchemes, MoorDynFilesRunWithRk2AndRk4) {
  for (const char* scheme : {"RK2", "rk4", "Heun", "Euler"}) {
    SCOPED_TRACE(scheme);
    std::istringstream file(withScheme(scheme));
    MooringSystemConfig c = parseMoorDyn(file, "three_line_chain.dat").config;
    EXPECT_NE(c.timeScheme, LineTimeScheme::SymplecticEuler);
    MooringSystem sys(c);
    MooringSystemConfig statics = c;
    statics.model = MooringModel::QuasiStaticCatenary;
    const auto sols = MooringSystem(statics).staticSolutions(Eigen::Isometry3d::Identity());
    icebond::hydro::HullState rest;
    rest.pose = Eigen::Isometry3d::Identity();
    sys.settle(rest.pose, 30.0, 0.5);  // the initial condition, as the driver relaxes it
    for (int k = 0; k < 50; ++k) sys.advance(rest, rest, 0.1);
    for (int i = 0; i < sys.lineCount(); ++i)
      EXPECT_NEAR(sys.topTension(i), sols[i].topTension(), 1e-3 * sols[i].topTension()) << "line " << i + 1;
  }
  for (const char* scheme : {"AB3", "LEuler2", "BEuler1"}) {
    std::istringstream file(withScheme(scheme));
    try {
      parseMoorDyn(file, "three_line_chain.dat");
      ADD_FAILURE() << scheme << " accepted";
    } catch (const icebond::ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'tScheme' = ") + scheme + " is not supported: allowed Euler, Heun, RK2, RK4"),
                std::string::npos) << e.what();
    }
  }
}
