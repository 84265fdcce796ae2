// `icebond calibrate`: finds the critical bond stress sigma_c that gives a target flexural strength in
// the numerical four-point bending test (seed paper section 3.1), and `--paper-table` reproduces the
// paper's calibration table side by side with IceBond's numbers (docs/calibration.md).
#include <boost/program_options.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "ice/ice_sheet.h"
#include "scenes/four_point_bending_scene.h"
#include "scenes/scene_registry.h"

namespace icebond::scenes {
namespace {

namespace po = boost::program_options;

struct CalibrationRun {
  double bondStrength = 0.0;      // sigma_c [Pa]
  double flexuralStrength = 0.0;  // [Pa]
  double beamModulus = 0.0;       // [Pa]
  bool failed = false;
  double wall = 0.0;              // [s]
};

struct Calibration {
  double bondStrength = 0.0;  // sigma_c giving the target [Pa]
  double flexuralStrength = 0.0;
  double beamModulus = 0.0;
  bool converged = false;
  std::vector<CalibrationRun> runs;
};

CalibrationRun bend(FourPointBendingSetup s, double sigmaC, std::ostream& log) {
  s.bond.tensileStrength = sigmaC;
  s.bond.shearStrength = sigmaC;
  const FourPointBendingResult r = runFourPointBending(s);
  CalibrationRun run{sigmaC, r.flexuralStrength, r.beamModulus, r.failed, r.wallSeconds};
  log << "  sigma_c = " << std::setw(8) << std::setprecision(4) << sigmaC * 1e-6 << " MPa -> sigma_f = " << std::setw(8)
      << r.flexuralStrength * 1e-6 << " MPa, E = " << std::setw(6) << r.beamModulus * 1e-9 << " GPa"
      << (r.failed ? "" : " (no failure within max-travel)") << "  [" << std::setprecision(3) << r.wallSeconds
      << " s]\n";
  log.flush();
  return run;
}

// sigma_f is close to proportional to sigma_c (a linear lattice up to the first breaks): start from the
// ratio of a guess, then bracket and refine by regula falsi on log(sigma_f / target) (Illinois).
Calibration calibrate(const FourPointBendingSetup& s, double target, double guessRatio, double tolerance, int maxRuns,
                      std::ostream& log) {
  Calibration c;
  auto run = [&](double sigmaC) {
    c.runs.push_back(bend(s, sigmaC, log));
    return c.runs.back();
  };
  auto error = [&](const CalibrationRun& r) { return std::log(r.flexuralStrength / target); };
  CalibrationRun a = run(target / guessRatio);
  if (!a.failed || a.flexuralStrength <= 0) return c;
  double ea = error(a);
  auto accept = [&](const CalibrationRun& r) {
    c.bondStrength = r.bondStrength;
    c.flexuralStrength = r.flexuralStrength;
    c.beamModulus = r.beamModulus;
    c.converged = std::abs(r.flexuralStrength / target - 1.0) <= tolerance;
  };
  accept(a);
  if (c.converged) return c;
  // second point from proportionality
  CalibrationRun b = run(a.bondStrength * target / a.flexuralStrength);
  double eb = error(b);
  if (std::abs(eb) < std::abs(ea)) accept(b);
  if (c.converged) return c;
  int side = 0;
  while (int(c.runs.size()) < maxRuns) {
    double next;
    if (ea * eb < 0) {
      // bracketed: regula falsi in log sigma_c
      const double la = std::log(a.bondStrength), lb = std::log(b.bondStrength);
      next = std::exp(lb - eb * (lb - la) / (eb - ea));
    } else {
      // not bracketed: secant in log space from the better point, limited to a factor 2 step
      const double la = std::log(a.bondStrength), lb = std::log(b.bondStrength);
      double l = (eb != ea) ? lb - eb * (lb - la) / (eb - ea) : lb - eb;
      l = std::min(std::max(l, lb - std::log(2.0)), lb + std::log(2.0));
      next = std::exp(l);
    }
    CalibrationRun r = run(next);
    if (!r.failed || r.flexuralStrength <= 0) break;
    const double er = error(r);
    if (std::abs(er) < std::abs(error(CalibrationRun{c.bondStrength, c.flexuralStrength, 0, true, 0}))) accept(r);
    if (c.converged) break;
    if (ea * eb < 0) {
      // keep the bracket; Illinois: halve the stale end's error when the same side is kept twice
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
  s.rows = vm["rows"].as<int>();
  s.supportSpan = vm["support-span"].as<double>();
  s.loadingSpan = vm["loading-span"].as<double>();
  s.pinSpeed = vm["pin-speed"].as<double>();
  s.bond.dampingRatio = vm["bond-damping"].as<double>();
  s.normalStress = vm["bond-normal-stress"].as<std::string>() == "absolute" ? ice::NormalStressMeasure::Absolute
                                                                             : ice::NormalStressMeasure::TensionOnly;
  if (vm["bond-normal-stress"].as<std::string>() != "absolute" && vm["bond-normal-stress"].as<std::string>() != "tension-only")
    throw ParameterError("parameter 'bond-normal-stress' = '" + vm["bond-normal-stress"].as<std::string>() +
                         "' is not one of: tension-only, absolute");
  s.validate();
  return s;
}

void describe(const FourPointBendingSetup& s, std::ostream& out) {
  const double d = ice::sheetParticleDiameter(s.thickness, s.layers);
  const double L = s.supportSpan > 0 ? s.supportSpan : 8.0 * s.thickness;
  const double li = s.loadingSpan > 0 ? s.loadingSpan : L / 3.0;
  out << "beam: h = " << s.thickness << " m, " << s.layers << " layers (D = " << std::setprecision(4) << d << " m), "
      << s.rows << " rows (b = " << d * (1.0 + (s.rows - 1) * std::sqrt(3.0) / 2.0) << " m), L = " << L
      << " m, Li = " << li << " m, pin speed " << s.pinSpeed << " m/s, bond damping " << s.bond.dampingRatio
      << ", criterion " << (s.normalStress == ice::NormalStressMeasure::Absolute ? "|Fn|/A (seed Eq. 7)" : "tension-only")
      << "\n";
}

int paperTable(FourPointBendingSetup base, double tolerance, int maxRuns, const std::filesystem::path& out,
               bool spansScaleWithThickness) {
  std::ostream& log = std::cout;
  std::ofstream csv;
  if (!out.empty()) {
    std::filesystem::create_directories(out);
    csv.open(out / "paper_table.csv");
    csv << "table,thickness_m,bond_strength_Pa,flexural_strength_Pa,beam_modulus_Pa,paper_bond_strength_Pa,"
           "paper_flexural_strength_Pa,paper_beam_modulus_Pa\n"
        << std::setprecision(8);
  }
  log << "Jang & Kim (2021) section 3.1 against IceBond (four-point bending, E = " << base.ice.youngsModulus * 1e-9
      << " GPa)\n";
  base.thickness = 2.0;
  describe(base, log);
  // table 1: sigma_f and E for the paper's three sigma_c at h = 2 m
  const double sigmaC[3] = {0.32e6, 0.49e6, 0.67e6};
  const double paperF[3] = {0.5e6, 0.75e6, 1.0e6};
  std::vector<CalibrationRun> t1;
  log << "\n[1] sigma_f and E for the paper's sigma_c (h = 2 m):\n";
  for (int k = 0; k < 3; ++k) t1.push_back(bend(base, sigmaC[k], log));
  // table 2: sigma_c for sigma_f = 0.75 MPa at h = 2, 2.5, 3 m
  const double hs[3] = {2.0, 2.5, 3.0};
  const double paperC[3] = {0.49e6, 0.45e6, 0.43e6};
  double ratio = t1[1].flexuralStrength > 0 ? t1[1].flexuralStrength / t1[1].bondStrength : 1.5;
  std::vector<Calibration> t2;
  const double L2 = base.supportSpan > 0 ? base.supportSpan : 16.0, Li2 = base.loadingSpan > 0 ? base.loadingSpan : L2 / 3.0;
  for (int k = 0; k < 3; ++k) {
    FourPointBendingSetup s = base;
    s.thickness = hs[k];
    if (!spansScaleWithThickness) {
      s.supportSpan = L2;
      s.loadingSpan = Li2;
    }
    log << "\n[2] sigma_c for sigma_f = 0.75 MPa at h = " << hs[k] << " m:\n";
    describe(s, log);
    t2.push_back(calibrate(s, 0.75e6, ratio, tolerance, maxRuns, log));
    if (t2.back().bondStrength > 0) ratio = t2.back().flexuralStrength / t2.back().bondStrength;
  }

  log << "\n=== [1] h = 2 m: flexural strength and beam modulus for the paper's sigma_c ===\n"
      << "  sigma_c [MPa] | sigma_f IceBond [MPa] | sigma_f paper [MPa] | ratio | E IceBond [GPa] | E paper [GPa]\n";
  for (int k = 0; k < 3; ++k) {
    log << std::fixed << std::setprecision(3) << "  " << std::setw(13) << sigmaC[k] * 1e-6 << " | " << std::setw(21)
        << t1[k].flexuralStrength * 1e-6 << " | " << std::setw(19) << paperF[k] * 1e-6 << " | " << std::setw(5)
        << t1[k].flexuralStrength / paperF[k] << " | " << std::setw(15) << t1[k].beamModulus * 1e-9 << " | " << 3.4
        << "\n";
    if (csv) csv << "1,2," << sigmaC[k] << "," << t1[k].flexuralStrength << "," << t1[k].beamModulus << "," << sigmaC[k]
                 << "," << paperF[k] << ",3.4e9\n";
  }
  log << "=== [2] sigma_f = 0.75 MPa: critical bond stress by thickness ("
      << (spansScaleWithThickness ? "spans scale with h: L = 8 h, Li = L/3" : "fixed spans") << ") ===\n"
      << "  h [m] | D [m]  | sigma_c IceBond [MPa] | sigma_c paper [MPa] | ratio | reached sigma_f [MPa] | runs\n";
  for (int k = 0; k < 3; ++k) {
    log << "  " << std::setw(5) << hs[k] << " | " << std::setw(6) << ice::sheetParticleDiameter(hs[k], base.layers)
        << " | " << std::setw(21) << t2[k].bondStrength * 1e-6 << " | " << std::setw(19) << paperC[k] * 1e-6 << " | "
        << std::setw(5) << t2[k].bondStrength / paperC[k] << " | " << std::setw(21) << t2[k].flexuralStrength * 1e-6
        << " | " << t2[k].runs.size() << (t2[k].converged ? "" : " (not converged)") << "\n";
    if (csv) csv << "2," << hs[k] << "," << t2[k].bondStrength << "," << t2[k].flexuralStrength << ","
                 << t2[k].beamModulus << "," << paperC[k] << ",0.75e6,3.4e9\n";
  }
  log << std::defaultfloat;
  return 0;
}

int calibrateCommand(const std::vector<std::string>& args) {
  po::options_description opts("calibrate options");
  double target = 0.0, tolerance = 0.01;
  int maxRuns = 12;
  std::string out;
  opts.add_options()("help,h", "help")("flexural-strength", po::value(&target), "target sigma_f [Pa]")(
      "paper-table", "reproduce the seed paper's calibration table")(
      "thickness", po::value<double>()->default_value(2.0), "ice thickness h [m]")(
      "layers", po::value<int>()->default_value(3), "layers w")("rows", po::value<int>()->default_value(4), "rows")(
      "support-span", po::value<double>()->default_value(0.0), "L [m] (0: 8 h)")(
      "loading-span", po::value<double>()->default_value(0.0), "Li [m] (0: L/3)")(
      "pin-speed", po::value<double>()->default_value(0.01), "[m/s] (paper: 0.001; see docs/calibration.md)")(
      "bond-damping", po::value<double>()->default_value(0.1), "bond damping ratio")(
      "bond-normal-stress", po::value<std::string>()->default_value("tension-only"), "tension-only | absolute")(
      "fixed-spans", "paper table: keep L, Li of the h = 2 m beam for every thickness")(
      "tolerance", po::value(&tolerance)->default_value(0.01), "relative tolerance on sigma_f")(
      "max-runs", po::value(&maxRuns)->default_value(12), "bending runs at most")(
      "out", po::value(&out), "folder for paper_table.csv / calibration.csv");
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(opts).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << "icebond calibrate --flexural-strength PA [--thickness H] [--layers W] ...\n"
                 "icebond calibrate --paper-table\n\n"
              << opts;
    return 0;
  }
  requireRange("tolerance", tolerance, 1e-4, true, 0.5, true);
  requireRange("max-runs", maxRuns, 2, true, 100, true);
  FourPointBendingSetup s = setupFrom(vm);
  if (vm.count("paper-table")) return paperTable(s, tolerance, maxRuns, out, vm.count("fixed-spans") == 0);
  if (!vm.count("flexural-strength"))
    throw ParameterError("calibrate: give --flexural-strength PA (or --paper-table)");
  requireRange("flexural-strength", target, 1e3, true, 1e9, true);
  std::cout << "calibrating sigma_c for sigma_f = " << target * 1e-6 << " MPa\n";
  describe(s, std::cout);
  const Calibration c = calibrate(s, target, 1.5, tolerance, maxRuns, std::cout);
  if (!out.empty()) {
    std::filesystem::create_directories(out);
    std::ofstream f(std::filesystem::path(out) / "calibration.csv");
    f << "run,bond_strength_Pa,flexural_strength_Pa,beam_modulus_Pa,failed\n" << std::setprecision(8);
    for (std::size_t k = 0; k < c.runs.size(); ++k)
      f << k + 1 << "," << c.runs[k].bondStrength << "," << c.runs[k].flexuralStrength << "," << c.runs[k].beamModulus
        << "," << (c.runs[k].failed ? 1 : 0) << "\n";
  }
  std::cout << std::setprecision(6) << "bond_strength_Pa=" << c.bondStrength << "\nflexural_strength_Pa="
            << c.flexuralStrength << "\nbeam_modulus_Pa=" << c.beamModulus << "\nruns=" << c.runs.size()
            << "\nconverged=" << (c.converged ? "true" : "false") << "\n";
  return c.converged ? 0 : 1;
}

const SceneRegistrar kCalibrate(CommandDefinition{
    "calibrate", "find sigma_c for a flexural strength (four-point bending); --paper-table for the seed paper's table",
    calibrateCommand});

}  // namespace
}  // namespace icebond::scenes
