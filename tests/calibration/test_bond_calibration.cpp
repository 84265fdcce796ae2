// Macro -> micro bond calibration (calibration/bond_calibration.h) on a small four-point beam (the paper's
// section, b x h = 2.733 x 2.0 m, L = 12 m = 6 h, Li = 4 m, 0.02 m/s): the calibration hits E within 1 %
// and sigma_f within 2 % in a few runs; a second identical call is served from the cache with no
// bending run and bit-identical parameters, also through the CLI's --out INI; and the two scalings the
// root finder relies on hold: doubling the lattice's moduli doubles E_beam (1 %), doubling sigma_c
// doubles sigma_f (1 %). The spans are rounded to whole diameters: 16 D = 12.15 m and 5 D = 3.80 m.
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <system_error>

#include "common/validation.h"
#include "calibration/bond_calibration.h"
#include "calibration/four_point_bending.h"
#include "runtime/output.h"
#include "tests/test_support.h"

namespace fs = std::filesystem;
using namespace icebond::scenes;
using icebond::testing::OneThread;

namespace {

FourPointBendingSetup smallBeam() {
  FourPointBendingSetup s;
  s.thickness = 2.0;
  s.supportSpan = 12.0;
  s.loadingSpan = 4.0;
  s.pinSpeed = 0.02;
  s.bond.dampingRatio = 0.1;
  return s;
}

// A cache folder of this test process, removed when the process ends.
const fs::path& cacheDir() {
  struct Dir {
    fs::path path = fs::temp_directory_path() / ("icebond_calibration_test_" + std::to_string(::getpid()));
    ~Dir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

// The request the CLI builds for the same beam and targets (contact modulus = target E).
BondCalibrationRequest request() {
  BondCalibrationRequest q;
  q.elasticModulus = 3.4e9;
  q.flexuralStrength = 0.75e6;
  q.beam = smallBeam();
  q.beam.ice.youngsModulus = q.elasticModulus;
  q.cacheDir = cacheDir();
  return q;
}

// One calibration shared by the tests that need it (the expensive part).
const BondCalibration& firstCalibration() {
  static const std::optional<BondCalibration> c = [] {
    const OneThread oneThread;
    fs::remove_all(cacheDir());
    return std::optional<BondCalibration>(calibrateBonds(request(), &std::cout));
  }();
  return *c;
}

// Bending runs of the scaling tests, memoised by (E_b, sigma_c, contact modulus).
const FourPointBendingResult& bent(double bondModulus, double bondStrength, double contactModulus = 4e9) {
  static std::map<std::array<double, 3>, FourPointBendingResult> runs;
  const std::array<double, 3> key{bondModulus, bondStrength, contactModulus};
  auto it = runs.find(key);
  if (it == runs.end()) {
    const OneThread oneThread;
    FourPointBendingSetup s = smallBeam();
    s.bond.youngsModulus = bondModulus;
    s.bond.tensileStrength = s.bond.shearStrength = bondStrength;
    s.ice.youngsModulus = contactModulus;
    it = runs.emplace(key, runFourPointBending(s)).first;
    std::printf("  E_b = %.2f GPa, sigma_c = %.3f MPa, contact E = %.1f GPa: E_beam = %.4f GPa, sigma_f = %.4f MPa, "
                "first break %.4f MPa, %zu broken (wall %.1f s)\n",
                bondModulus * 1e-9, bondStrength * 1e-6, contactModulus * 1e-9, it->second.beamModulus * 1e-9,
                it->second.flexuralStrength * 1e-6, it->second.stressAtFirstBreak * 1e-6, it->second.brokenBonds,
                it->second.wallSeconds);
  }
  return it->second;
}

}  // namespace

TEST(BondCalibration, HitsBothTargetsWithinToleranceInFewRuns) {
  const BondCalibration& c = firstCalibration();
  std::printf("calibration: %d runs, %.1f s: E_b = %.4f GPa, sigma_c = %.4f MPa -> E_beam = %.4f GPa, sigma_f = %.4f MPa\n",
              c.bendingRuns, c.wallSeconds, c.bondYoungsModulus * 1e-9, c.bondStrength * 1e-6, c.beamModulus * 1e-9,
              c.flexuralStrength * 1e-6);
  ASSERT_TRUE(c.converged);
  EXPECT_FALSE(c.fromCache);
  EXPECT_NEAR(c.beamModulus / 3.4e9, 1.0, 0.01);
  EXPECT_NEAR(c.flexuralStrength / 0.75e6, 1.0, 0.02);
  EXPECT_EQ(c.bondShearStrength, c.bondStrength);  // tau_c / sigma_c = 1
  EXPECT_LE(c.bendingRuns, 4);
  EXPECT_EQ(std::size_t(c.bendingRuns), c.runs.size());
  // the returned values are those of the last run, made with exactly the returned parameters
  ASSERT_FALSE(c.runs.empty());
  EXPECT_EQ(c.runs.back().bondModulus, c.bondYoungsModulus);
  EXPECT_EQ(c.runs.back().bondStrength, c.bondStrength);
  EXPECT_EQ(c.runs.back().beamModulus, c.beamModulus);
  EXPECT_EQ(c.runs.back().flexuralStrength, c.flexuralStrength);
  EXPECT_TRUE(fs::exists(c.cacheFile)) << c.cacheFile;
}

TEST(BondCalibration, SecondCallIsServedFromTheCache) {
  const BondCalibration& first = firstCalibration();
  ASSERT_TRUE(first.converged);
  const BondCalibration second = calibrateBonds(request(), &std::cout);
  EXPECT_TRUE(second.fromCache);
  EXPECT_EQ(second.bendingRuns, 0);
  EXPECT_TRUE(second.runs.empty());
  EXPECT_EQ(second.calibrationRuns, first.bendingRuns);
  EXPECT_TRUE(second.converged);
  // bit for bit
  EXPECT_EQ(second.bondYoungsModulus, first.bondYoungsModulus);
  EXPECT_EQ(second.bondStrength, first.bondStrength);
  EXPECT_EQ(second.bondShearStrength, first.bondShearStrength);
  EXPECT_EQ(second.beamModulus, first.beamModulus);
  EXPECT_EQ(second.flexuralStrength, first.flexuralStrength);
  EXPECT_EQ(second.cacheFile, first.cacheFile);
  // another beam or target is another key (and another file)
  BondCalibrationRequest other = request();
  other.beam.width = 3.4;
  EXPECT_NE(calibrationKeyFields(other), calibrationKeyFields(request()));
  other = request();
  other.flexuralStrength = 0.5e6;
  EXPECT_NE(calibrationKeyFields(other), calibrationKeyFields(request()));

  // the CLI builds the same request: served from the cache, written to --out with the workflow's keys
  const fs::path ini = cacheDir() / "out" / "calibration.ini";
  const auto r = icebond::testing::runCli(
      "calibrate --flexural-strength 0.75e6 --elastic-modulus 3.4e9 --thickness 2 --support-span 12 --loading-span 4 "
      "--pin-speed 0.02 --threads 1 --cache " + cacheDir().string() + " --out " + ini.string());
  ASSERT_EQ(r.code, 0) << r.output;
  auto m = readKeyValues(ini);
  for (const char* key : {"bond_youngs_modulus_Pa", "bond_strength_Pa", "bond_shear_strength_Pa", "beam_modulus_Pa",
                          "flexural_strength_Pa", "bending_runs", "from_cache", "thickness_m", "layers", "diameter_m",
                          "target_elastic_modulus_Pa", "target_flexural_strength_Pa", "width_m", "support_span_m"})
    EXPECT_TRUE(m.count(key)) << "calibration INI lacks " << key << "\n" << r.output;
  EXPECT_EQ(m["from_cache"], "true");
  EXPECT_EQ(m["bending_runs"], "0");
  EXPECT_EQ(m["layers"], "3");
  EXPECT_EQ(std::stod(m["bond_youngs_modulus_Pa"]), first.bondYoungsModulus);
  EXPECT_EQ(std::stod(m["bond_strength_Pa"]), first.bondStrength);
  EXPECT_EQ(std::stod(m["target_flexural_strength_Pa"]), 0.75e6);
}

// Doubling every stiffness of the lattice (bond modulus, and the particles' Hertz modulus at the pins)
// doubles E_beam (measured 1.987 on this beam, 2.013 on the default one). With the contact modulus held
// at 4 GPa the supports' and pins' contacts keep a small share of the compliance and E_beam grows by a
// little less (1.955 here, 1.982 on the default beam; docs/calibration.md): the calibration iterates
// on that. Not exact because Hertz contacts are not linear (indentation ~ (F/Y)^(2/3)) and the test is
// not perfectly quasi-static (E_beam moves by up to 3 % with pin speed and ramp on this short beam).
TEST(BondCalibration, BeamModulusIsProportionalToBondModulus) {
  const FourPointBendingResult& a = bent(4e9, 0.32e6, 4e9);
  const FourPointBendingResult& b = bent(8e9, 0.32e6, 8e9);
  const FourPointBendingResult& c = bent(8e9, 0.32e6, 4e9);
  ASSERT_TRUE(a.failed);
  ASSERT_TRUE(b.failed);
  ASSERT_TRUE(c.failed);
  std::printf("E_beam(8 GPa) / E_beam(4 GPa) = %.5f (contacts 8 GPa), %.5f (contacts 4 GPa); first-break stress ratio "
              "%.5f, sigma_f ratio %.5f\n",
              b.beamModulus / a.beamModulus, c.beamModulus / a.beamModulus, b.stressAtFirstBreak / a.stressAtFirstBreak,
              b.flexuralStrength / a.flexuralStrength);
  EXPECT_NEAR(b.beamModulus / a.beamModulus, 2.0, 0.02);
  // contacts held: a small positive share of the compliance (< 5 %)
  EXPECT_GT(c.beamModulus / a.beamModulus, 1.9);
  EXPECT_LT(c.beamModulus, b.beamModulus);
}

TEST(BondCalibration, FlexuralStrengthIsProportionalToBondStrength) {
  const FourPointBendingResult& a = bent(4e9, 0.32e6);
  const FourPointBendingResult& b = bent(4e9, 0.64e6);
  ASSERT_TRUE(a.failed);
  ASSERT_TRUE(b.failed);
  std::printf("sigma_f(0.64 MPa) / sigma_f(0.32 MPa) = %.5f; E_beam ratio = %.5f\n",
              b.flexuralStrength / a.flexuralStrength, b.beamModulus / a.beamModulus);
  EXPECT_NEAR(b.flexuralStrength / a.flexuralStrength, 2.0, 0.02);
}

TEST(BondCalibration, BadInputNamesTheParameterAndRange) {
  BondCalibrationRequest q = request();
  q.elasticModulus = -1.0;
  try {
    calibrateBonds(q);
    ADD_FAILURE() << "no error for a negative modulus";
  } catch (const icebond::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("elastic-modulus"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
  }
  const auto r = icebond::testing::runCli("calibrate --flexural-strength 0.75e6 --elastic-modulus 3.4e9 --width 1.0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("'width' = 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("allowed [2.29"), std::string::npos) << r.output;
  const auto m = icebond::testing::runCli("calibrate --flexural-strength 0.75e6");
  EXPECT_EQ(m.code, 2);
  EXPECT_NE(m.output.find("--elastic-modulus"), std::string::npos) << m.output;
  const auto t = icebond::testing::runCli("calibrate --flexural-strength 0.75e6 --elastic-modulus 3.4e9 --strength-tolerance 0.9");
  EXPECT_EQ(t.code, 2);
  EXPECT_NE(t.output.find("strength-tolerance"), std::string::npos) << t.output;
}

// A target the calibration cannot reach says why on stderr, exits 1 and prints no result of zeros: a
// flexural strength of 50 MPa (67 x the base ice's) on a beam that does not break within its pin travel
// in the one run allowed; and a reachable target stopped after one run reports its closest run (nonzero)
// with how far it is from the target.
TEST(BondCalibration, UnreachableTargetSaysWhyAndPrintsNoZeros) {
  const fs::path dir = cacheDir() / "unreachable";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string base = std::string(ICEBOND_CLI_PATH) + " calibrate --elastic-modulus 4e9 --pin-speed 0.05 "
                           "--threads 1 --max-runs 1 --cache " + (dir / "cache").string();
  // (the line prefixed "icebond calibrate:" is the one on stderr; the log on stdout has its own)
  auto r = icebond::testing::runCliShell(base + " --flexural-strength 50e6 --out " + (dir / "c.ini").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("icebond calibrate: NOT converged: the beam did not break"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("bond_youngs_modulus_Pa=0"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("bond_youngs_modulus_Pa="), std::string::npos) << "no result line without a result";
  EXPECT_FALSE(fs::exists(dir / "c.ini")) << "no calibration file of zeros";
  r = icebond::testing::runCliShell(base + " --flexural-strength 0.3e6");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("icebond calibrate: NOT converged: the closest of 1 bending runs gave E_beam"),
            std::string::npos) << r.output;
  const auto at = r.output.find("flexural_strength_Pa=");
  ASSERT_NE(at, std::string::npos) << r.output;
  EXPECT_GT(std::stod(r.output.substr(at + 21)), 0.0);
}
