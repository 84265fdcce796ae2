#pragma once
// Period and damping ratio of a free-decay record (e.g. Journée & Massie, "Offshore Hydromechanics",
// 2001, sec. 6.3.2): the period is the mean interval between successive up-crossings of the
// equilibrium (linear interpolation between samples); the damping ratio is from the logarithmic
// decrement of successive positive peaks, zeta = delta / sqrt(4 pi^2 + delta^2), averaged over the
// cycles used.
#include <vector>

namespace icebond::hydro {

struct DecayEstimate {
  double period = 0.0;        // [s]
  double dampingRatio = 0.0;  // [-]
  int crossings = 0;          // up-crossings found
  int peaks = 0;              // positive peaks found
  bool valid() const { return crossings >= 2; }
};

// time [s] and signal (any unit) of equal length; equilibrium in the signal's unit; only the first
// maxCycles cycles are used (the early, large-amplitude part of the record).
DecayEstimate estimateDecay(const std::vector<double>& time, const std::vector<double>& signal,
                            double equilibrium, int maxCycles = 10);

}  // namespace icebond::hydro
