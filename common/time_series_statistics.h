#pragma once
// Statistics of a sampled signal at steady state (DESIGN.md section 8, issue 25): where the start-up
// transient ends, the mean's standard error from the measured autocorrelation time, and a verdict on
// stationarity. No dependencies; equally spaced samples.
//
// - Transient: MSER-5 (White 1997; Franklin & White 2008): batch means of 5 samples Z_1..Z_k; the cut
//   d minimises MSER(d) = sum_{j>d} (Z_j - mean_{>d})^2 / (k - d)^2 over d <= k/2.
// - Standard error: sigma sqrt(tau_int / n), tau_int = 1 + 2 sum_{t=1}^{M} rho(t), summed up to the
//   first M >= c tau_int(M) (Sokal's automatic window, c = 6; Sokal 1997, "Monte Carlo methods in
//   statistical mechanics", section 3). The estimate is reliable when n >= 50 tau_int (Sokal).
// - Verdict: the means of the window's two halves agree within two combined standard errors (each
//   half with its own tau_int), the linear trend over the window (slope x length) is smaller than one
//   standard deviation, and the window holds at least 20 autocorrelation times (10 per half), below
//   which the standard errors of the first two tests are themselves too uncertain to test anything.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace icebond::stats {

struct SeriesStatistics {
  std::size_t from = 0, count = 0;  // the window: samples [from, from + count)
  double mean = 0.0, min = 0.0, max = 0.0, stddev = 0.0;
  double autocorrelationTime = 0.0;  // tau_int [samples] (1: uncorrelated)
  double standardError = 0.0;        // of the mean
  bool reliable = false;             // count >= 50 tau_int (Sokal's criterion for the tau_int estimate)
  // the stationarity test
  double firstHalfMean = 0.0, secondHalfMean = 0.0, halvesStandardError = 0.0;  // combined SE of the difference
  double halvesAutocorrelationTime[2] = {0.0, 0.0};  // each half's tau_int [samples]
  double trendOverWindow = 0.0;  // least-squares slope x window length
  bool halvesAgree = false, trendSmall = false, longEnough = false, stationary = false;
};

inline double meanOf(const double* x, std::size_t n) {
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += x[i];
  return n ? s / double(n) : 0.0;
}

// tau_int with Sokal's window (c = 6); at least 1. Infinite when the window never closes inside n / 2.
inline double integratedAutocorrelationTime(const double* x, std::size_t n, double c = 6.0) {
  if (n < 4) return std::numeric_limits<double>::infinity();
  const double m = meanOf(x, n);
  double c0 = 0.0;
  for (std::size_t i = 0; i < n; ++i) c0 += (x[i] - m) * (x[i] - m);
  if (c0 <= 0.0) return 1.0;  // a constant: no correlation to measure
  double tau = 1.0;
  for (std::size_t t = 1; t < n / 2; ++t) {
    double ct = 0.0;
    for (std::size_t i = 0; i + t < n; ++i) ct += (x[i] - m) * (x[i + t] - m);
    tau += 2.0 * ct / c0;
    if (double(t) >= c * tau) return std::max(1.0, tau);
  }
  return std::numeric_limits<double>::infinity();
}

inline double standardDeviation(const double* x, std::size_t n) {
  if (n < 2) return 0.0;
  const double m = meanOf(x, n);
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += (x[i] - m) * (x[i] - m);
  return std::sqrt(s / double(n - 1));
}

inline double standardErrorOfMean(const double* x, std::size_t n, double* tauOut = nullptr) {
  const double tau = integratedAutocorrelationTime(x, n);
  if (tauOut) *tauOut = tau;
  return standardDeviation(x, n) * std::sqrt(tau / double(std::max<std::size_t>(n, 1)));
}

// MSER-5: the number of leading samples to drop (a multiple of 5), at most half the series.
inline std::size_t mser5Truncation(const std::vector<double>& x) {
  const std::size_t k = x.size() / 5;
  if (k < 4) return 0;
  std::vector<double> z(k);
  for (std::size_t j = 0; j < k; ++j) z[j] = meanOf(&x[5 * j], 5);
  // suffix sums give every d's mean and sum of squares in one pass
  std::vector<double> s1(k + 1, 0.0), s2(k + 1, 0.0);
  for (std::size_t j = k; j-- > 0;) {
    s1[j] = s1[j + 1] + z[j];
    s2[j] = s2[j + 1] + z[j] * z[j];
  }
  std::size_t best = 0;
  double bestValue = std::numeric_limits<double>::infinity();
  for (std::size_t d = 0; d <= k / 2; ++d) {
    const double n = double(k - d), m = s1[d] / n;
    const double value = std::max(0.0, s2[d] - n * m * m) / (n * n);
    if (value < bestValue) {
      bestValue = value;
      best = d;
    }
  }
  return 5 * best;
}

// The statistics of x[from, from + count) and the stationarity verdict.
inline SeriesStatistics seriesStatistics(const std::vector<double>& x, std::size_t from, std::size_t count) {
  SeriesStatistics s;
  s.from = std::min(from, x.size());
  s.count = std::min(count, x.size() - s.from);
  const double* w = x.data() + s.from;
  const std::size_t n = s.count;
  if (n == 0) return s;
  s.mean = meanOf(w, n);
  s.min = *std::min_element(w, w + n);
  s.max = *std::max_element(w, w + n);
  s.stddev = standardDeviation(w, n);
  s.standardError = standardErrorOfMean(w, n, &s.autocorrelationTime);
  s.reliable = double(n) >= 50.0 * s.autocorrelationTime;
  const std::size_t h = n / 2;
  double tau1 = 0.0, tau2 = 0.0;
  const double se1 = standardErrorOfMean(w, h, &tau1), se2 = standardErrorOfMean(w + h, n - h, &tau2);
  s.halvesAutocorrelationTime[0] = tau1;
  s.halvesAutocorrelationTime[1] = tau2;
  s.firstHalfMean = meanOf(w, h);
  s.secondHalfMean = meanOf(w + h, n - h);
  s.halvesStandardError = std::sqrt(se1 * se1 + se2 * se2);
  // least-squares slope against the sample index
  double st = 0.0, sx = 0.0;
  const double tm = 0.5 * double(n - 1);
  for (std::size_t i = 0; i < n; ++i) {
    st += (double(i) - tm) * (double(i) - tm);
    sx += (double(i) - tm) * (w[i] - s.mean);
  }
  s.trendOverWindow = st > 0 ? sx / st * double(n - 1) : 0.0;
  s.halvesAgree = std::isfinite(s.halvesStandardError) &&
                  std::abs(s.firstHalfMean - s.secondHalfMean) <= 2.0 * s.halvesStandardError;
  s.trendSmall = std::abs(s.trendOverWindow) < s.stddev || s.stddev == 0.0;
  s.longEnough = std::isfinite(s.autocorrelationTime) && std::isfinite(tau1) && std::isfinite(tau2) &&
                 double(n) >= 20.0 * s.autocorrelationTime;
  s.stationary = s.halvesAgree && s.trendSmall && s.longEnough;
  return s;
}

// The verdict's reasons in words ("halves agree, trend small, 31 tau long" or what failed).
inline std::string verdictText(const SeriesStatistics& s) {
  std::string t;
  auto add = [&](const std::string& part) { t += (t.empty() ? "" : "; ") + part; };
  add(s.halvesAgree                              ? "halves agree"
      : std::isfinite(s.halvesStandardError) ? "halves differ beyond 2 SE"
                                             : "halves not comparable (a half's SE unknown)");
  add(s.trendSmall ? "trend < 1 SD" : "trend >= 1 SD");
  if (!std::isfinite(s.autocorrelationTime))
    add("autocorrelation time not measurable in the window");
  else if (!std::isfinite(s.halvesAutocorrelationTime[0]) || !std::isfinite(s.halvesAutocorrelationTime[1]))
    add("autocorrelation time not measurable in a half of the window");
  else
    add(std::to_string(int(double(s.count) / s.autocorrelationTime)) + " autocorrelation times long" +
        (s.longEnough ? "" : " (< 20)"));
  return t;
}

}  // namespace icebond::stats
