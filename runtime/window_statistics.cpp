#include "runtime/window_statistics.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/file_error.h"
#include "common/validation.h"
#include "runtime/output.h"

namespace icebond::scenes {

std::vector<std::string> sparIceStatisticsColumns() {
  return {"ice_Fx_N", "ice_Fz_N", "ice_My_Nm", "surge_m", "heave_m", "pitch_deg", "tension_line08_N"};
}

std::vector<QuantityStatistics> windowStatistics(const std::filesystem::path& csv,
                                                 const std::vector<std::string>& columns) {
  std::ifstream in(csv);
  if (!in) throw FileError("cannot read the time series " + csv.string());
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream h(line);
    std::string c;
    while (std::getline(h, c, ',')) header.push_back(c);
  }
  auto indexOf = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return int(i);
    return -1;
  };
  const int timeColumn = indexOf("time_s");
  if (timeColumn < 0) throw std::runtime_error(csv.string() + " has no time_s column");
  std::vector<int> wanted;
  std::vector<std::string> names;
  for (const auto& c : columns)
    if (indexOf(c) >= 0) {
      wanted.push_back(indexOf(c));
      names.push_back(c);
    }
  std::vector<double> time;
  std::vector<std::vector<double>> series(wanted.size());
  std::vector<double> row(header.size());
  while (std::getline(in, line)) {
    const char* p = line.c_str();
    std::size_t k = 0;
    bool finite = true;
    for (; k < header.size() && *p; ++k) {
      char* end = nullptr;
      row[k] = std::strtod(p, &end);
      finite = finite && std::isfinite(row[k]) && end != p;
      p = *end == ',' ? end + 1 : end;
    }
    if (k < header.size() || !finite) break;  // a truncated or non-finite row ends the record
    time.push_back(row[timeColumn]);
    for (std::size_t q = 0; q < wanted.size(); ++q) series[q].push_back(row[wanted[q]]);
  }
  std::vector<QuantityStatistics> out;
  // the first row is t = 0 (no interval behind it); the output interval from the rows
  const std::size_t first = time.size() > 1 && time[0] == 0.0 ? 1 : 0;
  const double interval = time.size() > first + 1 ? (time.back() - time[first]) / double(time.size() - first - 1) : 0.0;
  const std::size_t block = interval > 0 ? std::max<std::size_t>(1, std::size_t(std::lround(0.1 / interval))) : 1;
  for (std::size_t q = 0; q < wanted.size(); ++q) {
    QuantityStatistics r;
    r.column = names[q];
    std::vector<double> x(series[q].begin() + std::ptrdiff_t(first), series[q].end());
    const std::size_t cut = stats::mser5Truncation(x);
    r.s = stats::seriesStatistics(x, cut, x.size() - std::min(cut, x.size()));
    if (r.s.count > 0) {
      r.fromTime = time[first + r.s.from];
      r.toTime = time[first + r.s.from + r.s.count - 1];
      r.max01 = -INFINITY;
      r.min01 = INFINITY;
      for (std::size_t b = r.s.from; b + block <= r.s.from + r.s.count; b += block) {
        const double m = stats::meanOf(x.data() + b, block);
        r.max01 = std::max(r.max01, m);
        r.min01 = std::min(r.min01, m);
      }
      if (!std::isfinite(r.max01)) r.max01 = r.min01 = r.s.mean;
      r.verdict = stats::verdictText(r.s);
      r.s.autocorrelationTime *= interval;  // reported in seconds from here on
    }
    out.push_back(r);
  }
  return out;
}

void writeWindowStatistics(SummaryWriter& out, const std::vector<QuantityStatistics>& qs) {
  out.add("stats_rule", "MSER-5 per quantity",
          "window statistics: the start-up cut by MSER-5 (batch means of 5 samples; White 1997), the standard error "
          "sigma sqrt(tau_int / n) with tau_int from the measured autocorrelation (Sokal's window, c = 6); stationary = "
          "yes when the window's halves agree within 2 combined standard errors, the linear trend over the window is "
          "below 1 standard deviation, and the window spans at least 20 autocorrelation times");
  for (const auto& q : qs) {
    const std::string c = q.column;
    out.add(c + "_from_s", q.fromTime);
    out.add(c + "_to_s", q.toTime);
    out.add(c + "_samples", double(q.s.count));
    out.add(c + "_mean", q.s.mean);
    out.add(c + "_sem", q.s.standardError);
    out.add(c + "_sd", q.s.stddev);
    out.add(c + "_min", q.s.min);
    out.add(c + "_max", q.s.max);
    out.add(c + "_min_0.1s", q.min01);
    out.add(c + "_max_0.1s", q.max01);
    out.add(c + "_autocorrelation_s", q.s.autocorrelationTime);
    out.add(c + "_stationary", q.s.stationary ? "yes" : "no", q.verdict);
  }
}

}  // namespace icebond::scenes
