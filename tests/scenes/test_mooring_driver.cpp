// Scene `mooring` (scenes/moordyn_driver_scene.cpp): a MoorDyn file driven at rest settles on the
// analytic elastic catenary; the file mooring-static writes reads back to the same lines; a sinusoid
// moves the fairleads as asked; options that would change the results and are not supported stop the
// run with their name.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "mooring/moordyn_reader.h"
#include "mooring/mooring_system.h"
#include "runtime/output.h"
#include "../test_support.h"

using namespace icebond;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("icebond_test_mooring_driver_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The last row of a CSV as numbers, and the header.
std::vector<double> lastRow(const fs::path& csv, std::vector<std::string>* header = nullptr) {
  std::ifstream in(csv);
  std::string line, last, first;
  std::getline(in, first);
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  if (header) {
    header->clear();
    std::stringstream h(first);
    for (std::string c; std::getline(h, c, ',');) header->push_back(c);
  }
  std::vector<double> v;
  std::stringstream s(last);
  for (std::string c; std::getline(s, c, ',');) v.push_back(std::stod(c));
  return v;
}

const std::string kChain = std::string(ICEBOND_TEST_DATA_DIR) + "/mooring/three_line_chain.dat";

}  // namespace

// Lumped-mass lines at rest, after the file's initial-condition relaxation (dtIC 1 s, threshIC 1e-3)
// and 5 s of free lines: the fairlead H and V of every line against the elastic catenary with seabed
// contact (Jonkman 2007), within 0.1 %.
TEST(MooringDriver, AtRestMatchesTheAnalyticCatenary) {
  const fs::path d = scratch("rest");
  const auto r = icebond::testing::runCli("run mooring --set moordyn=" + kChain + " --set duration=5 --out " +
                                          (d / "run").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("initial condition converged"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("CdScaleIC"), std::string::npos) << "an option without effect is listed: " << r.output;
  const std::vector<double> row = lastRow(d / "run" / "timeseries.csv");
  mooring::MooringSystemConfig c = mooring::readMoorDynFile(kChain).config;
  c.model = mooring::MooringModel::QuasiStaticCatenary;
  const mooring::MooringSystem statics(c);
  const auto sols = statics.staticSolutions(Eigen::Isometry3d::Identity());
  ASSERT_EQ(row.size(), 7u + 4u * sols.size());
  for (std::size_t i = 0; i < sols.size(); ++i) {
    const double fx = row[7 + 4 * i + 1], fy = row[7 + 4 * i + 2], fz = row[7 + 4 * i + 3];
    EXPECT_NEAR(std::hypot(fx, fy), sols[i].horizontalForce, 1e-3 * sols[i].horizontalForce) << "line " << i + 1;
    EXPECT_NEAR(-fz, sols[i].verticalForce, 1e-3 * sols[i].verticalForce) << "line " << i + 1;
  }
  const auto kv = scenes::readKeyValues(d / "run" / "summary.ini");
  ASSERT_TRUE(kv.count("initial_condition_residual"));
  EXPECT_LT(std::stod(kv.at("initial_condition_residual")), 1e-3);
  EXPECT_TRUE(fs::exists(d / "run" / "nodes.csv"));
}

// mooring-static writes the Arctic Spar's mooring as a MoorDyn file; read back through the driver
// (catenary lines at rest) it gives mooring-static's own pretension.
TEST(MooringDriver, MooringStaticFileReadsBackToTheSameLines) {
  const fs::path d = scratch("static");
  auto r = icebond::testing::runCli("run mooring-static --set settle=0 --out " + (d / "static").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const double pretension = std::stod(scenes::readKeyValues(d / "static" / "summary.ini").at("pretension_N"));
  r = icebond::testing::runCli("run mooring --set model=catenary --set duration=0.1 --set moordyn=" +
                               (d / "static" / "arctic_spar_moordyn.dat").string() + " --out " + (d / "drive").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::vector<double> row = lastRow(d / "drive" / "timeseries.csv");
  ASSERT_EQ(row.size(), 7u + 4u * 14u);
  for (int i = 0; i < 14; ++i) EXPECT_NEAR(row[7 + 4 * i], pretension, 1e-9 * pretension) << "line " << i + 1;
}

TEST(MooringDriver, SinusoidMovesTheFairleads) {
  const fs::path d = scratch("sinusoid");
  const auto r = icebond::testing::runCli("run mooring --set moordyn=" + kChain +
                                          " --set model=catenary --set motion=sinusoid --set amplitude-surge=3"
                                          " --set period-surge=8 --set duration=2 --set node-interval=0 --out " +
                                          (d / "run").string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::vector<std::string> header;
  const std::vector<double> row = lastRow(d / "run" / "timeseries.csv", &header);
  ASSERT_EQ(header[1], "surge_m");
  EXPECT_NEAR(row[1], 3.0 * std::sin(2 * M_PI * 2.0 / 8.0), 1e-9);  // t = 2 s: a quarter period, +3 m
  // moved 3 m towards line 1's anchor at +x: line 1 slackens, lines 2 and 3 tighten
  mooring::MooringSystemConfig c = mooring::readMoorDynFile(kChain).config;
  c.model = mooring::MooringModel::QuasiStaticCatenary;
  const auto rest = mooring::MooringSystem(c).staticSolutions(Eigen::Isometry3d::Identity());
  EXPECT_LT(row[7], rest[0].topTension());
  EXPECT_GT(row[11], rest[1].topTension());
}

TEST(MooringDriver, UnsupportedOptionStopsTheRunWithItsName) {
  const fs::path d = scratch("options");
  std::ifstream in(kChain);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string options = "---------------------- OPTIONS -----------------------------------------\n";
  s.insert(s.find(options) + options.size(), "AB3      tScheme      - time integrator\n");
  const fs::path f = d / "ab3.dat";
  std::ofstream(f) << s;
  const auto r = icebond::testing::runCli("run mooring --set moordyn=" + f.string() + " --out " + (d / "run").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'tScheme' = AB3 is not supported"), std::string::npos) << r.output;
  const auto missing = icebond::testing::runCli("run mooring --out " + (d / "run2").string());
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("'moordyn' is required"), std::string::npos) << missing.output;
}

// A motion CSV is read from its first line when that line is numbers (a header is optional), and the
// prescribed surge reaches the output.
TEST(MooringDriver, MotionFileWithoutHeaderKeepsItsFirstRow) {
  const fs::path d = scratch("motion");
  std::ofstream(d / "motion.csv") << "0, 2, 0, 0, 0, 0, 0\n10, 2, 0, 0, 0, 0, 0\n";
  const auto r = icebond::testing::runCli("run mooring --set moordyn=" + kChain + " --set model=catenary "
                                          "--set motion=file --set motion-file=" + (d / "motion.csv").string() +
                                          " --set duration=1 --set node-interval=0 --out " + (d / "run").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::vector<double> row = lastRow(d / "run" / "timeseries.csv");
  EXPECT_EQ(row[1], 2.0);  // surge [m]
}

namespace {
// Every row of a CSV as numbers, by column name.
std::map<std::string, std::vector<double>> columns(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) names.push_back(c);
  std::map<std::string, std::vector<double>> out;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::size_t k = 0;
    for (std::string c; std::getline(s, c, ',') && k < names.size(); ++k) out[names[k]].push_back(std::stod(c));
  }
  return out;
}
double maxTensionIn(const std::map<std::string, std::vector<double>>& c, double from, double to) {
  double m = 0.0;
  for (const auto& [name, v] : c)
    if (name.size() > 9 && name.compare(name.size() - 9, 9, "tension_N") == 0)
      for (std::size_t i = 0; i < v.size(); ++i)
        if (c.at("time_s")[i] >= from && c.at("time_s")[i] < to) m = std::max(m, v[i]);
  return m;
}
}  // namespace

// The sinusoid as documented: x(t) = r(t) A sin(2 pi t / T + phase), r = (1 - cos(pi t / ramp)) / 2 up to
// ramp-time, then 1; every row to round-off. And what the ramp is for: lumped-mass lines started at full
// velocity overshoot their steady maximum tension (by 88 % here); ramped over two periods, the start-up
// excess is less than a third of that.
TEST(MooringDriver, RampAndPhaseShapeTheSinusoid) {
  const fs::path d = scratch("ramp");
  const std::string motion = " --set moordyn=" + kChain + " motion=sinusoid amplitude-surge=3 period-surge=8 "
                             "duration=48 node-interval=0 output-interval=0.05";
  auto r = icebond::testing::runCli("run mooring --out " + (d / "ramped").string() + motion +
                                    " phase-surge=30 ramp-time=16 -q");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto ramped = columns(d / "ramped" / "timeseries.csv");
  const auto& t = ramped.at("time_s");
  ASSERT_GT(t.size(), 900u);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double ramp = t[i] < 16 ? 0.5 * (1 - std::cos(M_PI * t[i] / 16)) : 1.0;
    ASSERT_NEAR(ramped.at("surge_m")[i], ramp * 3 * std::sin(2 * M_PI * t[i] / 8 + M_PI / 6), 1e-9) << "t = " << t[i];
  }
  r = icebond::testing::runCli("run mooring --out " + (d / "sudden").string() + motion + " phase-surge=30 -q");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto sudden = columns(d / "sudden" / "timeseries.csv");
  EXPECT_NEAR(sudden.at("surge_m")[0], 3 * std::sin(M_PI / 6), 1e-12) << "the phase sets the start";
  const double steady = maxTensionIn(ramped, 32, 49), steadySudden = maxTensionIn(sudden, 32, 49);
  EXPECT_NEAR(steady, steadySudden, 0.01 * steady) << "the same steady state either way";
  const double excessSudden = maxTensionIn(sudden, 0, 16) / steady - 1, excessRamped = maxTensionIn(ramped, 0, 16) / steady - 1;
  EXPECT_GT(excessSudden, 0.3);
  EXPECT_LT(excessRamped, excessSudden / 3) << "ramped " << excessRamped << ", sudden " << excessSudden;
  // ramp and phase belong to sinusoids
  r = icebond::testing::runCli("run mooring --out " + (d / "bad").string() + " --set moordyn=" + kChain + " ramp-time=5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("'ramp-time' needs motion=sinusoid"), std::string::npos) << r.output;
}

// A motion file's velocity holds to its last row: a file that ends at t = 4 s gives, in its last row, the
// row of a longer file of the same straight-line motion (before: a central difference across the clamped
// end halved the fairlead velocity there, and the lumped-mass tension was off).
TEST(MooringDriver, MotionFileVelocityHoldsToTheLastRow) {
  const fs::path d = scratch("motion_end");
  std::ofstream(d / "short.csv") << "time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg\n0,0,0,0,0,0,0\n4,2,0,0,0,0,0\n";
  std::ofstream(d / "long.csv") << "time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg\n0,0,0,0,0,0,0\n8,4,0,0,0,0,0\n";
  for (const char* f : {"short", "long"}) {
    const auto r = icebond::testing::runCli("run mooring --set moordyn=" + kChain + " motion=file motion-file=" +
                                            (d / (std::string(f) + ".csv")).string() +
                                            " duration=4 node-interval=0 output-interval=0.5 -q --out " + (d / f).string());
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const std::vector<double> a = lastRow(d / "short" / "timeseries.csv"), b = lastRow(d / "long" / "timeseries.csv");
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a[0], 4.0);
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-9 * (1 + std::abs(b[k]))) << "column " << k;
}
