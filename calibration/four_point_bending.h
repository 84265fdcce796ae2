#pragma once
// Scene `four-point-bending`: the numerical four-point beam test of the seed paper (Jang & Kim 2021,
// section 3.1, Eq. 9-10) that calibrates the bond parameters. A bonded w-layer beam of b x h x length
// (the ice-sheet lattice, rows along the beam axis x, cut to the box: ice/ice_sheet.h, cutToBox) lies
// between two fixed supports on top (span L) and two loading pins below (span Li) that push it
// upward at `pinSpeed`; supports and pins are kinematic Bullet cylinders (axis y) touching the
// particles through Hertz–Mindlin contact.
//
//   flexural stress  sigma = 3 F (L - Li) / (2 b h^2)        (Eq. 9; F = total force on both pins)
//   beam modulus     E = (3 L^2 - 4 c^2) / (12 h m)          (Eq. 10; c = (L - Li)/2, m = d(delta)/d(sigma))
//
// delta is the mid-span deflection of the beam relative to its height at the supports (so Hertz
// indentation at the supports and pins is not counted). b and h are the bounding width and thickness
// of the specimen: h from Eq. 8 (the sheet thickness), b a parameter; the hcp lattice keeps the
// spheres whose outline lies in the b x length box, so the shifted middle layer may hold one row less
// than the outer ones. The default b is the outline of 4 close-packed rows, D (1 + 3 sqrt(3)/2) =
// 2.733 m at h = 2 m: the paper's "b x h = 2.73 x 2.0 m". The spans are rounded to whole diameters
// (snapSpans): the default L = 8 h, Li = L / 3 become 21 D = 15.95 m and 7 D = 5.32 m at h = 2 m
// (L / h = 7.98, third-point loading). The same function serves the CLI scene,
// `icebond calibrate` (calibration/bond_calibration.h) and the tests.
#include <array>
#include <filesystem>
#include <memory>
#include <vector>

#include "ice/bond_failure.h"
#include "ice/bond_store.h"
#include "ice/material.h"

namespace icebond::scenes {

struct FourPointBendingSetup {
  double thickness = 2.0;     // h [m]
  int layers = 3;             // w [-]
  double width = 0.0;         // b [m]; <= 0: D (1 + 3 sqrt(3)/2), the paper's 2.73 m at h = 2 m
  double supportSpan = 0.0;   // L [m]; <= 0: 8 h
  double loadingSpan = 0.0;   // Li [m]; <= 0: L / 3
  // Round L and Li to whole particle diameters (default). With the symmetric box below, every support
  // and pin then sits at the same place relative to the particle columns; otherwise that place moves
  // with L and Li, and E_beam and sigma_f with it by up to ~10 % (docs/calibration.md).
  bool snapSpans = true;
  double overhang = 0.0;      // beam beyond each support [m]; <= 0: >= 1.5 D with L + 2 overhang a whole
                              // number of D (the cut lattice is then mirror-symmetric about mid-span)
  double pinRadius = 0.0;     // supports and pins [m]; <= 0: h / 4
  double pinSpeed = 0.01;     // upward speed of the loading pins [m/s] (paper: 0.001)
  double rampTime = 0.2;      // smooth (cosine) start of the pins [s]
  double timeStep = 0.0;      // [s]; <= 0: ice::kStableStepFraction of the lattice's stability limit
  double sampleInterval = 0.0;  // [s]; <= 0: 2e-5 h / pinSpeed
  double maxTravel = 0.0;     // stop when the pins have travelled this far [m]; <= 0: 0.02 h
  double gravity = 0.0;       // [m/s^2] (0: the weightless beam of Eq. 9)
  bool stopAfterFailure = true;  // stop once the stress fell below half its peak after bonds broke
  ice::Material ice = ice::defaultIce();   // particles: density, and Hertz contact with the pins
  ice::Material pin = ice::defaultSteel();
  ice::BondType bond;         // bond modulus (k_n = E / D), nu (k_s / k_n), strengths, damping, lambda
  ice::NormalStressMeasure normalStress = ice::NormalStressMeasure::TensionOnly;
  // failure criterion; null: BeamStressCriterion(normalStress) (Potyondy & Cundall 2004)
  std::shared_ptr<const ice::BondFailureCriterion> criterion;
  int vtkEvery = 0;           // VTK snapshot every N samples (0: none; needs an output folder)

  void validate() const;
};

// The beam a setup describes, with every default resolved.
struct FourPointBendingGeometry {
  double thickness = 0.0;    // h [m]
  double diameter = 0.0;     // D, Eq. 8 [m]
  double width = 0.0;        // b [m]
  double supportSpan = 0.0;  // L [m]
  double loadingSpan = 0.0;  // Li [m]
  double overhang = 0.0;     // [m]
  double length = 0.0;       // box length L + 2 overhang [m]
  double pinRadius = 0.0;    // [m]
};
FourPointBendingGeometry fourPointBendingGeometry(const FourPointBendingSetup& setup);
// Smallest width whose every layer holds 3 rows: D (1 + sqrt(3) + sqrt(3)/6) [m] (1-2 rows: the narrow,
// asymmetric ABA section twists out between the cylinders).
double minimumBeamWidth(double thickness, int layers);

struct FourPointBendingSample {
  double time = 0.0;        // [s]
  double pinForce = 0.0;    // total upward force of both pins on the beam, mean over the interval [N]
  double deflection = 0.0;  // mid-span minus support height, from the start [m]
  double stress = 0.0;      // Eq. 9 [Pa]
  double pinTravel = 0.0;   // [m]
  std::size_t brokenBonds = 0;
};

struct FourPointBendingResult {
  double flexuralStrength = 0.0;  // peak of Eq. 9 [Pa]
  double beamModulus = 0.0;       // Eq. 10 from the slope between 40 % and 80 % of the first-break stress [Pa]
  std::array<double, 2> modulusFitRange{};  // stresses of that window (20-95 % if it held < 4 samples) [Pa]
  double peakTime = 0.0;          // [s]
  double deflectionAtPeak = 0.0;  // [m]
  double firstBreakTime = -1.0;   // [s] (-1: none)
  double stressAtFirstBreak = 0.0;  // Eq. 9 from the pin force of the step in which the first bond broke [Pa]
  double supportSpan = 0.0, loadingSpan = 0.0, width = 0.0, thickness = 0.0, diameter = 0.0, length = 0.0;  // [m]
  std::vector<int> rowsPerLayer;  // lattice rows in each layer after the box cut [-]
  double timeStep = 0.0;          // [s]
  double stepLimit = 0.0;         // damped stability limit of the bonded beam (ice/lattice_stability.h) [s]
  std::size_t particles = 0, bonds = 0, brokenBonds = 0, tensionBreaks = 0, shearBreaks = 0;
  bool failed = false;            // the stress dropped below half its peak after breaks
  double wallSeconds = 0.0;
  std::vector<FourPointBendingSample> samples;
};

// Runs the test. With a non-empty outDir writes timeseries.csv, broken_bonds.csv, summary.ini (and
// VTK snapshots) there. log: progress and a result line (may be null).
FourPointBendingResult runFourPointBending(const FourPointBendingSetup& setup, const std::filesystem::path& outDir = {},
                                           std::ostream* log = nullptr);

}  // namespace icebond::scenes
