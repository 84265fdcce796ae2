// `icebond stats DIR`: the window statistics of a run's time series (runtime/window_statistics.h).
#include <boost/program_options.hpp>
#include <filesystem>
#include <iostream>

#include "common/validation.h"
#include "runtime/output.h"
#include "runtime/scene_registry.h"
#include "runtime/window_statistics.h"

namespace icebond::scenes {

namespace {

// `icebond stats DIR [--out FILE]`: the window statistics of any spar-ice run directory
int statsCommand(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  po::options_description opts("stats options");
  std::string dir, outFile;
  opts.add_options()("help,h", "help")("dir", po::value(&dir), "run directory")(
      "out", po::value(&outFile), "write the statistics here (default: DIR/statistics.ini)");
  po::positional_options_description pos;
  pos.add("dir", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
  po::notify(vm);
  if (vm.count("help") || dir.empty()) {
    std::cout << "icebond stats DIR [--out FILE]: window statistics and stationarity of a spar-ice run's "
                 "timeseries.csv (the keys spar-ice writes to summary.ini)\n"
              << opts;
    return dir.empty() && !vm.count("help") ? 2 : 0;
  }
  const std::filesystem::path csv = std::filesystem::path(dir) / "timeseries.csv";
  if (!std::filesystem::is_regular_file(csv))
    throw ParameterError("parameter 'DIR' = '" + dir + "': no timeseries.csv there");
  const auto qs = windowStatistics(csv, sparIceStatisticsColumns());
  const std::filesystem::path file = outFile.empty() ? std::filesystem::path(dir) / "statistics.ini" : std::filesystem::path(outFile);
  {
    SummaryWriter sum(file, "IceBond window statistics of " + csv.string());
    writeWindowStatistics(sum, qs);
  }
  for (const auto& q : qs)
    std::cout << q.column << ": " << q.fromTime << "-" << q.toTime << " s, mean " << q.s.mean << " +- "
              << q.s.standardError << " (SE), min " << q.s.min << ", max " << q.s.max << " (0.1 s: " << q.max01
              << "), tau " << q.s.autocorrelationTime << " s; stationary " << (q.s.stationary ? "yes" : "no") << " ("
              << q.verdict << ")\n";
  std::cout << "wrote " << file.string() << "\n";
  return 0;
}

const SceneRegistrar kStats(CommandDefinition{
    "stats", "window statistics and stationarity of a run's time series (icebond stats DIR)", statsCommand});

}  // namespace
}  // namespace icebond::scenes
