// Scene four-point-bending (calibration/four_point_bending.h): the peak flexural stress of Eq. 9 does
// not depend on the pin speed (0.02 vs 0.01 m/s) nor on the bond damping in the range used (0.1 vs
// 0.3), each within 3 %; the stress at the first break is the step value, independent of the output
// interval; the CLI run writes summary.ini (with the specimen's dimensions), timeseries.csv with
// broken_bonds and broken_bonds.csv; bad input is a clear error. A short beam keeps the test quick:
// the paper's section (b x h = 2.733 x 2.0 m, rows 4/3/4), L = 12 m -> 16 D = 12.15 m (L/h = 6.08),
// Li = 4 m -> 5 D = 3.80 m, sigma_c = 0.32 MPa.
#include <gtest/gtest.h>

#include "tests/test_support.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#ifdef ICEBOND_HAVE_OPENMP
#include <omp.h>
#endif

#include "common/validation.h"
#include "calibration/four_point_bending.h"
#include "runtime/output.h"

namespace fs = std::filesystem;
using namespace icebond::scenes;

namespace {

struct OneThread {  // a 228-particle beam: one thread is fastest (and fair on a shared machine)
#ifdef ICEBOND_HAVE_OPENMP
  int previous = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(previous); }
#endif
};

FourPointBendingSetup shortBeam() {
  FourPointBendingSetup s;
  s.thickness = 2.0;
  s.supportSpan = 12.0;
  s.loadingSpan = 4.0;
  s.pinSpeed = 0.02;
  s.bond.tensileStrength = s.bond.shearStrength = 0.32e6;
  s.bond.dampingRatio = 0.1;
  return s;
}

using icebond::testing::CliResult;
CliResult cli(const std::string& args) { return icebond::testing::runCli(args); }

}  // namespace

TEST(FourPointBending, PeakStressDoesNotDependOnPinSpeedOrBondDamping) {
  const OneThread oneThread;
  FourPointBendingSetup s = shortBeam();
  const FourPointBendingResult fast = runFourPointBending(s);
  s.pinSpeed = 0.01;
  const FourPointBendingResult slow = runFourPointBending(s);
  s = shortBeam();
  s.bond.dampingRatio = 0.3;
  const FourPointBendingResult damped = runFourPointBending(s);
  std::printf("four-point bending (L = 12 m, Li = 4 m, b x h = %.3f x %.1f m, %zu particles, %zu bonds, dt = %.3g s):\n"
              "  v = 0.02 m/s, zeta 0.1: sigma_f = %.4f MPa, E = %.3f GPa, %zu broken (wall %.1f s)\n"
              "  v = 0.01 m/s, zeta 0.1: sigma_f = %.4f MPa, E = %.3f GPa, %zu broken (wall %.1f s)\n"
              "  v = 0.02 m/s, zeta 0.3: sigma_f = %.4f MPa, E = %.3f GPa, %zu broken (wall %.1f s)\n",
              fast.width, fast.thickness, fast.particles, fast.bonds, fast.timeStep, fast.flexuralStrength * 1e-6,
              fast.beamModulus * 1e-9, fast.brokenBonds, fast.wallSeconds, slow.flexuralStrength * 1e-6,
              slow.beamModulus * 1e-9, slow.brokenBonds, slow.wallSeconds, damped.flexuralStrength * 1e-6,
              damped.beamModulus * 1e-9, damped.brokenBonds, damped.wallSeconds);
  ASSERT_TRUE(fast.failed);
  ASSERT_TRUE(slow.failed);
  ASSERT_TRUE(damped.failed);
  EXPECT_NEAR(slow.flexuralStrength / fast.flexuralStrength, 1.0, 0.03);
  EXPECT_NEAR(damped.flexuralStrength / fast.flexuralStrength, 1.0, 0.03);
  // the beam modulus of Eq. 10 likewise
  EXPECT_NEAR(slow.beamModulus / fast.beamModulus, 1.0, 0.03);
  EXPECT_NEAR(damped.beamModulus / fast.beamModulus, 1.0, 0.03);
  // the first bond breaks before the peak, in tension, on the tensile (top) side
  EXPECT_GT(fast.firstBreakTime, 0.0);
  EXPECT_LE(fast.firstBreakTime, fast.peakTime + 1e-12);
  EXPECT_GT(fast.tensionBreaks, 0u);
  // Eq. 9 by hand from one sample
  const FourPointBendingSample& p = fast.samples[fast.samples.size() / 4];
  EXPECT_NEAR(p.stress, 3.0 * p.pinForce * (fast.supportSpan - fast.loadingSpan) / (2.0 * fast.width * 4.0),
              1e-9 * std::abs(p.stress) + 1e-9);
  // the spans in whole diameters: 12 m -> 16 D, 4 m -> 5 D
  EXPECT_NEAR(fast.supportSpan, 16.0 * fast.diameter, 1e-12);
  EXPECT_NEAR(fast.loadingSpan, 5.0 * fast.diameter, 1e-12);
}

// summary.ini's stress at the first break is that of the step in which the bond broke: it does not
// depend on the output interval (the interval mean of the sample holding the break does).
TEST(FourPointBending, StressAtFirstBreakIsTheStepValue) {
  const OneThread oneThread;
  FourPointBendingSetup s = shortBeam();
  s.maxTravel = 3e-3;  // [m] just past the first break of this beam (at ~2.7 mm pin travel)
  s.stopAfterFailure = false;
  const FourPointBendingResult a = runFourPointBending(s);
  s.sampleInterval = 7e-3;  // [s] 3.5 times the default
  const FourPointBendingResult b = runFourPointBending(s);
  ASSERT_GT(a.firstBreakTime, 0.0);
  EXPECT_EQ(a.firstBreakTime, b.firstBreakTime);
  EXPECT_EQ(a.stressAtFirstBreak, b.stressAtFirstBreak);
  // the sample that holds the break carries the interval mean, which differs
  for (const auto* r : {&a, &b}) {
    const auto it = std::find_if(r->samples.begin(), r->samples.end(), [](const auto& x) { return x.brokenBonds > 0; });
    ASSERT_NE(it, r->samples.end());
    std::printf("first break at t = %.5f s: step stress %.6f MPa, sample mean %.6f MPa (interval %.4f s)\n",
                r->firstBreakTime, r->stressAtFirstBreak * 1e-6, it->stress * 1e-6, (it->time - (it - 1)->time));
    EXPECT_GT(std::abs(it->stress / r->stressAtFirstBreak - 1.0), 1e-4);
  }
  EXPECT_GT(a.stressAtFirstBreak, 0.9 * 0.32e6);  // the first bond breaks near sigma_c (1.03 sigma_c here)
}

TEST(FourPointBending, CliWritesSummaryTimeSeriesAndBrokenBonds) {
  const fs::path out = fs::temp_directory_path() / ("icebond_fpb_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const CliResult r = cli("run four-point-bending --set bond-strength=0.32e6 --set support-span=12 --set loading-span=4 "
                    "--set pin-speed=0.04 --threads 1 -q --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto ini = readKeyValues(out / "summary.ini");
  for (const char* key : {"flexural_strength_Pa", "beam_modulus_Pa", "support_span_m", "loading_span_m", "width_m",
                          "thickness_m", "particles", "bonds", "broken_bonds"})
    EXPECT_TRUE(ini.count(key)) << "summary.ini lacks " << key;
  const double d = std::stod(ini.at("particle_diameter_m"));
  EXPECT_NEAR(std::stod(ini.at("support_span_m")), 16.0 * d, 1e-8);  // 12 m in whole diameters
  EXPECT_NEAR(std::stod(ini.at("width_m")), 2.733, 1e-3);
  // the specimen: L/h, rows per layer after the box cut (the shifted middle layer holds one row less)
  EXPECT_NEAR(std::stod(ini.at("span_to_thickness")), 16.0 * d / 2.0, 1e-8);
  EXPECT_EQ(ini.at("rows_per_layer"), "4/3/4");
  EXPECT_TRUE(ini.count("stress_at_first_break_Pa"));
  EXPECT_LT(std::stod(ini.at("modulus_fit_to_Pa")), std::stod(ini.at("stress_at_first_break_Pa")));
  EXPECT_GT(std::stod(ini.at("flexural_strength_Pa")), 0.32e6);
  EXPECT_GT(std::stod(ini.at("broken_bonds")), 0.0);
  std::ifstream ts(out / "timeseries.csv");
  std::string header;
  std::getline(ts, header);
  EXPECT_EQ(header, "time_s,pin_force_N,deflection_m,flexural_stress_Pa,broken_bonds,pin_travel_m");
  std::ifstream bb(out / "broken_bonds.csv");
  std::getline(bb, header);
  EXPECT_EQ(header, "time_s,particle_i,particle_j,x_m,y_m,z_m,mode,sigma_Pa,tau_Pa");
  std::string row;
  std::size_t rows = 0;
  bool tension = false;
  while (std::getline(bb, row)) {
    ++rows;
    tension = tension || row.find(",tension,") != std::string::npos;
  }
  EXPECT_EQ(double(rows), std::stod(ini.at("broken_bonds")));
  EXPECT_TRUE(tension);
  // shear strength follows sigma_c unless set
  EXPECT_NEAR(std::stod(ini.at("bond_shear_strength_Pa")), 0.32e6, 1e-6);
  fs::remove_all(out);
}

TEST(FourPointBending, BadInputNamesTheParameterAndRange) {
  const CliResult r = cli("run four-point-bending --set bond-strength=-5 --out /tmp/icebond_fpb_bad -q");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("bond-strength"), std::string::npos) << r.output;
  const CliResult c = cli("calibrate --flexural-strength 0.75e6 --layers 1");
  EXPECT_EQ(c.code, 2);
  EXPECT_NE(c.output.find("layers"), std::string::npos) << c.output;
  FourPointBendingSetup s = shortBeam();
  s.supportSpan = 6.0;
  s.loadingSpan = 8.0;
  EXPECT_THROW(runFourPointBending(s), icebond::ParameterError);
  // a width below three rows in every layer
  s = shortBeam();
  s.width = 2.0;
  try {
    runFourPointBending(s);
    ADD_FAILURE() << "no error for width 2.0 m";
  } catch (const icebond::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("'width' = 2"), std::string::npos) << e.what();
  }
}
