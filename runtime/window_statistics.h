#pragma once
// Steady-state statistics of a run's time series (issue 25 item 2): for each reported quantity its own
// window (the start-up cut by MSER-5), mean, min, max, standard error of the mean (from the measured
// autocorrelation time), the maximum of 0.1-s means beside that of the output interval, and the
// stationarity verdict (common/time_series_statistics.h). Written to summary.ini by spar-ice and by
// `icebond stats DIR` for any run directory (an interrupted one, or one written by an older binary).
#include <filesystem>
#include <string>
#include <vector>

#include "common/time_series_statistics.h"

namespace icebond::scenes {

class SummaryWriter;

struct QuantityStatistics {
  std::string column;  // CSV column, units in the name (ice_Fx_N, surge_m, ...)
  double fromTime = 0.0, toTime = 0.0;  // the window [s]
  double max01 = 0.0, min01 = 0.0;      // extremes of 0.1-s means (whole output intervals) in the window
  stats::SeriesStatistics s;            // autocorrelationTime in seconds, the rest in samples
  std::string verdict;                  // the stationarity test's reasons (stats::verdictText)
};

// The spar-ice quantities: ice Fx, Fz, My, surge, heave, pitch, line-8 top tension.
std::vector<std::string> sparIceStatisticsColumns();

// Reads `columns` (and time_s) of a time-series CSV and computes each one's statistics. A column the
// file lacks is skipped; rows with a non-finite value end the series there.
std::vector<QuantityStatistics> windowStatistics(const std::filesystem::path& csv,
                                                 const std::vector<std::string>& columns);

// Writes <column>_mean, _sem, _min, _max, _max_0.1s, _min_0.1s, _from_s, _to_s, _samples,
// _autocorrelation_s, _stationary (yes/no) and _verdict, with the rule and test named once.
void writeWindowStatistics(SummaryWriter& out, const std::vector<QuantityStatistics>& q);

}  // namespace icebond::scenes
