// Free decay of a floating truncated cylinder with the 6x6 hull integrator, against closed forms
// (heave, pitch) and against an independent RK4 solution of the same linear surge–pitch ODE.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>
#include <vector>

#include "hydro/added_mass.h"
#include "hydro/decay_analysis.h"
#include "hydro/hull_dynamics.h"
#include "hydro/hydrostatics.h"
#include "hydro/simple_loads.h"
#include "common/validation.h"

using namespace icebond::hydro;

namespace {

// Truncated vertical cylinder, R = 5 m, draft 20 m, freeboard 10 m; freely floating (m = rho V),
// CG 12 m below the waterline (KG = 8 m, GM = KB + BM - KG = 10 + 0.3125 - 8 > 0).
struct Cylinder {
  double r = 5.0, draft = 20.0, zG = -12.0, radiusOfGyration = 8.0;
  WaterProperties water;
  HullProfile profile{{{-20.0, 5.0}, {10.0, 5.0}}};
  double volume() const { return M_PI * r * r * draft; }
  double mass() const { return water.density * volume(); }
  HullMassProperties massProperties() const {
    HullMassProperties m;
    m.mass = mass();
    m.centreOfGravity = {0, 0, zG};
    m.inertiaAboutCentreOfGravity =
        Eigen::Vector3d(mass() * radiusOfGyration * radiusOfGyration,
                        mass() * radiusOfGyration * radiusOfGyration, 0.5 * mass() * r * r)
            .asDiagonal();
    return m;
  }
};

struct Record {
  std::vector<double> t;
  std::vector<Vector6d> x;
  std::vector<double> dof(int i) const {
    std::vector<double> out;
    for (const auto& v : x) out.push_back(v(i));
    return out;
  }
};

Record simulate(HullDynamics& hull, std::vector<HullLoad*> loads, double dt, double duration) {
  Record rec;
  const long n = std::lround(duration / dt);
  rec.t.push_back(hull.state().time);
  rec.x.push_back(hull.state().position);
  for (long k = 0; k < n; ++k) {
    const HullState start = hull.state();
    Vector6d f = Vector6d::Zero();
    for (HullLoad* l : loads) f += l->wrench(start);
    hull.step(f, dt);
    for (HullLoad* l : loads) l->advance(start, hull.state(), dt);
    rec.t.push_back(hull.state().time);
    rec.x.push_back(hull.state().position);
  }
  return rec;
}

}  // namespace

// T = 2 pi sqrt((M + A33) / (rho g A_wp)), A33 = rho D^3 / 3 (keel disc), within 1 %.
TEST(HullDynamics, HeavePeriodOfFloatingCylinder) {
  const Cylinder c;
  const Matrix6d a = stripTheoryAddedMass(c.profile, c.water.density);
  const double a33 = c.water.density * std::pow(2 * c.r, 3) / 3.0;
  ASSERT_NEAR(a(2, 2), a33, 1e-9 * a33);
  const double expected =
      2 * M_PI * std::sqrt((c.mass() + a33) / (c.water.density * c.water.gravity * M_PI * c.r * c.r));
  for (bool nonlinear : {false, true}) {
    HullDynamics hull(c.massProperties(), a, Eigen::Vector3d(0, 0, -c.water.gravity));
    Vector6d x0 = Vector6d::Zero();
    x0(2) = 0.2;
    hull.setPosition(x0);
    std::unique_ptr<HullLoad> hs;
    if (nonlinear)
      hs = std::make_unique<NonlinearBuoyancy>(c.profile, c.water);
    else
      hs = std::make_unique<LinearHydrostatics>(LinearHydrostatics::fromProfile(c.profile, c.water));
    const Record rec = simulate(hull, {hs.get()}, 0.01, 6 * expected);
    const DecayEstimate e = estimateDecay(rec.t, rec.dof(2), 0.0);
    ASSERT_TRUE(e.valid());
    EXPECT_NEAR(e.period, expected, 0.01 * expected) << (nonlinear ? "nonlinear" : "linear") << " buoyancy";
    EXPECT_NEAR(e.dampingRatio, 0.0, 1e-3);
    RecordProperty(nonlinear ? "heave_period_nonlinear_s" : "heave_period_linear_s",
                   std::to_string(e.period));
    RecordProperty("heave_period_expected_s", std::to_string(expected));
    // heave only: nothing else moves
    for (const auto& x : rec.x) EXPECT_NEAR(x(4), 0.0, 1e-9);
  }
}

// Pitch alone (the other DOFs locked): T = 2 pi sqrt((I_G + m zG^2 + A55) / (rho g V GM)),
// GM = KB + BM - KG, A55 = rho pi R^2 draft^3 / 3 (strip theory about the waterline), within 1 %.
TEST(HullDynamics, PitchPeriodFromMetacentricHeight) {
  const Cylinder c;
  const double v = c.volume();
  const double kb = c.draft / 2, bm = M_PI * std::pow(c.r, 4) / 4 / v, kg = c.draft + c.zG;
  const double gm = kb + bm - kg;
  const double a55 = c.water.density * M_PI * c.r * c.r * std::pow(c.draft, 3) / 3;
  const double inertia = c.mass() * (c.radiusOfGyration * c.radiusOfGyration + c.zG * c.zG);
  const double expected =
      2 * M_PI * std::sqrt((inertia + a55) / (c.water.density * c.water.gravity * v * gm));
  for (bool nonlinear : {false, true}) {
    HullDynamics hull(c.massProperties(), stripTheoryAddedMass(c.profile, c.water.density),
                      Eigen::Vector3d(0, 0, -c.water.gravity), DofLocks::freeOnly({4}));
    Vector6d x0 = Vector6d::Zero();
    x0(4) = 1.0 * M_PI / 180;
    hull.setPosition(x0);
    std::unique_ptr<HullLoad> hs;
    if (nonlinear)
      hs = std::make_unique<NonlinearBuoyancy>(c.profile, c.water);
    else
      hs = std::make_unique<LinearHydrostatics>(LinearHydrostatics::fromProfile(c.profile, c.water));
    const Record rec = simulate(hull, {hs.get()}, 0.01, 6 * expected);
    const DecayEstimate e = estimateDecay(rec.t, rec.dof(4), 0.0);
    ASSERT_TRUE(e.valid());
    EXPECT_NEAR(e.period, expected, 0.01 * expected) << (nonlinear ? "nonlinear" : "linear");
    RecordProperty(nonlinear ? "pitch_period_nonlinear_s" : "pitch_period_linear_s",
                   std::to_string(e.period));
    RecordProperty("pitch_period_expected_s", std::to_string(expected));
    for (const auto& x : rec.x) EXPECT_NEAR(x(0), 0.0, 1e-12);
  }
}

// Surge and pitch free, a horizontal spring at z = -15 m, strip-theory A15 != 0, plus the rigid-body
// coupling m zG: the integrator's history must match an RK4 solution (dt = 1e-3 s) of
//   M [x1; x5]'' + K [x1; x5] = 0,  M = [[m + A11, m zG + A15], [m zG + A15, I_o + A55]],
//   K = [[k, k zf], [k zf, C55 + k zf^2]],  C55 = rho g (I_wp + V z_B) - m g zG,
// within 0.5 % of the peak of each signal over 3 pitch periods.
TEST(HullDynamics, CoupledSurgePitchMatchesIndependentLinearSolution) {
  const Cylinder c;
  const Matrix6d a = stripTheoryAddedMass(c.profile, c.water.density);
  ASSERT_LT(a(0, 4), -1e6);  // genuinely coupled
  const double k = 2e5, zf = -15.0;
  LinearSpringOptions so;
  so.stiffness = {k, k, 0};
  so.pointInHull = {0, 0, zf};
  LinearSpring spring(so);
  LinearHydrostatics hs = LinearHydrostatics::fromProfile(c.profile, c.water);
  HullDynamics hull(c.massProperties(), a, Eigen::Vector3d(0, 0, -c.water.gravity),
                    DofLocks::freeOnly({0, 4}));
  Vector6d x0 = Vector6d::Zero();
  x0(0) = 0.3;
  x0(4) = 0.5 * M_PI / 180;
  hull.setPosition(x0);
  const double m = c.mass();
  Eigen::Matrix2d mm, kk;
  const double io = m * (c.radiusOfGyration * c.radiusOfGyration + c.zG * c.zG);
  mm << m + a(0, 0), m * c.zG + a(0, 4), m * c.zG + a(0, 4), io + a(4, 4);
  const double c55 =
      c.water.density * c.water.gravity * (M_PI * std::pow(c.r, 4) / 4 - c.volume() * c.draft / 2) -
      m * c.water.gravity * c.zG;
  kk << k, k * zf, k * zf, c55 + k * zf * zf;
  const Eigen::Matrix2d accel = -mm.inverse() * kk;
  Eigen::Vector2d pitchMode = Eigen::EigenSolver<Eigen::Matrix2d>(accel).eigenvalues().real().cwiseAbs();
  const double tPitch = 2 * M_PI / std::sqrt(pitchMode.maxCoeff());
  const double duration = 3 * tPitch, dt = 0.005;
  const Record rec = simulate(hull, {&hs, &spring}, dt, duration);
  // RK4 of y = [x, v]
  Eigen::Vector4d y(x0(0), x0(4), 0, 0);
  auto f = [&](const Eigen::Vector4d& s) {
    Eigen::Vector4d d;
    d.head<2>() = s.tail<2>();
    d.tail<2>() = accel * s.head<2>();
    return d;
  };
  const double h = 1e-3;
  const int sub = int(std::lround(dt / h));
  double maxRef0 = 0, maxRef4 = 0, err0 = 0, err4 = 0;
  for (std::size_t n = 0; n < rec.t.size(); ++n) {
    if (n > 0)
      for (int s = 0; s < sub; ++s) {
        const Eigen::Vector4d k1 = f(y), k2 = f(y + 0.5 * h * k1), k3 = f(y + 0.5 * h * k2),
                              k4 = f(y + h * k3);
        y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
    maxRef0 = std::max(maxRef0, std::abs(y(0)));
    maxRef4 = std::max(maxRef4, std::abs(y(1)));
    err0 = std::max(err0, std::abs(rec.x[n](0) - y(0)));
    err4 = std::max(err4, std::abs(rec.x[n](4) - y(1)));
  }
  RecordProperty("surge_error_relative", std::to_string(err0 / maxRef0));
  RecordProperty("pitch_error_relative", std::to_string(err4 / maxRef4));
  EXPECT_LT(err0, 0.005 * maxRef0) << "surge error " << err0 << " m of " << maxRef0;
  EXPECT_LT(err4, 0.005 * maxRef4) << "pitch error " << err4 << " rad of " << maxRef4;
  // the coupling matters: with A15 and m zG dropped the answer is far off (the test can fail)
  Eigen::Matrix2d md = mm;
  md(0, 1) = md(1, 0) = 0;
  const Eigen::Vector2d w2 = Eigen::EigenSolver<Eigen::Matrix2d>(md.inverse() * kk).eigenvalues().real();
  EXPECT_GT(std::abs(2 * M_PI / std::sqrt(w2.maxCoeff()) - tPitch), 0.05 * tPitch);
}

TEST(HullDynamics, RejectsBadMass) {
  HullMassProperties m;
  m.mass = -1;
  EXPECT_THROW(HullDynamics(m, Matrix6d::Zero(), Eigen::Vector3d(0, 0, -9.8)), icebond::ParameterError);
  m.mass = 1;
  m.inertiaAboutCentreOfGravity = Eigen::Matrix3d::Identity();
  m.inertiaAboutCentreOfGravity(0, 0) = -1;
  EXPECT_THROW(HullDynamics(m, Matrix6d::Zero(), Eigen::Vector3d(0, 0, -9.8)), icebond::ParameterError);
}

TEST(HullDynamics, EulerAnglesRoundTrip) {
  const Eigen::Vector3d a(0.1, -0.2, 2.5);
  EXPECT_LT((eulerAngles(rotationFromEuler(a)) - a).norm(), 1e-12);
}
