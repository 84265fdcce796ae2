#pragma once
// Macro -> micro calibration of the parallel bonds (DESIGN.md section 7, docs/calibration.md): given the
// sheet's elastic modulus E and flexural strength sigma_f, find the two bond parameters that make the
// numerical four-point beam (calibration/four_point_bending.h, Eq. 9-10 of Jang & Kim 2021) show them:
//
//   bond modulus  E_b    the E of k_n = E_b / D (k_s / k_n = 1 / (2 (1 + nu)) kept from nu)
//   bond strength sigma_c, with tau_c = ratio sigma_c (ratio fixed, default 1)
//
// The root finder rests on two scalings of a linear-elastic bonded lattice tested in
// tests/calibration/test_bond_calibration.cpp: E_beam is proportional to E_b (all bond stiffnesses scale
// together) and sigma_f is proportional to sigma_c at fixed E_b and tau_c / sigma_c (the lattice is
// linear up to the first break and the test is quasi-static). In log space the Jacobian is then the
// identity, so each run updates both parameters by the ratio target / measured:
//
//   E_b <- E_b E / E_beam,   sigma_c <- sigma_c sigma_f,target / sigma_f
//
// Where a run and the one before it lie on both sides of a target, that coordinate takes the regula
// falsi point between them instead (in log space), and a modulus already within half its tolerance
// is left alone; when sigma_f jumps across its target between two sigma_c less than 0.5 % apart,
// E_b is moved within its tolerance so that the failure takes another path. Both matter because sigma_f is not smooth: the peak comes after a progressive
// failure whose path can switch with a 1 % change of any input, moving sigma_f by ~3 % (measured on
// the test beam; docs/calibration.md). The first run starts from the ratios E_beam / E_b and
// sigma_f / sigma_c of the default beam (a guess; a poor one costs a run). Typically 2-3 bending runs.
//
// Contract of calibrateBonds:
//  - The beam is request.beam with its bond modulus and strengths replaced; everything else of it
//    (dimensions, nu, lambda, damping, criterion, pin speed, contact materials) is kept and is part of
//    the calibration: a calibration belongs to its beam.
//  - Converged: |E_beam / E - 1| <= modulusTolerance and |sigma_f / target - 1| <= strengthTolerance in
//    one run made with exactly the returned bond parameters; the returned E_beam and sigma_f are that
//    run's. Not converged within maxRuns: the best run is returned with converged = false; nothing
//    is cached.
//  - Cache: one small INI file per key under cacheDir (default: defaultCalibrationCacheDir()), named
//    after a hash of the key; the key is every input that can change the result (IceBond version, h,
//    layers, D, b, L, Li, overhang, pin radius and speed, targets, tolerances, tau_c / sigma_c, nu,
//    lambda, damping, criterion, contact materials, time step). A hit needs the stored key to equal
//    the request's; it returns the stored values bit for bit, fromCache = true and bendingRuns = 0.
//    Entries are written to a temporary file and renamed, so concurrent sweeps never read half a file.
//    An unreadable or unwritable cache is reported on log and otherwise ignored.
//  - Bad input throws ParameterError naming the parameter, its value and the allowed range.
//  - Runs on the calling thread's OpenMP setting; results are deterministic for a given thread count.
#include <filesystem>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "ice/bond_store.h"
#include "calibration/four_point_bending.h"

namespace icebond::scenes {

struct BondCalibrationRequest {
  double elasticModulus = 0.0;        // target beam modulus E (Eq. 10) [Pa]
  double flexuralStrength = 0.0;      // target flexural strength sigma_f (Eq. 9) [Pa]
  double shearToTensileStrength = 1.0;  // tau_c / sigma_c, held fixed [-]
  // The specimen and the fixed bond properties; its bond youngsModulus, tensileStrength and
  // shearStrength are what the calibration finds (their values here are ignored).
  FourPointBendingSetup beam;
  double modulusTolerance = 0.01;     // on E_beam / E - 1 [-]
  double strengthTolerance = 0.02;    // on sigma_f / target - 1 [-]
  int maxRuns = 8;                    // bending runs at most [-]
  // First guesses of E_beam / E_b and sigma_f / sigma_c (measured on the default beam, see
  // docs/calibration.md); they only decide how close the first run lands.
  double modulusRatioGuess = 1.17;    // [-]
  double strengthRatioGuess = 1.75;   // [-]
  bool useCache = true;
  std::filesystem::path cacheDir;     // empty: defaultCalibrationCacheDir()

  void validate() const;
};

// One bending run of the calibration.
struct BondCalibrationRun {
  double bondModulus = 0.0;       // E_b [Pa]
  double bondStrength = 0.0;      // sigma_c [Pa]
  double beamModulus = 0.0;       // E_beam, Eq. 10 [Pa]
  double flexuralStrength = 0.0;  // sigma_f, Eq. 9 [Pa]
  bool failed = false;            // the beam broke within the pin travel
  double wallSeconds = 0.0;       // [s]
};

struct BondCalibration {
  double bondYoungsModulus = 0.0;   // E_b: k_n = E_b / D [Pa]
  double bondStrength = 0.0;        // sigma_c [Pa]
  double bondShearStrength = 0.0;   // tau_c [Pa]
  double beamModulus = 0.0;         // E_beam of the run with these parameters [Pa]
  double flexuralStrength = 0.0;    // sigma_f of that run [Pa]
  bool converged = false;
  bool fromCache = false;
  int bendingRuns = 0;              // bending runs made by this call (0: served from the cache)
  int calibrationRuns = 0;          // bending runs the calibration took when it was made
  std::vector<BondCalibrationRun> runs;  // this call's runs, in order
  FourPointBendingGeometry beam;    // the specimen, defaults resolved
  std::filesystem::path cacheFile;  // the entry read or written (empty: none)
  bool hasResult = false;           // some run broke with a linear range: the fields above are its best
  std::string failureReason;        // why it did not converge (empty when it did)
  double wallSeconds = 0.0;         // this call [s]
};

// $ICEBOND_CALIBRATION_CACHE, else $XDG_CACHE_HOME/icebond/calibration, else
// $HOME/.cache/icebond/calibration (empty when none of them is set).
std::filesystem::path defaultCalibrationCacheDir();

// The key of a request as ordered (name, value) pairs, values printed exactly (shortest round-trip text).
std::vector<std::pair<std::string, std::string>> calibrationKeyFields(const BondCalibrationRequest& request);

// Finds (or looks up) E_b and sigma_c for the request; see the contract above. log: one line per run
// and the result (may be null).
BondCalibration calibrateBonds(const BondCalibrationRequest& request, std::ostream* log = nullptr);

// Writes the result as key=value lines: bond_youngs_modulus_Pa, bond_strength_Pa,
// bond_shear_strength_Pa, beam_modulus_Pa, flexural_strength_Pa, bending_runs, from_cache, converged,
// then the key fields (thickness_m, layers, diameter_m, width_m, spans, target_*...).
void writeCalibrationIni(const BondCalibration& result, const BondCalibrationRequest& request,
                         const std::filesystem::path& file);

// The request `icebond calibrate --flexural-strength S --elastic-modulus E --thickness H --layers W` makes
// with every other option at its default (the default beam, pin speed kCalibrationPinSpeed, bond damping 0.1,
// tension-only criterion, tau_c = sigma_c): scenes that take macro properties use it, so that they
// share the cache with the CLI and the paper workflow.
// The calibration's pin speed [m/s]: sigma_f has converged there (issue 25 item 4; docs/calibration.md, measured
// on the default beam at fixed bonds: 0.7388 MPa at 0.01 m/s, 0.7346 at 0.003, 0.7366 at 0.001, so dividing
// 0.003 by 3 moves sigma_f by 0.27 %).
inline constexpr double kCalibrationPinSpeed = 0.003;
BondCalibrationRequest sheetCalibrationRequest(double thickness, int layers, double elasticModulus,
                                               double flexuralStrength, double poissonRatio);

// The bond type of the calibrated sheet: bond modulus and strengths from the calibration, the rest from
// the request's beam.
ice::BondType calibratedBondType(const BondCalibration& result, const BondCalibrationRequest& request);

}  // namespace icebond::scenes
