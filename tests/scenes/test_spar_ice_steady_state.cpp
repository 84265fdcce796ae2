// spar-ice for the steady-state study (issue 25): the default scene is the paper's base ice with calibrated
// bonds; a run from an initial offset is bitwise repeatable and resumes bitwise; a run's summary holds the
// window statistics of every reported quantity; and the offset can come from an earlier run's mean load.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../test_support.h"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("icebond_steady_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

using icebond::testing::fileText;

// "key = value" or "key=value" (derived: only behind "# derived: ", scene.ini's notes); NaN when absent
double iniValue(const fs::path& file, const std::string& key, bool derived = false) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (derived != (line.rfind("# derived: ", 0) == 0)) continue;
    if (derived) line = line.substr(11);
    if (line.rfind(key, 0) != 0) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos || line.substr(key.size(), eq - key.size()).find_first_not_of(' ') != std::string::npos)
      continue;
    return std::stod(line.substr(eq + 1));
  }
  return std::nan("");
}

std::string iniText(const fs::path& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key + "=", 0) == 0) return line.substr(key.size() + 1);
  return "";
}

// a small domain: a few thousand particles, the shipped Arctic Spar and its catenary lines
const std::string kSmall = " -q --threads 1 --set domain-width=12 upstream-length=4 downstream-length=25";

}  // namespace

TEST(SparIceSteadyState, TheDefaultSceneIsThePapersBaseIceWithCalibratedBonds) {
  const fs::path dir = scratch("default");
  const std::string cache = (dir / "cache").string();
  auto r = icebond::testing::runCli("calibrate --flexural-strength 0.75e6 --elastic-modulus 4e9 --thickness 2 --cache " +
                                    cache + " --out " + (dir / "calibration.ini").string());
  ASSERT_EQ(r.code, 0) << r.output;
  r = icebond::testing::runCli("run spar-ice" + kSmall + " --out " + (dir / "run").string() +
                               " --set duration=0.001 calibration-cache=" + cache);
  ASSERT_EQ(r.code, 0) << r.output;
  const fs::path ini = dir / "run" / "scene.ini";
  EXPECT_EQ(iniValue(ini, "ice-speed"), 0.5);
  EXPECT_EQ(iniValue(ini, "ice-thickness"), 2.0);
  EXPECT_EQ(iniValue(ini, "ice-elastic-modulus"), 4e9);
  EXPECT_EQ(iniValue(ini, "ice-flexural-strength"), 0.75e6);
  // the calibrated bonds, not the micro default sigma_c = 0.49 MPa
  EXPECT_EQ(iniValue(ini, "bond-strength", true), iniValue(dir / "calibration.ini", "bond_strength_Pa"));
  EXPECT_EQ(iniValue(ini, "bond-youngs-modulus", true), iniValue(dir / "calibration.ini", "bond_youngs_modulus_Pa"));
  EXPECT_NE(iniValue(ini, "bond-strength", true), 0.49e6);
  // and the beam of that calibration shows the paper's sigma_f and E within the calibration's tolerances
  EXPECT_NEAR(iniValue(dir / "calibration.ini", "flexural_strength_Pa"), 0.75e6, 0.02 * 0.75e6);
  EXPECT_NEAR(iniValue(dir / "calibration.ini", "beam_modulus_Pa"), 4e9, 0.01 * 4e9);
  fs::remove_all(dir);
}

TEST(SparIceSteadyState, ARunFromAnOffsetIsRepeatableAndResumesBitwise) {
  const fs::path dir = scratch("offset");
  const std::string offset = " --set initial-offset=mean-load offset-ice-Fx=1.5e6 offset-ice-Fz=1e6 offset-ice-My=1.2e7";
  const std::string base = "run spar-ice" + kSmall + offset + " duration=0.16";
  auto r = icebond::testing::runCli(base + " --out " + (dir / "a").string());
  ASSERT_EQ(r.code, 0) << r.output;
  r = icebond::testing::runCli(base + " --out " + (dir / "b").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(fileText(dir / "a" / "timeseries.csv"), fileText(dir / "b" / "timeseries.csv"));
  EXPECT_EQ(fileText(dir / "a" / "broken_bonds.csv"), fileText(dir / "b" / "broken_bonds.csv"));
  // the hull starts at the equilibrium the scene reports, and the ice has reached it
  const double x0 = iniValue(dir / "a" / "summary.ini", "hull_start_surge");
  EXPECT_GT(x0, 5.0);
  EXPECT_NEAR(iniValue(dir / "a" / "scene.ini", "hull-start-surge", true), x0, 1e-8 * x0);
  EXPECT_GT(iniValue(dir / "a" / "summary.ini", "max_ice_Fx_N"), 0.0);
  // interrupted half-way (a checkpoint at 0.08 s ends the first leg), then resumed to the end
  r = icebond::testing::runCli("run spar-ice" + kSmall + offset + " duration=0.08 --checkpoint-every 0.04 --out " +
                               (dir / "c").string());
  ASSERT_EQ(r.code, 0) << r.output;
  r = icebond::testing::runCli("resume " + (dir / "c").string() + " -q --duration 0.16");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(fileText(dir / "a" / "timeseries.csv"), fileText(dir / "c" / "timeseries.csv"));
  EXPECT_EQ(fileText(dir / "a" / "broken_bonds.csv"), fileText(dir / "c" / "broken_bonds.csv"));
  fs::remove_all(dir);
}

TEST(SparIceSteadyState, TheSummaryHoldsWindowStatisticsAndFeedsTheNextRunsOffset) {
  const fs::path dir = scratch("stats");
  auto r = icebond::testing::runCli("run spar-ice" + kSmall + " --set duration=0.3 --out " + (dir / "pilot").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const fs::path sum = dir / "pilot" / "summary.ini";
  for (const char* q : {"ice_Fx_N", "ice_Fz_N", "ice_My_Nm", "surge_m", "heave_m", "pitch_deg", "tension_line08_N"}) {
    const std::string c = q;
    for (const char* k : {"_from_s", "_to_s", "_mean", "_sem", "_min", "_max", "_max_0.1s"})
      EXPECT_FALSE(std::isnan(iniValue(sum, c + k))) << c + k;
    const std::string verdict = iniText(sum, c + "_stationary");
    EXPECT_TRUE(verdict == "yes" || verdict == "no") << c;
    EXPECT_LE(iniValue(sum, c + "_min"), iniValue(sum, c + "_mean"));
    EXPECT_GE(iniValue(sum, c + "_max"), iniValue(sum, c + "_max_0.1s"));  // a 0.1-s mean never exceeds the peak
  }
  // breaks of the pushing boundary are counted apart: those within (driven-rows + 2) D of the feed boundary
  {
    const fs::path scene = dir / "pilot" / "scene.ini";
    const double reach = iniValue(scene, "feed-boundary-x", true) + (2 + 2) * iniValue(scene, "particle-diameter", true);
    ASSERT_TRUE(std::isfinite(reach));
    std::ifstream csv(dir / "pilot" / "broken_bonds.csv");
    std::string line;
    std::getline(csv, line);
    int near = 0, all = 0;
    while (std::getline(csv, line)) {
      std::stringstream row(line);
      std::string cell;
      for (int k = 0; k < 4; ++k) std::getline(row, cell, ',');  // time, i, j, x
      near += std::stod(cell) < reach;
      ++all;
    }
    EXPECT_GT(all, 0);
    EXPECT_EQ(iniValue(sum, "boundary_broken_bonds"), near);
    EXPECT_EQ(iniValue(sum, "broken_bonds"), all);
  }
  // 0.3 s of a start-up is not a steady state: the surge has barely moved and keeps moving
  EXPECT_EQ(iniText(sum, "surge_m_stationary"), "no");
  // the next run starts at the equilibrium under the pilot's window means
  r = icebond::testing::runCli("run spar-ice" + kSmall + " --set duration=0.001 initial-offset=mean-load offset-from-run=" +
                               (dir / "pilot").string() + " --out " + (dir / "run").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NEAR(iniValue(dir / "run" / "summary.ini", "offset_load_Fx"), iniValue(sum, "ice_Fx_N_mean"),
              1e-9 * std::abs(iniValue(sum, "ice_Fx_N_mean")));
  EXPECT_NEAR(iniValue(dir / "run" / "summary.ini", "offset_load_My"), iniValue(sum, "ice_My_Nm_mean"),
              1e-9 * std::abs(iniValue(sum, "ice_My_Nm_mean")));
  EXPECT_EQ(iniValue(dir / "run" / "summary.ini", "offset_source_simulated_s"), 0.3);
  // a load key beside offset-from-run, or an offset key with the hull at rest, is refused by name
  r = icebond::testing::runCli("run spar-ice" + kSmall + " --set duration=0.001 initial-offset=mean-load offset-from-run=" +
                               (dir / "pilot").string() + " offset-ice-Fx=1e6 --out " + (dir / "bad").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("offset-ice-Fx"), std::string::npos) << r.output;
  r = icebond::testing::runCli("run spar-ice" + kSmall + " --set duration=0.001 offset-ice-Fx=1e6 --out " +
                               (dir / "bad2").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("initial-offset"), std::string::npos) << r.output;
  fs::remove_all(dir);
}
