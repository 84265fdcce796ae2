// Cummins radiation memory against analytic transforms of a Gaussian damping curve
//   B(w) = B0 exp(-((w - w0)/s)^2)  (w0/s = 5, so the part below w = 0 is below 1e-10 of B0):
//   K(t) = (2/pi) B0 s sqrt(pi) exp(-s^2 t^2 / 4) cos(w0 t),
//   A(w) - A_inf = (2/pi) PV int B(v)/(v^2 - w^2) dv = -(2 B0 / (sqrt(pi) w)) [F((w + w0)/s) + F((w -
//   w0)/s)],
// F the Dawson integral (Kramers–Kronig; Ogilvie 1964).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hydro/hull_dynamics.h"
#include "hydro/hydrostatics.h"
#include "hydro/radiation_memory.h"
#include "common/validation.h"

using namespace icebond::hydro;

namespace {

constexpr double kB0 = 2.0e6, kW0 = 1.0, kS = 0.2;

double gaussB(double w) { return kB0 * std::exp(-std::pow((w - kW0) / kS, 2)); }
double gaussK(double t) {
  return 2 / M_PI * kB0 * kS * std::sqrt(M_PI) * std::exp(-kS * kS * t * t / 4) * std::cos(kW0 * t);
}
// Dawson F(x) = int_0^x exp(t^2 - x^2) dt, Simpson with 4000 intervals
double dawson(double x) {
  const int n = 4000;
  const double h = x / n;
  double s = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = i * h;
    s += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * std::exp(t * t - x * x);
  }
  return s * h / 3;
}
double gaussAminusAinf(double w) {
  return -2 * kB0 / (std::sqrt(M_PI) * w) * (dawson((w + kW0) / kS) + dawson((w - kW0) / kS));
}

// fine table of the heave-heave B(w) only
void gaussTable(std::vector<double>& w, std::vector<Matrix6d>& b, double dw = 0.01, double wMax = 3.0) {
  for (double x = dw; x <= wMax + 1e-12; x += dw) {
    w.push_back(x);
    Matrix6d m = Matrix6d::Zero();
    m(2, 2) = gaussB(x);
    b.push_back(m);
  }
}

}  // namespace

// K(t) from the tabulated B (dw = 0.01 rad/s) within 0.1 % of K(0) for t in [0, 40] s.
TEST(HullRetardationFunction, GaussianDampingMatchesAnalyticTransform) {
  std::vector<double> w;
  std::vector<Matrix6d> b;
  gaussTable(w, b);
  const RetardationFunction k = RetardationFunction::fromDamping(w, b, 0.05, 40.0);
  ASSERT_EQ(k.size(), 801u);
  double worst = 0.0;
  for (std::size_t i = 0; i < k.size(); ++i)
    worst = std::max(worst, std::abs(k.sample(i)(2, 2) - gaussK(i * 0.05)));
  RecordProperty("K_worst_relative", std::to_string(worst / gaussK(0.0)));
  EXPECT_LT(worst, 1e-3 * gaussK(0.0)) << "worst |K - K_exact| = " << worst;
  EXPECT_EQ(k.sample(10)(0, 0), 0.0);
  // a coarse WAMIT-like grid (dw = 0.05) is not aliased: K stays small where the exact K is ~0
  std::vector<double> wc;
  std::vector<Matrix6d> bc;
  gaussTable(wc, bc, 0.05, 5.0);
  const RetardationFunction kc = RetardationFunction::fromDamping(wc, bc, 0.05, 130.0);
  EXPECT_LT(std::abs(kc.sample(2513)(2, 2)), 1e-3 * gaussK(0.0));  // t = 125.65 s = 2 pi / dw
}

// Forced heave x = a sin(w t) through RadiationMemory (its own 0.05 s sampling, driven with a
// 0.01 s step): Fourier coefficients of the force over the last 10 periods recover B(w) within 2 %
// and A(w) - A_inf within 2 % (of |A - A_inf| where it is large, of B/w at the crossing w = w0).
TEST(HullRadiationMemory, ForcedHarmonicMotionRecoversFrequencyCoefficients) {
  std::vector<double> w;
  std::vector<Matrix6d> b;
  gaussTable(w, b);
  const RetardationFunction kernel = RetardationFunction::fromDamping(w, b, 0.05, 40.0);
  for (double omega : {0.8, 1.0, 1.2}) {
    RadiationMemory mem(kernel);
    const double a = 0.5, dt = 0.01, period = 2 * M_PI / omega;
    auto state = [&](double t) {
      HullState s;
      s.time = t;
      s.position(2) = a * std::sin(omega * t);
      s.velocity(2) = a * omega * std::cos(omega * t);
      return s;
    };
    const double tStart = 60.0;  // kernel memory is 40 s: transients are gone
    const long n0 = std::lround(tStart / dt), n1 = n0 + std::lround(10 * period / dt);
    double cs = 0, sn = 0;
    for (long k = 0; k < n1; ++k) {
      const HullState s0 = state(k * dt), s1 = state((k + 1) * dt);
      const double f = mem.wrench(s0)(2);
      if (k >= n0) {
        // trapezoid over whole periods
        cs += f * std::cos(omega * k * dt) * dt;
        sn += f * std::sin(omega * k * dt) * dt;
      }
      mem.advance(s0, s1, dt);
    }
    const double span = (n1 - n0) * dt;
    // F = (A - A_inf) a w^2 sin(wt) - B a w cos(wt)
    const double bMeasured = -2 * cs / span / (a * omega);
    const double aMeasured = 2 * sn / span / (a * omega * omega);
    const double bExact = gaussB(omega), aExact = gaussAminusAinf(omega);
    RecordProperty("B_error_w" + std::to_string(omega), std::to_string(bMeasured / bExact - 1));
    RecordProperty("A_error_w" + std::to_string(omega),
                   std::to_string((aMeasured - aExact) /
                                  (std::abs(omega - kW0) > 1e-9 ? std::abs(aExact) : bExact / omega)));
    EXPECT_NEAR(bMeasured, bExact, 0.02 * bExact) << "omega " << omega;
    const double aScale = std::abs(omega - kW0) > 1e-9 ? std::abs(aExact) : bExact / omega;
    EXPECT_NEAR(aMeasured, aExact, 0.02 * aScale) << "omega " << omega;
    // the kernel's own Ogilvie transform agrees as well
    EXPECT_NEAR(kernel.damping(omega)(2, 2), bExact, 0.01 * bExact);
    EXPECT_NEAR(kernel.addedMassMinusInfinite(omega)(2, 2), aExact, 0.01 * aScale);
    // sampling on its own clock: 0.05 s samples regardless of the 0.01 s step
    EXPECT_NEAR(double(mem.samplesTaken()), n1 * dt / 0.05 + 1, 2.0);
  }
}

TEST(HullRetardationFunction, RejectsBadInput) {
  std::vector<double> w{0.1, 0.1};
  std::vector<Matrix6d> b(2, Matrix6d::Zero());
  EXPECT_THROW(RetardationFunction::fromDamping(w, b, 0.05, 10.0), icebond::ParameterError);
  w = {0.1, 0.2};
  try {
    RetardationFunction::fromDamping(w, b, -0.05, 10.0);
    FAIL();
  } catch (const icebond::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("radiation-sample-interval"), std::string::npos);
  }
}

// Cummins free decay end to end: a heaving cylinder (M + A_inf = 1.95e6 kg, C33 = 7.9e5 N/m,
// omega_n = 0.64 rad/s) with a Gaussian B33 (w0 = 0.8, s = 0.2, B0 = 2.4e5 kg/s, about 5 % of
// critical damping) integrated by HullDynamics with RadiationMemory (0.05 s samples, 40 s memory,
// 0.01 s step) against a simple oracle: semi-implicit Euler at 2.5 ms with the convolution of the
// analytic K(t) over the full fine velocity history at every step. Histories agree within 1 % of the
// initial offset over 6 periods (measured 0.24 %), and the decay is visibly damped.
TEST(HullRadiationMemory, FreeDecayMatchesDirectConvolutionOracle) {
  constexpr double b0 = 2.4e5, w0 = 0.8, s = 0.2;
  auto bOf = [&](double w) { return b0 * std::exp(-std::pow((w - w0) / s, 2)); };
  auto kOf = [&](double t) {
    return 2 / M_PI * b0 * s * std::sqrt(M_PI) * std::exp(-s * s * t * t / 4) * std::cos(w0 * t);
  };
  std::vector<double> w;
  std::vector<Matrix6d> b;
  for (double x = 0.005; x <= 2.0 + 1e-12; x += 0.005) {
    w.push_back(x);
    Matrix6d m = Matrix6d::Zero();
    m(2, 2) = bOf(x);
    b.push_back(m);
  }
  RadiationMemory mem(RetardationFunction::fromDamping(w, b, 0.05, 40.0));
  const double rho = 1025, g = 9.80665, r = 5.0, draft = 20.0;
  const double mass = rho * M_PI * r * r * draft, a33 = rho * 1000.0 / 3.0, c33 = rho * g * M_PI * r * r;
  HullMassProperties mp;
  mp.mass = mass;
  mp.centreOfGravity = {0, 0, -12};
  mp.inertiaAboutCentreOfGravity = Eigen::Vector3d(mass * 64, mass * 64, mass * 12.5).asDiagonal();
  Matrix6d a = Matrix6d::Zero();
  a(2, 2) = a33;
  a(0, 0) = a(1, 1) = 1e6;
  a(3, 3) = a(4, 4) = a(5, 5) = 1e8;
  HullDynamics hull(mp, a, Eigen::Vector3d(0, 0, -g), DofLocks::freeOnly({2}));
  const double z0 = 0.5;
  Vector6d x0 = Vector6d::Zero();
  x0(2) = z0;
  hull.setPosition(x0);
  Matrix6d c = Matrix6d::Zero();
  c(2, 2) = c33;
  Vector6d f0 = Vector6d::Zero();
  f0(2) = mass * g;  // buoyancy balances the weight at x = 0
  LinearHydrostatics hs(c, f0);
  // oracle
  const double h = 0.0025, mTotal = mass + a33;
  const int memorySteps = int(40.0 / h);
  std::vector<double> kk(memorySteps + 1), vHist;
  for (int k = 0; k <= memorySteps; ++k) kk[k] = kOf(k * h);
  double z = z0, v = 0.0;
  vHist.push_back(v);
  auto oracleStep = [&]() {
    double conv = 0.0;
    const int n = int(vHist.size()) - 1;
    const int m = std::min(n, memorySteps);
    for (int k = 0; k <= m; ++k) conv += ((k == 0 || k == m) ? 0.5 : 1.0) * kk[k] * vHist[n - k];
    const double f = -c33 * z - conv * h;
    v += h * f / mTotal;
    z += h * v;
    vHist.push_back(v);
  };
  const double dt = 0.01, period = 2 * M_PI / std::sqrt(c33 / mTotal);
  const long steps = std::lround(6 * period / dt);
  const int sub = int(std::lround(dt / h));
  double worst = 0.0, lastPeak = 0.0;
  for (long k = 0; k < steps; ++k) {
    const HullState start = hull.state();
    hull.step(hs.wrench(start) + mem.wrench(start), dt);
    mem.advance(start, hull.state(), dt);
    for (int q = 0; q < sub; ++q) oracleStep();
    worst = std::max(worst, std::abs(hull.state().position(2) - z));
    if (k > steps - std::lround(period / dt)) lastPeak = std::max(lastPeak, std::abs(z));
  }
  RecordProperty("worst_relative", std::to_string(worst / z0));
  RecordProperty("last_cycle_amplitude_relative", std::to_string(lastPeak / z0));
  EXPECT_LT(worst, 0.01 * z0);
  EXPECT_LT(lastPeak, 0.5 * z0);  // damped (measured: 0.34 of the offset in the 6th cycle)
}
