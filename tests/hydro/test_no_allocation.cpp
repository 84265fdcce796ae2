// The per-step hull path allocates nothing once set up (STYLE.md / MuJoCo habit): every HullLoad's
// wrench() and advance() and HullDynamics::step() run 2,000 steps under a counting operator new
// (checked to fail when one allocation per step is added). Eigen's dynamic-size matrices allocate
// through malloc, which this does not count; the hot path uses fixed-size Eigen types only.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#include "hydro/added_mass.h"
#include "hydro/hull_dynamics.h"
#include "hydro/hydrostatics.h"
#include "hydro/morison_drag.h"
#include "hydro/radiation_memory.h"
#include "hydro/simple_loads.h"

namespace {
std::atomic<long> gAllocations{0};
std::atomic<bool> gCounting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (gCounting.load(std::memory_order_relaxed)) gAllocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace icebond::hydro;

TEST(HullNoAllocation, LoadsAndIntegratorAllocateNothingPerStep) {
  const HullProfile profile({{-60.0, 18.0}, {-3.0, 18.0}, {4.0, 26.3}, {10.0, 26.3}});
  const WaterProperties water;
  std::vector<double> w;
  std::vector<Matrix6d> b;
  for (int k = 1; k <= 100; ++k) {
    w.push_back(0.05 * k);
    Matrix6d m = Matrix6d::Zero();
    m(0, 0) = m(2, 2) = 1e5 * std::exp(-std::pow(0.05 * k - 1.0, 2));
    m(0, 4) = m(4, 0) = -1e6 * std::exp(-std::pow(0.05 * k - 1.0, 2));
    m(4, 4) = 1e8 * std::exp(-std::pow(0.05 * k - 1.0, 2));
    b.push_back(m);
  }
  std::vector<std::unique_ptr<HullLoad>> loads;
  loads.push_back(std::make_unique<LinearHydrostatics>(LinearHydrostatics::fromProfile(profile, water)));
  loads.push_back(std::make_unique<NonlinearBuoyancy>(profile, water));
  MorisonOptions mo;
  mo.keelDragCoefficient = 1.0;
  mo.current = {0.3, 0, 0};
  loads.push_back(std::make_unique<MorisonDrag>(profile, mo));
  loads.push_back(std::make_unique<RadiationMemory>(RetardationFunction::fromDamping(w, b, 0.05, 30.0)));
  LinearSpringOptions so;
  so.stiffness = {2e5, 2e5, 0};
  so.pointInHull = {0, 0, -30};
  so.yawStiffness = 1e7;
  loads.push_back(std::make_unique<LinearSpring>(so));
  loads.push_back(std::make_unique<ConstantForce>(Eigen::Vector3d(0, 0, -1e6), Eigen::Vector3d(0, 0, -30)));
  HullMassProperties mp;
  mp.mass = water.density * profile.uprightBelow().volume - 1e6 / water.gravity;
  mp.centreOfGravity = {0, 0, -35};
  mp.inertiaAboutCentreOfGravity = Eigen::Vector3d(mp.mass * 400, mp.mass * 400, mp.mass * 200).asDiagonal();
  HullDynamics hull(mp, stripTheoryAddedMass(profile, water.density), Eigen::Vector3d(0, 0, -water.gravity));
  Vector6d x0;
  x0 << 1.0, 0.5, 0.3, 0.01, 0.02, 0.03;
  hull.setPosition(x0);
  auto step = [&]() {
    const HullState start = hull.state();
    Vector6d f = Vector6d::Zero();
    for (auto& l : loads) f += l->wrench(start);
    hull.step(f, 0.01);
    for (auto& l : loads) l->advance(start, hull.state(), 0.01);
  };
  for (int k = 0; k < 100; ++k) step();  // warm-up (first radiation samples)
  gAllocations = 0;
  gCounting = true;
  for (int k = 0; k < 2000; ++k) step();
  gCounting = false;
  EXPECT_EQ(gAllocations.load(), 0);
  EXPECT_TRUE(hull.state().position.allFinite());
}
