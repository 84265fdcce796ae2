// `icebond calibrate`: macro -> micro calibration of the bonds on the numerical four-point beam
// (calibration/bond_calibration.h): given the sheet's elastic modulus and flexural strength, finds the bond
// modulus and sigma_c (tau_c at a stated ratio), caches them, and writes them as a small INI file.
// `--paper-table` reproduces the seed paper's table side by side with IceBond's numbers, σc-only as
// the paper did it and macro-calibrated (docs/calibration.md).
#include <boost/program_options.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#ifdef ICEBOND_HAVE_OPENMP
#include <omp.h>
#endif

#include "ice/ice_sheet.h"
#include "calibration/bond_calibration.h"
#include "calibration/four_point_bending.h"
#include "runtime/scene_common.h"
#include "runtime/scene_registry.h"

namespace icebond::scenes {
namespace {

namespace po = boost::program_options;

struct StrengthRun {
  double bondStrength = 0.0;      // sigma_c [Pa]
  double flexuralStrength = 0.0;  // [Pa]
  double beamModulus = 0.0;       // [Pa]
  bool failed = false;
  double wall = 0.0;              // [s]
};

// sigma_c only, at the beam's bond modulus: the paper's procedure
struct StrengthCalibration {
  double bondStrength = 0.0;  // sigma_c giving the target [Pa]
  double flexuralStrength = 0.0;
  double beamModulus = 0.0;
  bool converged = false;
  std::vector<StrengthRun> runs;
};

StrengthRun bend(FourPointBendingSetup s, double sigmaC, std::ostream& log) {
  s.bond.tensileStrength = sigmaC;
  s.bond.shearStrength = sigmaC;
  const FourPointBendingResult r = runFourPointBending(s);
  StrengthRun run{sigmaC, r.flexuralStrength, r.beamModulus, r.failed, r.wallSeconds};
  log << "  sigma_c = " << std::setw(8) << std::setprecision(4) << sigmaC * 1e-6 << " MPa -> sigma_f = " << std::setw(8)
      << r.flexuralStrength * 1e-6 << " MPa, E = " << std::setw(6) << r.beamModulus * 1e-9 << " GPa"
      << (r.failed ? "" : " (no failure within max-travel)") << "  [" << std::setprecision(3) << r.wallSeconds
      << " s]\n";
  log.flush();
  return run;
}

// sigma_f is proportional to sigma_c (tests/calibration/test_bond_calibration.cpp): the second run scales the
// first; bracketed regula falsi on log(sigma_f / target) (Illinois) if that is not enough.
StrengthCalibration calibrateStrength(const FourPointBendingSetup& s, double target, double guessRatio, double tolerance,
                                      int maxRuns, std::ostream& log) {
  StrengthCalibration c;
  auto run = [&](double sigmaC) {
    c.runs.push_back(bend(s, sigmaC, log));
    return c.runs.back();
  };
  auto error = [&](const StrengthRun& r) { return std::log(r.flexuralStrength / target); };
  StrengthRun a = run(target / guessRatio);
  if (!a.failed || a.flexuralStrength <= 0) return c;
  double ea = error(a);
  auto accept = [&](const StrengthRun& r) {
    c.bondStrength = r.bondStrength;
    c.flexuralStrength = r.flexuralStrength;
    c.beamModulus = r.beamModulus;
    c.converged = std::abs(r.flexuralStrength / target - 1.0) <= tolerance;
  };
  accept(a);
  if (c.converged) return c;
  StrengthRun b = run(a.bondStrength * target / a.flexuralStrength);
  double eb = error(b);
  if (std::abs(eb) < std::abs(ea)) accept(b);
  if (c.converged) return c;
  int side = 0;
  while (int(c.runs.size()) < maxRuns) {
    const double la = std::log(a.bondStrength), lb = std::log(b.bondStrength);
    double next;
    if (ea * eb < 0) {
      next = std::exp(lb - eb * (lb - la) / (eb - ea));
    } else {
      double l = (eb != ea) ? lb - eb * (lb - la) / (eb - ea) : lb - eb;
      l = std::min(std::max(l, lb - std::log(2.0)), lb + std::log(2.0));
      next = std::exp(l);
    }
    StrengthRun r = run(next);
    if (!r.failed || r.flexuralStrength <= 0) break;
    const double er = error(r);
    if (std::abs(er) < std::abs(std::log(c.flexuralStrength / target))) accept(r);
    if (c.converged) break;
    if (ea * eb < 0) {
      if (er * eb < 0) {
        a = b;
        ea = eb;
        side = 0;
      } else {
        if (side == 1) ea *= 0.5;
        side = 1;
      }
      b = r;
      eb = er;
    } else {
      a = b;
      ea = eb;
      b = r;
      eb = er;
    }
  }
  return c;
}

FourPointBendingSetup setupFrom(const po::variables_map& vm) {
  FourPointBendingSetup s;
  s.thickness = vm["thickness"].as<double>();
  s.layers = vm["layers"].as<int>();
  s.width = vm["width"].as<double>();
  s.supportSpan = vm["support-span"].as<double>();
  s.loadingSpan = vm["loading-span"].as<double>();
  s.pinSpeed = vm["pin-speed"].as<double>();
  s.snapSpans = vm.count("exact-spans") == 0;
  s.bond.dampingRatio = vm["bond-damping"].as<double>();
  s.bond.poissonRatio = s.ice.poissonRatio;
  const std::string measure = vm["bond-normal-stress"].as<std::string>();
  if (measure != "absolute" && measure != "tension-only")
    throw ParameterError("parameter 'bond-normal-stress' = '" + measure + "' is not one of: tension-only, absolute");
  s.normalStress = measure == "absolute" ? ice::NormalStressMeasure::Absolute : ice::NormalStressMeasure::TensionOnly;
  s.validate();
  return s;
}

void describe(const FourPointBendingSetup& s, std::ostream& out) {
  const FourPointBendingGeometry g = fourPointBendingGeometry(s);
  out << "beam: h = " << g.thickness << " m, " << s.layers << " layers (D = " << std::setprecision(4) << g.diameter
      << " m), b = " << g.width << " m, L = " << g.supportSpan << " m (L/h = " << g.supportSpan / g.thickness
      << "), Li = " << g.loadingSpan << " m, pin speed " << s.pinSpeed << " m/s, bond damping " << s.bond.dampingRatio
      << ", criterion " << (s.normalStress == ice::NormalStressMeasure::Absolute ? "|Fn|/A (seed Eq. 7)" : "tension-only")
      << "\n";
}

struct MacroRow {
  double thickness, flexuralStrength;
  BondCalibration calibration;
  FourPointBendingResult verification;
};

int paperTable(FourPointBendingSetup base, double tolerance, int maxRuns, const std::filesystem::path& csvFile,
               bool spansScaleWithThickness, const BondCalibrationRequest& macroBase) {
  std::ostream& log = std::cout;
  std::ofstream csv;
  if (!csvFile.empty()) {
    if (csvFile.has_parent_path()) std::filesystem::create_directories(csvFile.parent_path());
    csv.open(csvFile);
    csv << "table,thickness_m,bond_youngs_modulus_Pa,bond_strength_Pa,flexural_strength_Pa,beam_modulus_Pa,"
           "paper_bond_strength_Pa,paper_flexural_strength_Pa,paper_beam_modulus_Pa,bending_runs\n"
        << std::setprecision(8);
  }
  log << "Jang & Kim (2021) section 3.1 against IceBond (four-point bending, bond E = " << base.bond.youngsModulus * 1e-9
      << " GPa)\n";
  base.thickness = 2.0;
  describe(base, log);
  // table 1: sigma_f and E for the paper's three sigma_c at h = 2 m
  const double sigmaC[3] = {0.32e6, 0.49e6, 0.67e6};
  const double paperF[3] = {0.5e6, 0.75e6, 1.0e6};
  std::vector<StrengthRun> t1;
  log << "\n[1] sigma_f and E for the paper's sigma_c (h = 2 m):\n";
  for (int k = 0; k < 3; ++k) t1.push_back(bend(base, sigmaC[k], log));
  // table 2: sigma_c for sigma_f = 0.75 MPa at h = 2, 2.5, 3 m (bond E fixed, as in the paper)
  const double hs[3] = {2.0, 2.5, 3.0};
  const double paperC[3] = {0.49e6, 0.45e6, 0.43e6};
  double ratio = t1[1].flexuralStrength > 0 ? t1[1].flexuralStrength / t1[1].bondStrength : 1.5;
  std::vector<StrengthCalibration> t2;
  const double L2 = base.supportSpan > 0 ? base.supportSpan : 16.0, Li2 = base.loadingSpan > 0 ? base.loadingSpan : L2 / 3.0;
  auto atThickness = [&](double h) {
    FourPointBendingSetup s = base;
    s.thickness = h;
    if (!spansScaleWithThickness) {
      s.supportSpan = L2;
      s.loadingSpan = Li2;
    }
    return s;
  };
  for (int k = 0; k < 3; ++k) {
    const FourPointBendingSetup s = atThickness(hs[k]);
    log << "\n[2] sigma_c for sigma_f = 0.75 MPa at h = " << hs[k] << " m:\n";
    describe(s, log);
    t2.push_back(calibrateStrength(s, 0.75e6, ratio, tolerance, maxRuns, log));
    if (t2.back().bondStrength > 0) ratio = t2.back().flexuralStrength / t2.back().bondStrength;
  }
  // table 3: macro-calibrated: E_sheet = 3.4 GPa and the paper's sigma_f; bond modulus and sigma_c found,
  // then a verification run with them
  const double macroH[5] = {2.0, 2.0, 2.0, 2.5, 3.0};
  const double macroF[5] = {0.5e6, 0.75e6, 1.0e6, 0.75e6, 0.75e6};
  std::vector<MacroRow> t3;
  double modulusRatio = macroBase.modulusRatioGuess, strengthRatio = macroBase.strengthRatioGuess;
  for (int k = 0; k < 5; ++k) {
    BondCalibrationRequest q = macroBase;
    q.beam = atThickness(macroH[k]);
    q.beam.ice.youngsModulus = q.elasticModulus;
    q.flexuralStrength = macroF[k];
    q.modulusRatioGuess = modulusRatio;
    q.strengthRatioGuess = strengthRatio;
    log << "\n[3] bond modulus and sigma_c for E = " << q.elasticModulus * 1e-9 << " GPa, sigma_f = " << macroF[k] * 1e-6
        << " MPa at h = " << macroH[k] << " m:\n";
    describe(q.beam, log);
    MacroRow row{macroH[k], macroF[k], calibrateBonds(q, &log), {}};
    FourPointBendingSetup v = q.beam;
    v.bond = calibratedBondType(row.calibration, q);
    row.verification = runFourPointBending(v);
    log << "  verification run: E_beam = " << row.verification.beamModulus * 1e-9 << " GPa, sigma_f = "
        << row.verification.flexuralStrength * 1e-6 << " MPa [" << row.verification.wallSeconds << " s]\n";
    if (row.calibration.converged) {
      modulusRatio = row.calibration.beamModulus / row.calibration.bondYoungsModulus;
      strengthRatio = row.calibration.flexuralStrength / row.calibration.bondStrength;
    }
    t3.push_back(std::move(row));
  }

  log << "\n=== [1] h = 2 m: flexural strength and beam modulus for the paper's sigma_c (bond E = "
      << base.bond.youngsModulus * 1e-9 << " GPa) ===\n"
      << "  sigma_c [MPa] | sigma_f IceBond [MPa] | sigma_f paper [MPa] | ratio | E IceBond [GPa] | E paper [GPa]\n";
  for (int k = 0; k < 3; ++k) {
    log << std::fixed << std::setprecision(3) << "  " << std::setw(13) << sigmaC[k] * 1e-6 << " | " << std::setw(21)
        << t1[k].flexuralStrength * 1e-6 << " | " << std::setw(19) << paperF[k] * 1e-6 << " | " << std::setw(5)
        << t1[k].flexuralStrength / paperF[k] << " | " << std::setw(15) << t1[k].beamModulus * 1e-9 << " | " << 3.4
        << "\n";
    if (csv) csv << "1,2," << base.bond.youngsModulus << "," << sigmaC[k] << "," << t1[k].flexuralStrength << ","
                 << t1[k].beamModulus << "," << sigmaC[k] << "," << paperF[k] << ",3.4e9,1\n";
  }
  log << "=== [2] sigma_f = 0.75 MPa: critical bond stress by thickness, bond E fixed ("
      << (spansScaleWithThickness ? "spans scale with h: L = 8 h, Li = L/3" : "fixed spans") << ") ===\n"
      << "  h [m] | D [m]  | sigma_c IceBond [MPa] | sigma_c paper [MPa] | ratio | reached sigma_f [MPa] | runs\n";
  for (int k = 0; k < 3; ++k) {
    log << "  " << std::setw(5) << hs[k] << " | " << std::setw(6) << ice::sheetParticleDiameter(hs[k], base.layers)
        << " | " << std::setw(21) << t2[k].bondStrength * 1e-6 << " | " << std::setw(19) << paperC[k] * 1e-6 << " | "
        << std::setw(5) << t2[k].bondStrength / paperC[k] << " | " << std::setw(21) << t2[k].flexuralStrength * 1e-6
        << " | " << t2[k].runs.size() << (t2[k].converged ? "" : " (not converged)") << "\n";
    if (csv) csv << "2," << hs[k] << "," << base.bond.youngsModulus << "," << t2[k].bondStrength << ","
                 << t2[k].flexuralStrength << "," << t2[k].beamModulus << "," << paperC[k] << ",0.75e6,3.4e9,"
                 << t2[k].runs.size() << "\n";
  }
  log << "=== [3] macro-calibrated: E = " << macroBase.elasticModulus * 1e-9
      << " GPa and the paper's sigma_f (tolerances " << macroBase.modulusTolerance * 100 << " % / "
      << macroBase.strengthTolerance * 100 << " %) ===\n"
      << "  h [m] | target sigma_f [MPa] | bond E [GPa] | sigma_c [MPa] | sigma_c paper [MPa] | runs | verification: "
         "E_beam [GPa] | sigma_f [MPa]\n";
  for (const MacroRow& r : t3) {
    const double paper = r.thickness == 2.0 ? (r.flexuralStrength == 0.5e6 ? 0.32e6 : r.flexuralStrength == 1e6 ? 0.67e6 : 0.49e6)
                                            : (r.thickness == 2.5 ? 0.45e6 : 0.43e6);
    log << "  " << std::setw(5) << r.thickness << " | " << std::setw(20) << r.flexuralStrength * 1e-6 << " | "
        << std::setw(12) << r.calibration.bondYoungsModulus * 1e-9 << " | " << std::setw(13)
        << r.calibration.bondStrength * 1e-6 << " | " << std::setw(19) << paper * 1e-6 << " | " << std::setw(4)
        << r.calibration.bendingRuns << (r.calibration.fromCache ? " (cache)" : "")
        << (r.calibration.converged ? "" : " (not converged)") << " | " << std::setw(26)
        << r.verification.beamModulus * 1e-9 << " | " << r.verification.flexuralStrength * 1e-6 << "\n";
    if (csv) csv << "3," << r.thickness << "," << r.calibration.bondYoungsModulus << "," << r.calibration.bondStrength
                 << "," << r.verification.flexuralStrength << "," << r.verification.beamModulus << "," << paper << ","
                 << r.flexuralStrength << ",3.4e9," << r.calibration.bendingRuns << "\n";
  }
  log << std::defaultfloat;
  return 0;
}

int calibrateCommand(const std::vector<std::string>& args) {
  po::options_description opts("calibrate options");
  BondCalibrationRequest q;
  double tolerance = 0.01;
  int maxRuns = 8, threads = 0;
  std::string out, cache;
  opts.add_options()("help,h", "help")("flexural-strength", po::value(&q.flexuralStrength), "target sigma_f [Pa]")(
      "elastic-modulus", po::value(&q.elasticModulus), "target beam modulus E [Pa] (also the particles' contact modulus)")(
      "paper-table", "reproduce the seed paper's calibration table, sigma_c-only and macro-calibrated")(
      "thickness", po::value<double>()->default_value(2.0), "ice thickness h [m]")(
      "layers", po::value<int>()->default_value(3), "layers w")(
      "width", po::value<double>()->default_value(0.0), "beam width b [m] (0: D (1 + 3 sqrt(3)/2), 2.733 m at h = 2 m)")(
      "support-span", po::value<double>()->default_value(0.0), "L [m] (0: 8 h)")(
      "loading-span", po::value<double>()->default_value(0.0), "Li [m] (0: L/3)")(
      "exact-spans", "keep L and Li as given (default: rounded to whole particle diameters)")(
      "pin-speed", po::value<double>()->default_value(kCalibrationPinSpeed), "[m/s] (paper: 0.001; sigma_f converged: docs/calibration.md)")(
      "bond-damping", po::value<double>()->default_value(0.1), "bond damping ratio")(
      "bond-normal-stress", po::value<std::string>()->default_value("tension-only"), "tension-only | absolute")(
      "shear-strength-ratio", po::value(&q.shearToTensileStrength)->default_value(1.0), "tau_c / sigma_c")(
      "modulus-tolerance", po::value(&q.modulusTolerance)->default_value(0.01), "relative tolerance on E")(
      "strength-tolerance", po::value(&q.strengthTolerance)->default_value(0.02), "relative tolerance on sigma_f")(
      "max-runs", po::value(&maxRuns)->default_value(8), "bending runs at most")(
      "threads", po::value(&threads)->default_value(0), "OpenMP threads (0: default)")(
      "cache", po::value(&cache), "cache folder (default: $ICEBOND_CALIBRATION_CACHE, $XDG_CACHE_HOME/icebond/calibration "
                                  "or ~/.cache/icebond/calibration)")("no-cache", "neither read nor write the cache")(
      "fixed-spans", "paper table: keep L, Li of the h = 2 m beam for every thickness")(
      "tolerance", po::value(&tolerance)->default_value(0.01), "paper table [2]: relative tolerance on sigma_f")(
      "out", po::value(&out), "INI file of the result (--paper-table: CSV file of the table)");
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(opts).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << "icebond calibrate --flexural-strength PA --elastic-modulus PA [--thickness H] [--layers W] [--threads T]\n"
                 "                  [--cache DIR] [--out FILE] ...\n"
                 "icebond calibrate --paper-table [--out FILE.csv]\n\n"
              << opts;
    return 0;
  }
  if (threads < 0) throw ParameterError("parameter 'threads' = " + std::to_string(threads) + " must be >= 0");
  setThreadCount(threads);
  q.maxRuns = maxRuns;
  q.useCache = vm.count("no-cache") == 0;
  q.cacheDir = cache;
  FourPointBendingSetup s = setupFrom(vm);
  if (vm.count("paper-table")) {
    requireRange("tolerance", tolerance, 1e-4, true, 0.5, true);
    requireRange("max-runs", maxRuns, 2, true, 100, true);
    if (!vm.count("elastic-modulus")) q.elasticModulus = 3.4e9;  // the paper's beam modulus
    q.flexuralStrength = 0.75e6;
    q.beam = s;
    q.validate();
    return paperTable(s, tolerance, maxRuns, out, vm.count("fixed-spans") == 0, q);
  }
  if (!vm.count("flexural-strength"))
    throw ParameterError("calibrate: give --flexural-strength PA and --elastic-modulus PA (or --paper-table)");
  if (!vm.count("elastic-modulus"))
    throw ParameterError("calibrate: give --elastic-modulus PA, the sheet's elastic modulus (e.g. 3.4e9 or 4e9)");
  s.ice.youngsModulus = q.elasticModulus;  // the sheet's modulus is also the particles' Hertz contact modulus
  q.beam = s;
  q.validate();
  describe(s, std::cout);
  const BondCalibration c = calibrateBonds(q, &std::cout);
  if (!c.converged) {
    // why, on stderr; and no result lines (no zeros) when no run gave one
    std::cerr << "icebond calibrate: NOT converged: " << c.failureReason << "\n";
    if (!c.hasResult) {
      std::cout << "converged=false\nbending_runs=" << c.bendingRuns << "\n";
      if (!out.empty()) std::cout << "nothing written to " << out << " (no result)\n";
      return 1;
    }
  }
  if (!out.empty()) writeCalibrationIni(c, q, out);
  std::cout << std::setprecision(10) << "bond_youngs_modulus_Pa=" << c.bondYoungsModulus
            << "\nbond_strength_Pa=" << c.bondStrength << "\nbond_shear_strength_Pa=" << c.bondShearStrength
            << "\nbeam_modulus_Pa=" << c.beamModulus << "\nflexural_strength_Pa=" << c.flexuralStrength
            << "\nbending_runs=" << c.bendingRuns << "\nfrom_cache=" << (c.fromCache ? "true" : "false")
            << "\nconverged=" << (c.converged ? "true" : "false") << "\n";
  if (!c.cacheFile.empty()) std::cout << "cache_file=" << c.cacheFile.string() << "\n";
  if (!out.empty()) std::cout << "wrote " << out << "\n";
  return c.converged ? 0 : 1;
}

const SceneRegistrar kCalibrate(CommandDefinition{
    "calibrate",
    "find bond modulus and sigma_c for a sheet's E and sigma_f (four-point bending); --paper-table for the seed paper's table",
    calibrateCommand});

}  // namespace
}  // namespace icebond::scenes
