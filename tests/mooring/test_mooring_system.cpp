// The mooring system as a hull load: a symmetric spread at rest, its stiffness against the analytic
// catenary derivative, the dynamic lines against the statics, line failure, and input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/validation.h"
#include "mooring/mooring_system.h"

using namespace icebond::mooring;

namespace {

// n lines evenly spaced, line 1 at +x; short chains in 50 m of water.
MooringSystemConfig spread(int n, MooringModel model, int segments = 20) {
  MooringSystemConfig c;
  c.environment.waterDepth = 50.0;
  c.model = model;
  LineProperties p;
  p.name = "test chain";
  p.diameter = 0.05;
  p.massPerLength = 50.0;
  p.axialStiffness = 1e8;
  p.tangentialAddedMassCoefficient = 0.5;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    MooringLineDefinition l;
    l.properties = p;
    l.unstretchedLength = 100.0;
    l.segmentCount = segments;
    l.fairlead = Eigen::Vector3d(2.0 * std::cos(a), 2.0 * std::sin(a), -5.0);
    l.anchor = Eigen::Vector3d(82.0 * std::cos(a), 82.0 * std::sin(a), -50.0);
    c.lines.push_back(l);
  }
  return c;
}

HullState stateAt(double t, const Eigen::Vector3d& offset, const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero()) {
  HullState s;
  s.time = t;
  s.position.head<3>() = offset;
  s.velocity.head<3>() = velocity;
  s.pose = Eigen::Isometry3d::Identity();
  s.pose.translation() = offset;
  return s;
}

}  // namespace

TEST(MooringSystem, SymmetricSpreadAtRestHasEqualPretensionsAndNoNetHorizontalForce) {
  // statics
  MooringSystem statics(spread(6, MooringModel::QuasiStaticCatenary));
  const auto sols = statics.staticSolutions(Eigen::Isometry3d::Identity());
  for (const auto& s : sols) EXPECT_NEAR(s.topTension(), sols[0].topTension(), 1e-9 * sols[0].topTension());
  const Vector6d w0 = statics.staticWrench(Eigen::Isometry3d::Identity());
  EXPECT_LT(w0.head<2>().norm(), 1e-9 * sols[0].topTension());
  EXPECT_NEAR(w0(2), -6 * sols[0].verticalForce, 1e-9 * sols[0].verticalForce);
  EXPECT_LT(w0.tail<3>().norm(), 1e-8 * sols[0].topTension());
  // dynamic lines settled at rest: the same within the discretisation
  MooringSystem dynamic(spread(6, MooringModel::LumpedMass));
  dynamic.settle(Eigen::Isometry3d::Identity(), 20.0, 1.0);
  const Vector6d w = dynamic.wrench(stateAt(0, Eigen::Vector3d::Zero()));
  const auto names = dynamic.columns();
  ASSERT_EQ(names.size(), 6u);
  EXPECT_EQ(names[0], "tension_line01_N");
  const auto t = dynamic.values();
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(t[i], t[0], 1e-6 * t[0]);
    EXPECT_NEAR(t[i], sols[0].topTension(), 0.01 * sols[0].topTension());
  }
  std::printf("pretension: catenary %.1f N, lumped mass %.1f N; net horizontal force %.3e N\n", sols[0].topTension(),
              t[0], w.head<2>().norm());
  EXPECT_LT(w.head<2>().norm(), 1e-6 * t[0]);
}

TEST(MooringSystem, SurgeStiffnessEqualsTheCatenaryDerivative) {
  MooringSystem system(spread(6, MooringModel::QuasiStaticCatenary));
  const Matrix6d k = system.stiffness(Eigen::Isometry3d::Identity());
  // independent reference: per line, dH/dx from the inverse of Jonkman's analytic span Jacobian,
  // projected on surge, plus the geometric term H / span for the transverse part
  double reference = 0;
  const auto sols = system.staticSolutions(Eigen::Isometry3d::Identity());
  for (int i = 0; i < system.lineCount(); ++i) {
    const auto& d = system.config().lines[i];
    const Eigen::Vector3d r = system.fairleadWorld(i, Eigen::Isometry3d::Identity()) - d.anchor;
    const double span = std::hypot(r.x(), r.y()), c = r.x() / span, s = r.y() / span;
    const Eigen::Matrix2d kl = catenaryForceJacobian(system.catenaryLine(i), sols[i]);
    reference += kl(0, 0) * c * c + sols[i].horizontalForce / span * s * s;
  }
  std::printf("surge stiffness: system finite difference %.3f N/m, analytic %.3f N/m\n", k(0, 0), reference);
  EXPECT_NEAR(k(0, 0), reference, 1e-5 * reference);
  EXPECT_NEAR(k(1, 1), k(0, 0), 1e-5 * reference);  // a spread of 6 is isotropic
  EXPECT_NEAR(k(0, 1), 0.0, 1e-5 * reference);
  EXPECT_GT(k(2, 2), 0.0);
}

TEST(MooringSystem, DynamicLinesReproduceTheStaticSurgeStiffness) {
  // settled dynamic lines at +-0.5 m surge: force difference over 1 m vs the catenary secant.
  // 40 segments of 2.5 m: with 20 segments of 5 m the coarse touchdown gives -4 %, 80 give -0.07 %
  const Eigen::Vector3d offset(0.5, 0, 0);
  MooringSystem plus(spread(6, MooringModel::LumpedMass, 40)), minus(spread(6, MooringModel::LumpedMass, 40));
  Eigen::Isometry3d pp = Eigen::Isometry3d::Identity(), pm = Eigen::Isometry3d::Identity();
  pp.translation() = offset;
  pm.translation() = -offset;
  plus.settle(pp, 80.0, 1.0);
  minus.settle(pm, 80.0, 1.0);
  const double fPlus = plus.wrench(stateAt(0, offset))(0), fMinus = minus.wrench(stateAt(0, -offset))(0);
  const double dynamicK = -(fPlus - fMinus) / 1.0;
  const double staticK =
      -(plus.staticWrench(pp)(0) - plus.staticWrench(pm)(0)) / 1.0;  // same secant on the catenary
  std::printf("secant surge stiffness over +-0.5 m: lumped mass %.2f N/m, catenary %.2f N/m\n", dynamicK, staticK);
  EXPECT_NEAR(dynamicK, staticK, 0.02 * staticK);
}

TEST(MooringSystem, LineFailsAtATimeAndTheOthersGoOn) {
  auto config = spread(6, MooringModel::LumpedMass, 10);
  config.lines[0].failure.time = 0.5;  // line 1, anchored at +x
  MooringSystem system(config);
  system.settle(Eigen::Isometry3d::Identity(), 10.0, 1.0);
  // a 1-DOF surge hull of 2e5 kg driven by the mooring alone
  const double mass = 2e5, dt = 0.01;
  double x = 0, v = 0;
  for (int k = 0; k < 300; ++k) {
    const HullState s0 = stateAt(k * dt, {x, 0, 0}, {v, 0, 0});
    const double fx = system.wrench(s0)(0);
    v += dt * fx / mass;
    x += dt * v;
    system.advance(s0, stateAt((k + 1) * dt, {x, 0, 0}, {v, 0, 0}), dt);
  }
  ASSERT_EQ(system.failureEvents().size(), 1u);
  EXPECT_EQ(system.failureEvents()[0].line, 0);
  EXPECT_EQ(system.failureEvents()[0].reason, "time");
  EXPECT_NEAR(system.failureEvents()[0].time, 0.5, dt + 1e-9);
  EXPECT_TRUE(system.failed(0));
  EXPECT_EQ(system.values()[0], 0.0);
  for (int i = 1; i < 6; ++i) EXPECT_GT(system.values()[i], 1e3);
  // without line 1 the spread pulls the hull towards -x
  std::printf("after line 1 failed at 0.5 s: surge %.3f m at 3 s; line 4 tension %.0f N\n", x, system.values()[3]);
  EXPECT_LT(x, -0.05);
  // its fairlead end was released: the broken line falls towards the seabed
  EXPECT_LT(system.line(0).nodePosition(system.line(0).segmentCount()).z(), -5.5);
}

TEST(MooringSystem, LineFailsAboveATension) {
  auto config = spread(6, MooringModel::LumpedMass, 10);
  MooringSystem probe(config);
  const double pretension = probe.values()[3];
  config.lines[3].failure.tension = 1.10 * pretension;  // line 4, anchored at -x
  MooringSystem system(config);
  system.settle(Eigen::Isometry3d::Identity(), 10.0, 1.0);
  // pull the hull gently towards +x (prescribed motion x = a t^2 / 2, a = 0.02 m/s^2: no snap loads)
  const double dt = 0.01, a = 0.02;
  for (int k = 0; k < 3000 && system.failureEvents().empty(); ++k) {
    const double t0 = k * dt, t1 = (k + 1) * dt;
    const HullState s0 = stateAt(t0, {0.5 * a * t0 * t0, 0, 0}, {a * t0, 0, 0});
    const HullState s1 = stateAt(t1, {0.5 * a * t1 * t1, 0, 0}, {a * t1, 0, 0});
    system.wrench(s0);
    system.advance(s0, s1, dt);
  }
  ASSERT_EQ(system.failureEvents().size(), 1u);
  const auto& e = system.failureEvents()[0];
  std::printf("line 4 failed at %.2f s with %.0f N (threshold %.0f N)\n", e.time, e.tension, 1.1 * pretension);
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.reason, "tension");
  EXPECT_GT(e.tension, 1.10 * pretension);
  EXPECT_LT(e.tension, 1.15 * pretension);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(system.failed(i), i == 3) << "line " << i + 1;
  }
}

TEST(MooringSystem, BadInputNamesParameterValueAndRange) {
  auto expectError = [](MooringSystemConfig c, const std::string& what) {
    try {
      MooringSystem s(c);
      FAIL() << "accepted: " << what;
    } catch (const icebond::ParameterError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(what), std::string::npos) << m;
      EXPECT_NE(m.find("allowed"), std::string::npos) << m;
    }
  };
  auto c = spread(3, MooringModel::LumpedMass);
  c.lines[1].properties.axialStiffness = -5e7;
  expectError(c, "axialStiffness");
  c = spread(3, MooringModel::LumpedMass);
  c.lines[2].unstretchedLength = 60.0;  // chord to the anchor is 91.8 m
  expectError(c, "line 3 parameter 'unstretchedLength");
  c = spread(3, MooringModel::LumpedMass);
  c.lines[0].fairlead.z() = -60.0;  // seabed at -50 m
  expectError(c, "line 1 fairlead z");
  c = spread(3, MooringModel::LumpedMass);
  c.environment.waterDepth = -1;
  expectError(c, "waterDepth");
}

TEST(MooringSystem, DynamicWrenchAtAPitchedOffsetPoseMatchesTheCatenary) {
  // surge 1 m, heave -0.3 m, pitch 2 deg, yaw 3 deg: forces and moments about the moved reference point
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(3 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(2 * M_PI / 180, Eigen::Vector3d::UnitY()))
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(1.0, 0.0, -0.3);
  MooringSystem system(spread(6, MooringModel::LumpedMass, 40), pose);
  system.settle(pose, 25.0, 1.0);
  HullState s;
  s.pose = pose;
  const Vector6d dynamic = system.wrench(s);
  const Vector6d statics = system.staticWrench(pose);
  const double forceScale = statics.head<3>().norm(), momentScale = 2.0 * forceScale;  // fairlead arms ~ 5 m
  std::printf("dynamic wrench  %.1f %.1f %.1f | %.1f %.1f %.1f\nstatic wrench   %.1f %.1f %.1f | %.1f %.1f %.1f\n",
              dynamic(0), dynamic(1), dynamic(2), dynamic(3), dynamic(4), dynamic(5), statics(0), statics(1),
              statics(2), statics(3), statics(4), statics(5));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(dynamic(i), statics(i), 0.005 * forceScale) << "force " << i;
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(dynamic(i), statics(i), 0.005 * momentScale) << "moment " << i;
}

TEST(MooringSystem, Oc3HywindStiffnessMatchesThePublishedLinearisedValues) {
  // OC3-Hywind mooring (Jonkman 2010, "Definition of the Floating System for Phase IV of OC3",
  // NREL/TP-500-47535, section 5): 3 lines 120 deg apart, line 1 at 180 deg, depth 320 m, fairleads
  // r = 5.2 m at z = -70 m, anchors at r = 853.87 m, L = 902.2 m, 77.7066 kg/m (0.09 m diameter,
  // submerged 698.094 N/m), EA = 384,243,000 N; its Eq. 5-3 linearised stiffness about the rest
  // position (without the extra yaw spring of the delta connection): K11 = 41,180 N/m,
  // K33 = 11,940 N/m, K15 = -2,821,000 N/rad, K55 = 311,100,000 N m/rad, K66 = 11,560,000 N m/rad.
  MooringSystemConfig c;
  c.environment.waterDepth = 320.0;
  c.environment.gravity = 9.80665;
  c.model = MooringModel::QuasiStaticCatenary;
  LineProperties p;
  p.name = "OC3 chain";
  p.diameter = 0.09;
  p.massPerLength = 77.7066;
  p.axialStiffness = 384.243e6;
  for (int i = 0; i < 3; ++i) {
    const double a = M_PI + 2 * M_PI * i / 3;
    MooringLineDefinition l;
    l.properties = p;
    l.unstretchedLength = 902.2;
    l.fairlead = Eigen::Vector3d(5.2 * std::cos(a), 5.2 * std::sin(a), -70.0);
    l.anchor = Eigen::Vector3d(853.87 * std::cos(a), 853.87 * std::sin(a), -320.0);
    c.lines.push_back(l);
  }
  MooringSystem system(c);
  EXPECT_NEAR(p.submergedWeightPerLength(1025.0, 9.80665), 698.094, 0.01);
  const Matrix6d k = system.stiffness(Eigen::Isometry3d::Identity());
  std::printf("OC3-Hywind: K11 %.0f (41180) K33 %.0f (11940) K15 %.4g (-2.821e6) K55 %.4g (3.111e8) K66 %.4g (1.156e7)\n",
              k(0, 0), k(2, 2), k(0, 4), k(4, 4), k(5, 5));
  EXPECT_NEAR(k(0, 0), 41180.0, 0.005 * 41180.0);
  EXPECT_NEAR(k(1, 1), 41180.0, 0.005 * 41180.0);
  EXPECT_NEAR(k(2, 2), 11940.0, 0.005 * 11940.0);
  EXPECT_NEAR(k(0, 4), -2.821e6, 0.005 * 2.821e6);
  EXPECT_NEAR(k(4, 4), 3.111e8, 0.005 * 3.111e8);
  EXPECT_NEAR(k(5, 5), 1.156e7, 0.005 * 1.156e7);
}

TEST(MooringSystem, SubSteppingGivesTheSameTensionsForAnyHullStep) {
  // prescribed surge x = 0.5 m (1 - cos(2 pi t / 10 s)) for 10 s: hull steps of 1e-4 s (one line step per hull
  // step) and 0.05 s (many sub-steps with interpolated fairleads) give the same tension history
  auto run = [](double dt, std::vector<double>& samples) {
    auto config = spread(6, MooringModel::LumpedMass, 20);
    for (auto& l : config.lines) l.properties.internalDampingRatio = 0.5;  // no ringing axial waves
    MooringSystem system(config);
    system.settle(Eigen::Isometry3d::Identity(), 10.0, 1.0);
    const double omega = 2 * M_PI / 10.0;
    auto at = [&](double t) {
      return stateAt(t, {0.5 * (1 - std::cos(omega * t)), 0, 0}, {0.5 * omega * std::sin(omega * t), 0, 0});
    };
    const int steps = static_cast<int>(std::lround(10.0 / dt));
    const int every = static_cast<int>(std::lround(0.5 / dt));
    for (int k = 0; k < steps; ++k) {
      const HullState s0 = at(k * dt), s1 = at((k + 1) * dt);
      system.wrench(s0);
      system.advance(s0, s1, dt);
      if ((k + 1) % every == 0) samples.push_back(system.values()[0]);
    }
    return system.lineTimeStep();
  };
  std::vector<double> fine, coarse;
  const double lineStep = run(1e-4, fine);
  run(0.05, coarse);
  ASSERT_EQ(fine.size(), coarse.size());
  ASSERT_LT(1e-4, lineStep);
  ASSERT_GT(0.05, 5 * lineStep);  // the coarse run really sub-steps
  double worst = 0, scale = 0;
  for (std::size_t i = 0; i < fine.size(); ++i) {
    worst = std::max(worst, std::abs(fine[i] - coarse[i]));
    scale = std::max(scale, fine[i]);
  }
  std::printf("line step %.2e s: largest tension difference between hull steps 1e-4 s and 0.05 s: %.1f N of %.0f N\n",
              lineStep, worst, scale);
  EXPECT_LT(worst, 0.01 * scale);  // the O(dt) difference of line steps 1e-4 s and 8.9e-4 s
}

// The lines as pictures see them (linePolyline): the catenary's polyline runs from the anchor to the
// fairlead at the pose with the top tension at its end; the lumped-mass polyline is the nodes, and
// its end tension is the last segment's spring.
TEST(MooringSystem, PolylinesRunAnchorToFairleadWithTheirTensions) {
  MooringSystem statics(spread(3, MooringModel::QuasiStaticCatenary));
  const HullState moved = stateAt(0, Eigen::Vector3d(3, 1, 0));
  statics.wrench(moved);
  std::vector<Eigen::Vector3d> p;
  std::vector<double> t;
  for (int i = 0; i < 3; ++i) {
    statics.linePolyline(i, p, t, 21);
    ASSERT_EQ(p.size(), 21u);
    ASSERT_EQ(t.size(), 21u);
    EXPECT_LT((p.front() - statics.config().lines[i].anchor).norm(), 1e-9);
    EXPECT_LT((p.back() - statics.fairleadWorld(i, moved.pose)).norm(), 1e-6);
    EXPECT_NEAR(t.back(), statics.topTension(i), 1e-6 * statics.topTension(i));
  }
  statics.failLine(0, 0.0, "time");
  statics.linePolyline(0, p, t);
  EXPECT_TRUE(p.empty()) << "a failed quasi-static line has no shape";
  MooringSystem dynamic(spread(3, MooringModel::LumpedMass, 10));
  dynamic.linePolyline(1, p, t);
  ASSERT_EQ(p.size(), 11u);
  EXPECT_EQ(p.back(), dynamic.line(1).nodePosition(10));
  EXPECT_EQ(t.back(), dynamic.line(1).segmentTension(9));
  EXPECT_EQ(t[3], 0.5 * (dynamic.line(1).segmentTension(2) + dynamic.line(1).segmentTension(3)));
}
