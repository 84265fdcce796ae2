// The coupled scene end to end (small sheet, short run): outputs exist and agree with each other,
// and the ice first touches the hull when kinematics says it must: the sheet starts with its nearest
// particle `ice-gap` from the 40-degree cone and drifts at v, so the clearance closes at v sin(40 deg).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../test_support.h"

namespace fs = std::filesystem;

namespace {
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}
// timeseries.csv's header: column name -> index
std::map<std::string, std::size_t> columnsOf(const std::string& headerLine) {
  const auto header = split(headerLine);
  std::map<std::string, std::size_t> col;
  for (std::size_t k = 0; k < header.size(); ++k) col[header[k]] = k;
  return col;
}

struct LoadSample {
  double time, fx, fz;
  int broken, contacts;
};
std::vector<LoadSample> readLoads(const fs::path& csvFile) {
  std::ifstream csv(csvFile);
  std::string line;
  std::getline(csv, line);
  const auto col = columnsOf(line);
  std::vector<LoadSample> out;
  while (std::getline(csv, line)) {
    const auto v = split(line);
    out.push_back({std::stod(v[col.at("time_s")]), std::stod(v[col.at("ice_Fx_N")]), std::stod(v[col.at("ice_Fz_N")]),
                   int(std::stod(v[col.at("broken_bonds")])), int(std::stod(v[col.at("hull_contacts")]))});
  }
  return out;
}
}  // namespace

TEST(SparIce, FirstContactTimeAndConsistentOutputs) {
  const fs::path out = fs::temp_directory_path() / ("icebond_spar_ice_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const double gap = 0.01, speed = 0.5;
  const std::string cmd = std::string(ICEBOND_CLI_PATH) + " run spar-ice --out " + out.string() +
                          " --set domain-width=8 --set upstream-length=3 --set lateral-boundary=free --set feed=no"
                          " --set initial-sheet=upstream"
                          " --set duration=0.12 --set output-interval=0.0005"
                          " --set floater=design --set mooring=spring --set ice-gap=" + std::to_string(gap) +
                          " --set ice-speed=" + std::to_string(speed) + " -q > " + (out.string() + ".log") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out.string() << ".log";
  std::string line;
  {
    std::ifstream csv(out / "timeseries.csv");
    std::getline(csv, line);
  }
  const auto col = columnsOf(line);
  for (const char* c : {"time_s", "ice_Fx_N", "ice_Fz_N", "ice_My_Nm", "surge_m", "pitch_deg", "broken_bonds",
                        "hull_contacts"})
    ASSERT_TRUE(col.count(c)) << c;
  const auto loads = readLoads(out / "timeseries.csv");
  ASSERT_FALSE(loads.empty());
  double firstContact = -1;
  for (const LoadSample& s : loads)
    if (s.contacts > 0) {
      firstContact = s.time;
      break;
    }
  const double lastBroken = loads.back().broken;
  const double expected = gap / (speed * std::sin(40.0 * M_PI / 180.0));
  ASSERT_GT(firstContact, 0) << "the ice never reached the hull";
  EXPECT_NEAR(firstContact, expected, 0.05 * expected + 0.0005) << "first contact vs clearance / (v sin 40)";
  // every broken bond is in broken_bonds.csv
  std::ifstream broken(out / "broken_bonds.csv");
  int rows = -1;
  while (std::getline(broken, line)) ++rows;
  EXPECT_EQ(rows, int(lastBroken));
  EXPECT_TRUE(fs::exists(out / "summary.ini"));
  EXPECT_TRUE(fs::exists(out / "scene.ini"));
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
}

namespace {
// The value of the first "key = value" line of `file` (or "# key = value": scene.ini's derived notes).
double iniValue(const fs::path& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::string s = line.rfind("# ", 0) == 0 ? line.substr(2) : line;
    if (s.rfind(key, 0) != 0) continue;
    const auto eq = s.find('=');
    if (eq == std::string::npos || s.substr(0, eq).find_first_not_of(' ', key.size()) != std::string::npos) continue;
    return std::stod(s.substr(eq + 1));
  }
  return std::nan("");
}
}  // namespace

// Macro keys: the scene derives its bonds through the calibration (served from the cache that
// `icebond calibrate` filled) and records exactly the calibration's values in scene.ini.
TEST(SparIce, MacroPropertiesGiveTheCalibratedBondsAndConflictWithMicroKeys) {
  const fs::path dir = fs::temp_directory_path() / ("icebond_spar_macro_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cache = (dir / "cache").string();
  auto r = icebond::testing::runCli("calibrate --flexural-strength 0.75e6 --elastic-modulus 3.4e9 --thickness 2 --cache " +
                                    cache + " --out " + (dir / "calibration.ini").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string run = "run spar-ice -q --threads 1 --out " + (dir / "run").string() +
                          " --set ice-flexural-strength=0.75e6 ice-elastic-modulus=3.4e9 calibration-cache=" + cache +
                          " duration=0.001 domain-width=8 upstream-length=3";
  r = icebond::testing::runCli(run);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("from the cache"), std::string::npos) << r.output;
  for (const auto& [derived, calibrated] : {std::pair{"bond-youngs-modulus", "bond_youngs_modulus_Pa"},
                                            std::pair{"bond-strength", "bond_strength_Pa"},
                                            std::pair{"bond-shear-strength", "bond_shear_strength_Pa"}}) {
    const double a = iniValue(dir / "run" / "scene.ini", std::string("derived: ") + derived), b = iniValue(dir / "calibration.ini", calibrated);
    ASSERT_TRUE(std::isfinite(a) && std::isfinite(b)) << derived;
    EXPECT_EQ(a, b) << derived << " in scene.ini vs " << calibrated << " of the calibration";
  }
  // a macro and a micro key for the same property: an error naming both
  r = icebond::testing::runCli(run + " bond-strength=0.3e6 --overwrite");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("bond-strength"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ice-flexural-strength"), std::string::npos) << r.output;
  fs::remove_all(dir);
}


// The speed issue's "the physics does not move with dt", where one run can answer it: a small sheet
// pushed onto the cone at the derived dt (0.5 x the lattice limit) and at dt/2, from the first contact
// through two failure events (6 bonds at 0.048 s, 12 at 0.100 s) to 0.14 s. There the response is
// deterministic in the initial state, so it must converge: window mean and maximum of Fx and Fz within
// 2 % (measured 0.19 % and 0.01 %), every sample within 2 % of the window's largest load (measured
// 0.2 %), and the same failures within one sample (measured: at the same samples). At 0.9 x the limit
// against its half the window mean differs by 85 % and 58 bonds break instead of 12: the test can fail.
// Later, the failure sequence of a fracturing sheet is chaotic: a 1 mm change of the initial gap moves
// the default scene's mean load over 1.5-3.1 s as much as halving dt does (docs/paper_study.md), so a
// single run past the first failures cannot show dt convergence; an ensemble can.
TEST(SparIce, LoadsUpToTheFirstFailuresConvergeInTheTimeStep) {
  const fs::path dir = fs::temp_directory_path() / ("icebond_spar_dt_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string common = " -q --threads 1 --set domain-width=8 upstream-length=3 lateral-boundary=free feed=no"
                             " initial-sheet=upstream duration=0.14 output-interval=0.001 floater=design"
                             " mooring=spring ice-gap=0.01";
  auto r = icebond::testing::runCli("run spar-ice --out " + (dir / "dt").string() + common);
  ASSERT_EQ(r.code, 0) << r.output;
  const double dt = iniValue(dir / "dt" / "scene.ini", "derived: dt");
  ASSERT_GT(dt, 0.0);
  std::ostringstream half;
  half.precision(17);
  half << 0.5 * dt;
  r = icebond::testing::runCli("run spar-ice --out " + (dir / "half").string() + common + " --set dt=" + half.str());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto a = readLoads(dir / "dt" / "timeseries.csv"), b = readLoads(dir / "half" / "timeseries.csv");
  ASSERT_EQ(a.size(), b.size());
  // mean and maximum of Fx, Fz over the samples with the ice on the cone
  struct Window {
    double mean[2] = {0, 0}, max[2] = {0, 0};
    int samples = 0;
  };
  auto onCone = [](const std::vector<LoadSample>& run) {
    Window w;
    for (const LoadSample& s : run) {
      if (s.contacts == 0) continue;
      ++w.samples;
      const double f[2] = {s.fx, s.fz};
      for (int c = 0; c < 2; ++c) {
        w.mean[c] += f[c];
        w.max[c] = std::max(w.max[c], f[c]);
      }
    }
    for (double& m : w.mean) m /= std::max(w.samples, 1);
    return w;
  };
  const Window wa = onCone(a), wb = onCone(b);
  ASSERT_GT(wa.samples, 50) << "the sheet must be on the cone for most of the window";
  ASSERT_GT(a.back().broken, 0) << "the window must hold failures";
  for (int c = 0; c < 2; ++c) {
    EXPECT_NEAR(wb.mean[c] / wa.mean[c], 1.0, 0.02) << (c ? "Fz" : "Fx") << " window mean";
    EXPECT_NEAR(wb.max[c] / wa.max[c], 1.0, 0.02) << (c ? "Fz" : "Fx") << " window maximum";
  }
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(b[k].fx, a[k].fx, 0.02 * wa.max[0]) << "t = " << a[k].time;
    EXPECT_NEAR(b[k].fz, a[k].fz, 0.02 * wa.max[1]) << "t = " << a[k].time;
    // the same failures within one sample (an event can fall either side of a sample boundary)
    const int lo = a[k == 0 ? 0 : k - 1].broken, hi = a[std::min(k + 1, a.size() - 1)].broken;
    EXPECT_TRUE(b[k].broken >= lo && b[k].broken <= hi) << "t = " << a[k].time << ": " << b[k].broken << " broken at dt/2, "
                                                         << a[k].broken << " at dt";
  }
  EXPECT_EQ(b.back().broken, a.back().broken);
  fs::remove_all(dir);
}

// dt-fraction: the derived step is at most that fraction of the lattice limit and within one step per
// output interval of it; above the default 0.5 the log warns by the key's name.
TEST(SparIce, DtFractionSetsTheDerivedStepAndWarnsAboveTheDefault) {
  const fs::path dir = fs::temp_directory_path() / ("icebond_spar_dtf_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  for (const double fraction : {0.25, 0.8}) {
    std::ostringstream f;
    f << fraction;
    const auto r = icebond::testing::runCli("run spar-ice --out " + (dir / f.str()).string() +
                                            " --threads 1 --set domain-width=8 upstream-length=3 duration=0.02"
                                            " --set dt-fraction=" + f.str());
    ASSERT_EQ(r.code, 0) << r.output;
    const double dt = iniValue(dir / f.str() / "scene.ini", "derived: dt");
    const double limit = iniValue(dir / f.str() / "scene.ini", "derived: stability-limit");
    ASSERT_GT(limit, 0.0);
    EXPECT_LE(dt / limit, fraction * (1 + 1e-12));
    EXPECT_GT(dt / limit, 0.95 * fraction);  // 0.01 s output interval: more than 20 steps each
    EXPECT_EQ(r.output.find("warning: parameter 'dt-fraction'") != std::string::npos, fraction > 0.5) << r.output;
  }
  fs::remove_all(dir);
}
