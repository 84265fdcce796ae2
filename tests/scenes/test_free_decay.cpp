// Scene `free-decay` and the Arctic Spar design calculation: the spar's heave and pitch free-decay
// periods against Jang & Kim 2021 Table 2 (24.7 s, 39.0 s; 3 %), the heave period against a closed
// form computed here from the DESIGN.md geometry (0.5 %), the CLI outputs, and bad input.
#include <gtest/gtest.h>

#include "tests/test_support.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "common/validation.h"
#include "floater/arctic_spar.h"
#include "scenes/free_decay_scene.h"
#include "runtime/output.h"

namespace fs = std::filesystem;
using namespace icebond::scenes;

namespace {

using icebond::testing::CliResult;
CliResult cli(const std::string& args) { return icebond::testing::runCli(args); }

fs::path tempDir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("icebond_free_decay_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

// Heave period of the DESIGN.md section 6 spar from closed forms: cylinder R = 18 m from -204 to -3 m,
// 40 deg cone above; m = rho V - F_v / g; A33 = rho D^3 / 3; C33 = rho g pi r_wl^2.
double closedFormHeavePeriod() {
  const double rho = 1025.0, g = 9.80665, fv = 2.45e7;
  const double k = 1.0 / std::tan(40.0 * M_PI / 180.0), rw = 18.0 + 3.0 * k;
  const double v = M_PI * 18.0 * 18.0 * 201.0 + M_PI * 3.0 / 3.0 * (18.0 * 18.0 + 18.0 * rw + rw * rw);
  const double m = rho * v - fv / g;
  return 2 * M_PI * std::sqrt((m + rho * 36.0 * 36.0 * 36.0 / 3.0) / (rho * g * M_PI * rw * rw));
}

}  // namespace

TEST(FreeDecayArcticSparDesign, HitsTargetsAndFloatsAtItsDraft) {
  const ArcticSparDesign d = designArcticSpar();
  EXPECT_NEAR(d.surgePeriod, 272.3, 1e-6 * 272.3);
  EXPECT_NEAR(d.pitchPeriod, 39.0, 1e-6 * 39.0);
  // floats: rho g V = m g + F_v
  EXPECT_NEAR(1025.0 * 9.80665 * d.displacedVolume, d.mass * 9.80665 + 2.45e7, 1e-9 * d.mass * 9.80665);
  EXPECT_NEAR(d.heavePeriod, closedFormHeavePeriod(), 1e-6 * d.heavePeriod);
  // DESIGN.md section 6 expects m ~ 2.11e8 kg and KG ~ 84 m
  EXPECT_NEAR(d.mass, 2.11e8, 0.01e8);
  EXPECT_NEAR(d.kg, 84.0, 2.0);
  EXPECT_GT(d.gm, 0.0);
}

TEST(FreeDecayArcticSparDesign, RejectsImpossibleTargets) {
  ArcticSparInputs in;
  in.targetPitchPeriod = 5.0;  // shorter than any KG allows
  EXPECT_THROW(designArcticSpar(in), icebond::ParameterError);
  in = ArcticSparInputs{};
  in.draft = -3;
  try {
    designArcticSpar(in);
    FAIL();
  } catch (const icebond::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("'draft'"), std::string::npos) << e.what();
  }
}

// The scene result: heave (2 m) and pitch (2 deg) free-decay periods of the built-in design (strip
// theory; KG was solved for the paper's pitch period) through the CLI, against Table 2 within 3 %; heave
// also within 0.5 % of the closed form above. The shipped file (the scene's default: BEM coefficients to 4 rad/s
// with the lid, keel drag) in heave and pitch (its KG solved with its BEM A(w) for 39 s): against its own linear
// 6-DOF prediction within 0.5 % (measured heave 24.303 s, -0.05 %; pitch 39.042 s in these 5 periods, +0.11 %;
// with the table cut at 0.95 rad/s pitch was 38.63 s, -0.9 %: the kernel then carried less added mass than the
// table) and Table 2 within 3 %.
TEST(FreeDecayScene, HeaveAndPitchPeriodsMatchThePaper) {
  struct Case {
    const char* dof;
    double paper;
  };
  // with the linear stand-in of the hull design (closed form known), with the 14-line catenary
  // mooring, and the shipped file (the default floater) with the catenary mooring
  for (const std::string mooring : {"spring", "catenary", "file"})
  for (const Case c : {Case{"heave", 24.7}, Case{"pitch", 39.0}}) {
    const fs::path out = tempDir(c.dof);
    const std::string floater = mooring == "file" ? "" : " --set floater=design";
    const CliResult r = cli(std::string("run free-decay --set dof=") + c.dof + floater + " --set mooring=" +
                            (mooring == "file" ? std::string("catenary") : mooring) +
                            " --set offset=2 --set duration=" + std::to_string(5 * c.paper) + " --out " +
                            out.string() + " -q");
    ASSERT_EQ(r.code, 0) << r.output;
    auto kv = readKeyValues(out / "summary.ini");
    ASSERT_TRUE(kv.count("period_s")) << r.output;
    ASSERT_TRUE(kv.count("damping_ratio"));
    const double period = std::stod(kv["period_s"]);
    RecordProperty(std::string(c.dof) + "_" + mooring + "_period_s", kv["period_s"]);
    if (mooring == "file") {
      ASSERT_TRUE(kv.count("predicted_period_s"));
      const double predicted = std::stod(kv["predicted_period_s"]);
      EXPECT_NEAR(period, predicted, 0.005 * predicted) << c.dof << ", shipped file";
      EXPECT_NEAR(period, c.paper, 0.03 * c.paper) << c.dof << ", shipped file";
    } else {
      EXPECT_NEAR(period, c.paper, 0.03 * c.paper) << c.dof << " with " << mooring;
    }
    if (std::string(c.dof) == "heave" && mooring == "spring") {
      EXPECT_NEAR(period, closedFormHeavePeriod(), 0.005 * period);
    }
    EXPECT_NE(r.output.find("Table 2"), std::string::npos) << r.output;
    std::ifstream csv(out / "timeseries.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg", 0), 0u) << header;
    // the shipped file's radiation memory (BEM) is among the loads
    EXPECT_EQ(header.find("radiation_Fz_N") != std::string::npos, mooring == "file") << header;
    fs::remove_all(out);
  }
}

// Nonlinear buoyancy, heave only: the 2 m offset moves the waterline along the cone, so the period
// differs a little from the linear one (measured +0.3 %) but stays within 1 %; quadratic keel drag
// gives a positive damping ratio.
TEST(FreeDecayScene, NonlinearHeaveAndKeelDrag) {
  FreeDecaySetup s;
  s.dof = 2;
  s.offset = 2.0;
  s.duration = 125.0;
  s.nonlinearHydrostatics = true;
  s.singleDof = true;
  s.keelDragCoefficient = 1.0;
  const FreeDecayResult r = runFreeDecay(s);
  ASSERT_TRUE(r.estimate.valid());
  EXPECT_NEAR(r.estimate.period, r.predictedPeriod, 0.01 * r.predictedPeriod);
  EXPECT_GT(r.estimate.dampingRatio, 1e-4);
  EXPECT_LT(r.estimate.dampingRatio, 0.05);
}

// Hull and 14-line mooring designed together: the hull floats with the mooring's own vertical load
// (rho g V = m g + F_v, 1e-9), keeps the pitch period, and a heave decay on quasi-static catenary
// lines stays within 3 % of Table 2 (measured 24.37 s, -1.3 %: the mooring adds K33 = 2.9e5 N/m and
// pulls 3.97e7 N instead of the stand-in's 2.45e7 N) and within 0.5 % of the linear prediction.
TEST(FreeDecayScene, CoupledWithTheMooringSystem) {
  const CoupledArcticSparDesign c = designArcticSparWithMooring();
  const double g = c.hull.inputs.water.gravity;
  EXPECT_NEAR(c.hull.inputs.water.density * g * c.hull.displacedVolume, c.hull.mass * g + c.mooring.verticalLoadOnHull,
              1e-9 * c.hull.mass * g);
  EXPECT_NEAR(c.mooring.inputs.hullMass, c.hull.mass, 1e-6 * c.hull.mass);
  EXPECT_NEAR(c.hull.pitchPeriod, 39.0, 1e-6 * 39.0);
  EXPECT_GT(c.mooring.stiffnessAtRest(2, 2), 0.0);
  FreeDecaySetup s;
  s.dof = 2;
  s.offset = 2.0;
  s.duration = 5 * 24.7;
  s.mooring = FreeDecayMooring::Catenary;
  const FreeDecayResult r = runFreeDecay(s);
  ASSERT_TRUE(r.estimate.valid());
  RecordProperty("heave_period_catenary_s", std::to_string(r.estimate.period));
  EXPECT_NEAR(r.estimate.period, 24.7, 0.03 * 24.7);
  EXPECT_NEAR(r.estimate.period, r.predictedPeriod, 0.005 * r.predictedPeriod);
}

TEST(FreeDecayScene, BadInputNamesTheParameter) {
  const fs::path out = tempDir("bad");
  CliResult r = cli("run free-decay --set dof=wobble --out " + out.string() + " -q");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("dof"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wobble"), std::string::npos) << r.output;
  r = cli("run free-decay --set offset=80 --out " + out.string() + " -q");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("offset"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("50"), std::string::npos) << r.output;
  fs::remove_all(out);
}
