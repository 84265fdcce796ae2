#include "hydro/decay_analysis.h"

#include <cmath>

#include "common/validation.h"

namespace icebond::hydro {

DecayEstimate estimateDecay(const std::vector<double>& t, const std::vector<double>& x, double eq,
                            int maxCycles) {
  if (t.size() != x.size()) throw ParameterError("decay analysis: time and signal lengths differ");
  DecayEstimate e;
  std::vector<double> up;
  std::vector<double> peaks;
  double peak = 0.0;
  bool inPositive = false;
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double a = x[k - 1] - eq, b = x[k] - eq;
    if (a < 0 && b >= 0) {
      up.push_back(t[k - 1] + (t[k] - t[k - 1]) * (-a) / (b - a));
      if (int(up.size()) > maxCycles + 1) break;
    }
    // positive half-cycle peaks (between an up-crossing and the next down-crossing)
    if (b > 0) {
      if (!inPositive)
        inPositive = true, peak = b;
      else
        peak = std::max(peak, b);
    } else if (inPositive) {
      inPositive = false;
      peaks.push_back(peak);
    }
  }
  e.crossings = int(up.size());
  if (up.size() >= 2) e.period = (up.back() - up.front()) / double(up.size() - 1);
  // the first positive peak may be the release point itself: a log decrement needs two full peaks
  const std::size_t n = std::min<std::size_t>(peaks.size(), std::size_t(maxCycles) + 1);
  e.peaks = int(n);
  if (n >= 2) {
    double sum = 0.0;
    int count = 0;
    for (std::size_t k = 1; k < n; ++k) {
      if (peaks[k] <= 0 || peaks[k - 1] <= 0) continue;
      const double delta = std::log(peaks[k - 1] / peaks[k]);
      sum += delta / std::sqrt(4 * M_PI * M_PI + delta * delta);
      ++count;
    }
    if (count > 0) e.dampingRatio = sum / count;
  }
  return e;
}

}  // namespace icebond::hydro
