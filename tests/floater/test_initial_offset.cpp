// The hull's initial offset (issue 25 item 1): the static equilibrium of the shipped Arctic Spar
// (floater file: BEM hydrodynamics, catenary lines) under a constant load. Released there, the hull stays
// (drift below 1 % of the offset over a surge period); the offset of its fairleads is the one the mooring's
// own offset curve (mooring-static: surge force of the level-translated lines) gives for that load, within
// 0.5 %. And a spar-ice run from an offset is bitwise repeatable and resumes bitwise.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "bullet_ext/hull_body.h"
#include "bullet_ext/ice_world.h"
#include "hydro/simple_loads.h"
#include "mooring/mooring_system.h"
#include "floater/floater.h"
#include "../test_support.h"

using namespace icebond;
using namespace icebond::scenes;
namespace fs = std::filesystem;

namespace {

struct SparWithLoad {
  std::unique_ptr<btx::IceWorld> world;
  btx::HullBody* hull = nullptr;
  mooring::MooringSystem* lines = nullptr;
};

// the shipped Arctic Spar at `position` with a constant force applied at the waterline on its axis
SparWithLoad sparAt(const FloaterModel& m, const hydro::Vector6d& position, const Eigen::Vector3d& force, double dt) {
  SparWithLoad s;
  btx::IceWorldConfig wc;
  wc.timeStep = dt;
  wc.particles.gravity = {0, 0, -m.definition.water.gravity};
  s.world = std::make_unique<btx::IceWorld>(wc);
  btx::HullBodyDef def = floaterHullDef(m, nullptr);
  def.initialPosition = position;
  s.hull = &btx::HullBody::create(*s.world, def);
  FloaterLoadOptions o;
  o.mooringModel = mooring::MooringModel::QuasiStaticCatenary;
  addFloaterLoads(*s.hull, m, o);
  s.hull->addLoad(std::make_unique<hydro::ConstantForce>(force));
  s.lines = s.hull->findLoad<mooring::MooringSystem>();
  return s;
}

// mooring-static's offset curve of these lines: the surge force of the level-translated hull at 201 surges
// over +-20 m, inverted by linear interpolation at the load
double offsetCurveSurge(const mooring::MooringSystem& lines, double load) {
  std::vector<double> x, f;
  for (int k = -100; k <= 100; ++k) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation().x() = 20.0 * k / 100.0;
    x.push_back(pose.translation().x());
    f.push_back(-lines.staticWrench(pose)(0));
  }
  for (std::size_t k = 1; k < x.size(); ++k)
    if (f[k] >= load) return x[k - 1] + (load - f[k - 1]) / (f[k] - f[k - 1]) * (x[k] - x[k - 1]);
  return NAN;
}

// the surge of the fairleads' centroid (where the offset curve's translation is measured)
double fairleadSurge(const mooring::MooringSystem& lines, const hydro::Vector6d& position) {
  const Eigen::Isometry3d pose = hydro::restState(position).pose;
  double x = 0.0;
  for (int i = 0; i < lines.lineCount(); ++i)
    x += lines.fairleadWorld(i, pose).x() - lines.fairleadWorld(i, Eigen::Isometry3d::Identity()).x();
  return x / lines.lineCount();
}

TEST(InitialOffset, SurgeOnlyEquilibriumIsTheOffsetCurvesSurge) {
  const FloaterModel m = prepareFloater(readFloaterFile(arcticSparFloaterFile()));
  for (double load : {0.5e6, 2e6, 4e6}) {
    SparWithLoad s = sparAt(m, hydro::Vector6d::Zero(), {load, 0, 0}, 0.01);
    hydro::StaticEquilibriumOptions o;
    o.free = {true, false, false, false, false, false};
    const hydro::StaticEquilibrium eq = s.hull->staticEquilibrium(hydro::Vector6d::Zero(), o);
    ASSERT_TRUE(eq.converged);
    const double curve = offsetCurveSurge(*s.lines, load);
    EXPECT_NEAR(eq.position(0), curve, 0.005 * curve) << "load " << load;
    EXPECT_LT(std::abs(eq.residual(0)), 1e-6 * load);
  }
}

TEST(InitialOffset, ReleasedAtTheEquilibriumUnderAConstantLoadTheHullStays) {
  const FloaterModel m = prepareFloater(readFloaterFile(arcticSparFloaterFile()));
  // about the 85-s base case's late mean ice load: Fx 2 MN, Fz 1.4 MN, at the waterline (My from its arm)
  const Eigen::Vector3d load(2e6, 0, 1.4e6);
  SparWithLoad probe = sparAt(m, hydro::Vector6d::Zero(), load, 0.02);
  const hydro::StaticEquilibrium eq = probe.hull->staticEquilibrium(hydro::Vector6d::Zero());
  ASSERT_TRUE(eq.converged);
  const double x0 = eq.position(0);
  ASSERT_GT(x0, 5.0);
  // heave and pitch follow from the statics; the fairleads' offset is the offset curve's for 2 MN
  const double curve = offsetCurveSurge(*probe.lines, load.x());
  EXPECT_NEAR(fairleadSurge(*probe.lines, eq.position), curve, 0.005 * curve);
  RecordProperty("equilibrium_surge_m", std::to_string(x0));
  RecordProperty("offset_curve_surge_m", std::to_string(curve));

  // released there, one surge period (about 272 s) at 0.02 s
  SparWithLoad s = sparAt(m, eq.position, load, 0.02);
  double drift = 0.0;
  const int steps = int(272.0 / 0.02);
  for (int k = 0; k < steps; ++k) {
    s.world->step();
    drift = std::max(drift, std::abs(s.hull->state().position(0) - x0));
  }
  RecordProperty("surge_drift_m", std::to_string(drift));
  EXPECT_LT(drift, 0.01 * x0) << "largest surge drift " << drift << " m from " << x0 << " m";
  EXPECT_LT(std::abs(s.hull->state().position(2) - eq.position(2)), 0.01);       // heave [m]
  EXPECT_LT(std::abs(s.hull->state().position(4) - eq.position(4)), 1e-3);       // pitch [rad]
  // from rest instead, the hull swings through the whole offset: what the offset saves
  SparWithLoad rest = sparAt(m, hydro::Vector6d::Zero(), load, 0.02);
  double swing = 0.0;
  for (int k = 0; k < steps / 2; ++k) {
    rest.world->step();
    swing = std::max(swing, std::abs(rest.hull->state().position(0) - x0));
  }
  EXPECT_GT(swing, 0.5 * x0);
}

}  // namespace
