// The steady-state statistics (common/time_series_statistics.h) on synthetic signals with known answers:
// AR(1) processes, whose mean's standard error is known in closed form, with and without a trend, a step
// or a start-up transient.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "common/time_series_statistics.h"

namespace icebond::stats {
namespace {

// x_t = phi x_{t-1} + e_t, e_t ~ N(0, 1), started from its stationary distribution
std::vector<double> ar1(std::size_t n, double phi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> e(0.0, 1.0);
  std::vector<double> x(n);
  x[0] = e(rng) / std::sqrt(1.0 - phi * phi);
  for (std::size_t i = 1; i < n; ++i) x[i] = phi * x[i - 1] + e(rng);
  return x;
}

// The exact standard error of the mean of n samples of that process:
// Var = sigma_x^2 / n [1 + 2 sum_{k=1}^{n-1} (1 - k/n) phi^k], sigma_x^2 = 1 / (1 - phi^2)
double ar1StandardError(std::size_t n, double phi) {
  double s = 1.0, pk = 1.0;
  for (std::size_t k = 1; k < n; ++k) {
    pk *= phi;
    s += 2.0 * (1.0 - double(k) / double(n)) * pk;
  }
  return std::sqrt(s / (1.0 - phi * phi) / double(n));
}

// The bound: the standard error within 20 % of the known one.
TEST(TimeSeriesStatistics, Ar1AutocorrelationTimeAndStandardErrorMatchTheirClosedForms) {
  for (double phi : {0.0, 0.5, 0.9, 0.97}) {
    for (unsigned seed : {1u, 2u, 3u}) {
      const std::size_t n = 100000;
      const auto x = ar1(n, phi, seed);
      const SeriesStatistics s = seriesStatistics(x, 0, n);
      const double tau = (1.0 + phi) / (1.0 - phi);
      // the estimator's own spread: sd(tau) / tau = sqrt(2 (2 M + 1) / n), M ~ 6 tau its window (Sokal 1997,
      // eq. 3.19); three of them
      const double spread = std::sqrt(2.0 * (12.0 * tau + 1.0) / double(n));
      EXPECT_NEAR(s.autocorrelationTime, tau, 3.0 * spread * tau) << "phi " << phi << " seed " << seed;
      EXPECT_NEAR(s.standardError, ar1StandardError(n, phi), 0.2 * ar1StandardError(n, phi))
          << "phi " << phi << " seed " << seed;
      EXPECT_TRUE(s.reliable);
      EXPECT_TRUE(s.stationary) << "phi " << phi << " seed " << seed << ": " << verdictText(s);
    }
  }
}

TEST(TimeSeriesStatistics, AStationaryAr1PassesInMostRealisations) {
  // the halves test is a 2-sigma test: about 95 % of stationary records pass it
  int passed = 0;
  for (unsigned seed = 10; seed < 50; ++seed) passed += seriesStatistics(ar1(20000, 0.9, seed), 0, 20000).stationary;
  EXPECT_GE(passed, 34);  // 40 records: the binomial 95 % bound at p = 0.95 is 35 +- 1
}

TEST(TimeSeriesStatistics, ATrendOfThreeStandardDeviationsFails) {
  for (unsigned seed : {1u, 2u, 3u}) {
    auto x = ar1(20000, 0.9, seed);
    const double sd = 1.0 / std::sqrt(1.0 - 0.81);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += 3.0 * sd * double(i) / double(x.size());
    const SeriesStatistics s = seriesStatistics(x, 0, x.size());
    EXPECT_FALSE(s.trendSmall) << verdictText(s);
    EXPECT_FALSE(s.stationary);
  }
}

TEST(TimeSeriesStatistics, AStepOfHalfAStandardDeviationFails) {
  for (unsigned seed : {1u, 2u, 3u}) {
    auto x = ar1(20000, 0.9, seed);
    const double sd = 1.0 / std::sqrt(1.0 - 0.81);
    for (std::size_t i = x.size() / 2; i < x.size(); ++i) x[i] += 0.5 * sd;
    const SeriesStatistics s = seriesStatistics(x, 0, x.size());
    EXPECT_FALSE(s.halvesAgree) << verdictText(s);
    EXPECT_FALSE(s.stationary);
  }
}

TEST(TimeSeriesStatistics, AnOscillationLongerThanTheWindowIsNotStationary) {
  // a lightly damped surge: a period of 270 s seen through a 60-s window sampled at 0.01 s
  std::vector<double> x(6000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 8.0 + 0.5 * std::sin(2.0 * M_PI * 0.01 * double(i) / 270.0);
  const SeriesStatistics s = seriesStatistics(x, 0, x.size());
  EXPECT_FALSE(s.stationary) << verdictText(s);
  EXPECT_FALSE(s.reliable);
}

TEST(TimeSeriesStatistics, Mser5CutsAnExponentialStartUp) {
  for (unsigned seed : {1u, 2u, 3u}) {
    auto x = ar1(20000, 0.5, seed);
    const double sd = 1.0 / std::sqrt(1.0 - 0.25);
    // a start-up of 10 SD decaying over 200 samples: below 0.1 SE of the window's mean after ~2000
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += 10.0 * sd * std::exp(-double(i) / 200.0);
    const std::size_t cut = mser5Truncation(x);
    EXPECT_EQ(cut % 5, 0u);
    EXPECT_GE(cut, 400u);   // 2 decay lengths: the start-up is still 1.35 SD there
    EXPECT_LE(cut, 4000u);  // not far beyond where it has vanished
    const SeriesStatistics s = seriesStatistics(x, cut, x.size() - cut);
    EXPECT_NEAR(s.mean, 0.0, 3.0 * s.standardError);
    EXPECT_TRUE(s.stationary) << verdictText(s);
  }
}

TEST(TimeSeriesStatistics, Mser5KeepsAStationarySeriesAlmostWhole) {
  const auto x = ar1(20000, 0.5, 7);
  EXPECT_LE(mser5Truncation(x), 2000u);
}

TEST(TimeSeriesStatistics, AConstantIsStationaryWithZeroError) {
  const std::vector<double> x(1000, 3.114e6);
  const SeriesStatistics s = seriesStatistics(x, 0, x.size());
  EXPECT_EQ(s.mean, 3.114e6);
  EXPECT_EQ(s.standardError, 0.0);
  EXPECT_TRUE(s.stationary);
}

}  // namespace
}  // namespace icebond::stats
