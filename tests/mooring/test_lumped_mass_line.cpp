// The lumped-mass line (Hall & Goupee 2015): settles to the analytic catenary, carries axial waves
// at sqrt(EA/m), and seabed friction holds or slides.
#include <gtest/gtest.h>

#include <cmath>

#include "mooring/catenary.h"
#include "mooring/lumped_mass_line.h"

using namespace icebond::mooring;

namespace {

LineProperties testChain() {
  LineProperties p;
  p.name = "test chain";
  p.diameter = 0.05;
  p.massPerLength = 50.0;
  p.axialStiffness = 1e8;
  p.normalDragCoefficient = 1.2;
  p.tangentialDragCoefficient = 0.05;
  p.normalAddedMassCoefficient = 1.0;
  p.tangentialAddedMassCoefficient = 0.5;
  return p;
}

MooringEnvironment shallow() {
  MooringEnvironment e;
  e.waterDepth = 50.0;
  return e;
}

struct SettleCase {
  const char* name;
  double ea, x, z;  // fairlead at (x, 0, -50 + z), anchor at (0, 0, -50)
};

}  // namespace

class SettlesToCatenary : public ::testing::TestWithParam<SettleCase> {};

TEST_P(SettlesToCatenary, FairleadForcesAndTouchdown) {
  const SettleCase c = GetParam();
  LineProperties p = testChain();
  p.axialStiffness = c.ea;
  const MooringEnvironment env = shallow();
  const double length = 100.0;
  const int segments = 40;
  LumpedMassLine line(p, env, length, segments);
  const Eigen::Vector3d anchor(0, 0, -50), fairlead(c.x, 0, -50 + c.z);
  line.setCatenaryShape(anchor, fairlead);
  // disturb the inner nodes by up to 1 m sideways and vertically, then release at rest
  std::vector<Eigen::Vector3d> shape(line.nodeCount());
  for (int i = 0; i < line.nodeCount(); ++i) {
    const double s = std::sin(M_PI * i / segments);
    shape[i] = line.nodePosition(i) + Eigen::Vector3d(0, 1.0 * s, 0.5 * s);
  }
  line.setShape(shape);
  line.setEndCondition(LineEnd::A, EndCondition::Fixed);
  line.setEndCondition(LineEnd::B, EndCondition::Kinematic);
  line.setSettlingDampingRate(1.0);
  const double dt = line.stableTimeStep();
  for (double t = 0; t < 60.0; t += dt) line.step(dt);
  line.computeForces();
  EXPECT_LT(line.kineticEnergy(), 1e-6);

  // analytic reference
  CatenaryLine cat;
  cat.unstretchedLength = length;
  cat.submergedWeightPerLength = p.submergedWeightPerLength(env.waterDensity, env.gravity);
  cat.axialStiffness = c.ea;
  const CatenarySolution ref = solveCatenary(cat, c.x, c.z);
  const Eigen::Vector3d f = line.endForce(LineEnd::B);
  const double h = std::hypot(f.x(), f.y()), v = -f.z();
  RecordProperty(std::string(c.name) + "_H_rel_error", std::to_string(h / ref.horizontalForce - 1));
  RecordProperty(std::string(c.name) + "_V_rel_error", std::to_string(v / ref.verticalForce - 1));
  std::printf("[%s] H = %.2f N (catenary %.2f, %.3f %%), V = %.2f N (catenary %.2f, %.3f %%)\n", c.name, h,
              ref.horizontalForce, 100 * (h / ref.horizontalForce - 1), v, ref.verticalForce,
              100 * (v / ref.verticalForce - 1));
  EXPECT_NEAR(h, ref.horizontalForce, 0.01 * ref.horizontalForce);
  EXPECT_NEAR(v, ref.verticalForce, 0.01 * ref.verticalForce);

  // touchdown: first node clearly above the seabed, then sqrt(height) interpolated to zero
  // (height grows as (s - s_TD)^2 near the touchdown)
  const double penetration = cat.submergedWeightPerLength / (env.seabedStiffness * p.diameter);
  const double ground = env.seabedLevel() - penetration;
  double touchdown = 0.0;
  if (ref.groundedLength > 0) {
    const double seg = length / segments;
    int j = 1;
    while (j < segments && line.nodePosition(j).z() - ground < 1e-3) ++j;
    const double h1 = std::sqrt(std::max(line.nodePosition(j).z() - ground, 0.0));
    const double h2 = std::sqrt(line.nodePosition(j + 1).z() - ground);
    touchdown = seg * j - h1 * seg / (h2 - h1);
    std::printf("[%s] touchdown s = %.3f m (catenary %.3f m, %.3f %% of L)\n", c.name, touchdown, ref.groundedLength,
                100 * (touchdown - ref.groundedLength) / length);
    EXPECT_NEAR(touchdown, ref.groundedLength, 0.01 * length);
  } else {
    // fully suspended or taut: no node rests on the seabed
    for (int i = 1; i < line.nodeCount(); ++i) EXPECT_GT(line.nodePosition(i).z(), env.seabedLevel());
  }
}

INSTANTIATE_TEST_SUITE_P(MooringLumpedMassLine, SettlesToCatenary,
                         ::testing::Values(SettleCase{"grounded", 1e8, 80.0, 45.0},
                                           SettleCase{"suspended", 1e8, 86.0, 45.0},
                                           SettleCase{"nearly_taut", 1e7, 87.0, 50.0}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(MooringLumpedMassLine, AxialWaveTravelsAtSqrtEAOverM) {
  LineProperties p = testChain();
  p.normalDragCoefficient = p.tangentialDragCoefficient = 0.0;
  p.normalAddedMassCoefficient = p.tangentialAddedMassCoefficient = 0.0;
  MooringEnvironment env = shallow();
  env.gravity = 0.0;  // weightless, straight and taut
  const double length = 100.0, strain = 1e-3;
  const int segments = 200;
  LumpedMassLine line(p, env, length, segments);
  std::vector<Eigen::Vector3d> shape(line.nodeCount());
  for (int i = 0; i < line.nodeCount(); ++i) shape[i] = Eigen::Vector3d(length * (1 + strain) * i / segments, 0, -20);
  line.setShape(shape);
  line.setEndCondition(LineEnd::A, EndCondition::Fixed);
  line.setEndCondition(LineEnd::B, EndCondition::Kinematic);
  // the fairlead starts moving outwards at v0: a tension step sqrt(EA m) v0 runs to the anchor and
  // doubles on reflection; the anchor segment's tension passes pretension + step at the arrival
  const double v0 = 0.01, c = std::sqrt(p.axialStiffness / p.massPerLength);
  const double pretension = p.axialStiffness * strain, jump = std::sqrt(p.axialStiffness * p.massPerLength) * v0;
  const double dt = 0.2 * line.stableTimeStep();
  double t = 0, arrival = -1, previous = pretension;
  Eigen::Vector3d end = shape.back();
  while (t < 2 * length / c) {
    line.setEndKinematics(LineEnd::B, end, Eigen::Vector3d(v0, 0, 0));
    line.step(dt);
    t += dt;
    end.x() += v0 * dt;
    line.computeForces();
    const double tension = line.segmentTension(0);
    if (previous < pretension + jump && tension >= pretension + jump) {
      arrival = t - dt * (tension - pretension - jump) / (tension - previous);
      break;
    }
    previous = tension;
  }
  ASSERT_GT(arrival, 0.0);
  const double distance = length * (1.0 - 0.5 / segments);  // fairlead node to the anchor segment's middle
  const double measured = distance / arrival;
  std::printf("axial wave speed %.2f m/s, sqrt(EA/m) = %.2f m/s (%.3f %%)\n", measured, c, 100 * (measured / c - 1));
  EXPECT_NEAR(measured, c, 0.02 * c);
}

namespace {

// A straight line resting on the seabed, both ends free, pulled at end B along +x for 4 s.
// Returns the displacement of its centre of mass [m].
double pullResting(double pullOverFriction, double& expectedSliding,
                   SeabedFrictionModel model = SeabedFrictionModel::StickSlip) {
  LineProperties p = testChain();
  p.normalDragCoefficient = p.tangentialDragCoefficient = 0.0;
  p.tangentialAddedMassCoefficient = 0.0;
  MooringEnvironment env = shallow();
  env.seabedFrictionCoefficient = 0.5;
  env.frictionModel = model;
  const double length = 20.0;
  const int segments = 20;
  LumpedMassLine line(p, env, length, segments);
  const double w = p.submergedWeightPerLength(env.waterDensity, env.gravity);
  const double penetration = w / (env.seabedStiffness * p.diameter);
  std::vector<Eigen::Vector3d> shape(line.nodeCount());
  for (int i = 0; i < line.nodeCount(); ++i)
    shape[i] = Eigen::Vector3d(length * i / segments, 0, env.seabedLevel() - penetration);
  line.setShape(shape);
  line.setEndCondition(LineEnd::A, EndCondition::Free);
  line.setEndCondition(LineEnd::B, EndCondition::Free);
  const double dt = line.stableTimeStep();
  for (double t = 0; t < 0.5; t += dt) line.step(dt);  // settle on the seabed
  auto centre = [&] {
    double x = 0, m = 0;
    for (int i = 0; i < line.nodeCount(); ++i) {
      x += line.nodeMass(i) * line.nodePosition(i).x();
      m += line.nodeMass(i);
    }
    return x / m;
  };
  const double x0 = centre();
  const double frictionLimit = env.seabedFrictionCoefficient * w * length;
  const double pull = pullOverFriction * frictionLimit;
  line.setEndExternalForce(LineEnd::B, Eigen::Vector3d(pull, 0, 0));
  const double duration = 4.0;
  for (double t = 0; t < duration; t += dt) line.step(dt);
  expectedSliding = std::max(pull - frictionLimit, 0.0) / (p.massPerLength * length) * 0.5 * duration * duration;
  return centre() - x0;
}

}  // namespace

TEST(MooringLumpedMassLine, SeabedFrictionHoldsBelowMuWeightAndSlidesAbove) {
  double expected = 0;
  const double held = pullResting(0.5, expected);
  std::printf("pull 0.5 mu W: centre moved %.3e m\n", held);
  EXPECT_LT(std::abs(held), 2e-3);  // elastic creep of the stick springs only
  const double slid = pullResting(1.5, expected);
  std::printf("pull 1.5 mu W: centre moved %.4f m, rigid sliding (P - mu W)/M t^2/2 = %.4f m\n", slid, expected);
  EXPECT_NEAR(slid, expected, 0.03 * expected);
}

TEST(MooringLumpedMassLine, MoorDynSaturatedDampingFrictionCreepsUnderAnyPull) {
  // MoorDyn v2's friction is a saturated damper, F = -min(mu FricDamp |v|, mu N) per node (FricDamp
  // does not scale with the node's length or weight): under a pull below mu W the whole line
  // creeps at v = P / (nodes mu FricDamp). This documents the difference from the stick-slip default.
  double unused = 0;
  const double moved = pullResting(0.5, unused, SeabedFrictionModel::MoorDynSaturatedDamping);
  const MooringEnvironment env;
  const double w = (50.0 - 1025.0 * M_PI / 4 * 0.05 * 0.05) * 9.81, pull = 0.5 * 0.5 * w * 20.0;
  const double damping = 21 * 0.5 * env.frictionDamping, mass = 50.0 * 20.0, tau = mass / damping, t = 4.0;
  const double expected = pull / damping * (t - tau * (1 - std::exp(-t / tau)));
  std::printf("MoorDyn friction, pull 0.5 mu W: centre moved %.4f m in 4 s (damper %.4f m)\n", moved, expected);
  EXPECT_NEAR(moved, expected, 0.02 * expected);
}
