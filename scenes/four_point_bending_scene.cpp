// Scene `four-point-bending`: the beam test of calibration/four_point_bending.h from the command line.
#include <memory>
#include <ostream>

#include "calibration/four_point_bending.h"
#include "ice/bond_failure.h"
#include "runtime/scene_common.h"
#include "runtime/scene_registry.h"

namespace icebond::scenes {

namespace {

void declareBending(Parameters& p) {
  p.positive("thickness", 2.0, "m", "beam (ice) thickness h; particle diameter from Eq. 8");
  p.integer("layers", 3, "close-packed layers w", 2, 50);
  p.real("width", 0.0, "m", "beam width b; the lattice is cut to it (0: D (1 + 3 sqrt(3)/2), 2.733 m at h = 2 m)", 0.0, 1e3);
  p.real("support-span", 0.0, "m", "support span L (0: 8 h), in whole diameters unless snap-spans=no", 0.0, 1e4);
  p.real("loading-span", 0.0, "m", "loading-pin span Li (0: L/3), in whole diameters unless snap-spans=no", 0.0, 1e4);
  p.text("snap-spans", "yes", "round L and Li to whole particle diameters (supports and pins at one place on the lattice)",
         {"yes", "no"});
  p.real("overhang", 0.0, "m", "beam length beyond each support (0: >= 1.5 D, beam a whole number of D: symmetric)", 0.0, 1e3);
  p.real("pin-radius", 0.0, "m", "radius of supports and pins (0: h/4)", 0.0, 100.0);
  p.real("pin-speed", 0.01, "m/s", "upward speed of the loading pins (paper: 0.001)", 0.0, 10.0, false, true);
  p.real("ramp-time", 0.2, "s", "smooth start of the pins", 0.0, 1e3);
  p.real("dt", 0.0, "s", "time step (0: kStableStepFraction = 0.5 of the bonded lattice's stability limit)", 0.0, 1.0);
  p.real("output-interval", 0.0, "s", "sample interval of the time series (0: 2e-5 h / pin-speed)", 0.0, 1e3);
  p.real("max-travel", 0.0, "m", "stop after this pin travel (0: 0.02 h)", 0.0, 100.0);
  p.real("gravity", 0.0, "m/s^2", "gravity (0: weightless beam as in Eq. 9)", 0.0, 100.0);
  p.real("bond-youngs-modulus", 0.0, "Pa", "bond modulus E of k_n = E / D (0: ice-youngs-modulus)", 0.0, 1e13);
  p.positive("bond-strength", 0.49e6, "Pa", "critical bond stress sigma_c (also tau_c unless bond-shear-strength is set)");
  // 0, not bond-strength's value, as the default: scene.ini then reruns the run it records
  p.real("bond-shear-strength", 0.0, "Pa", "critical bond shear stress tau_c (0: bond-strength)", 0.0, 1e12);
  p.real("bond-damping", 0.1, "-", "viscous bond damping ratio zeta", 0.0, 10.0);
  p.real("bond-radius-multiplier", 1.0, "-", "lambda, bond radius = lambda min(Ri, Rj)", 0.0, 10.0, false, true);
  p.text("bond-normal-stress", "tension-only", "sigma = -Fn/A + |M|R/I (tension-only) or |Fn|/A + |M|R/I (absolute, seed Eq. 7)",
         {"tension-only", "absolute"});
  p.real("bond-moment-factor", 1.0, "-", "beta: moments in the failure test scaled by it (1: Potyondy & Cundall 2004; 0: forces only)", 0.0, 1.0);
  p.text("stop-after-failure", "yes", "stop once the stress fell below half its peak", {"yes", "no"});
  declareMaterial(p, "ice", ice::defaultIce());
  declareMaterial(p, "pin", ice::defaultSteel());
}

FourPointBendingSetup readBending(const Parameters& p) {
  FourPointBendingSetup s;
  s.thickness = p.getReal("thickness");
  s.layers = int(p.getInteger("layers"));
  s.width = p.getReal("width");
  s.supportSpan = p.getReal("support-span");
  s.loadingSpan = p.getReal("loading-span");
  s.overhang = p.getReal("overhang");
  s.snapSpans = p.getText("snap-spans") == "yes";
  s.pinRadius = p.getReal("pin-radius");
  s.pinSpeed = p.getReal("pin-speed");
  s.rampTime = p.getReal("ramp-time");
  s.timeStep = p.getReal("dt");
  s.sampleInterval = p.getReal("output-interval");
  s.maxTravel = p.getReal("max-travel");
  s.gravity = p.getReal("gravity");
  s.ice = readMaterial(p, "ice", "ice");
  s.pin = readMaterial(p, "pin", "pin");
  s.bond.youngsModulus = p.getReal("bond-youngs-modulus") > 0 ? p.getReal("bond-youngs-modulus") : s.ice.youngsModulus;
  s.bond.poissonRatio = s.ice.poissonRatio;
  s.bond.tensileStrength = p.getReal("bond-strength");
  s.bond.shearStrength = p.getReal("bond-shear-strength") > 0 ? p.getReal("bond-shear-strength") : s.bond.tensileStrength;
  s.bond.dampingRatio = p.getReal("bond-damping");
  s.bond.radiusMultiplier = p.getReal("bond-radius-multiplier");
  s.normalStress = p.getText("bond-normal-stress") == "absolute" ? ice::NormalStressMeasure::Absolute
                                                                  : ice::NormalStressMeasure::TensionOnly;
  s.stopAfterFailure = p.getText("stop-after-failure") == "yes";
  if (p.getReal("bond-moment-factor") != 1.0)
    s.criterion = std::make_shared<ice::ScaledMomentCriterion>(p.getReal("bond-moment-factor"), s.normalStress);
  return s;
}

int runBendingScene(const RunContext& ctx) {
  FourPointBendingSetup s = readBending(ctx.params);
  s.vtkEvery = ctx.vtkEvery;
  runFourPointBending(s, ctx.outDir, ctx.quiet ? nullptr : ctx.log);
  if (ctx.log) *ctx.log << "wrote " << (ctx.outDir / "timeseries.csv").string() << ", broken_bonds.csv, summary.ini, scene.ini\n";
  return 0;
}

const SceneRegistrar kBending(SceneDefinition{
    "four-point-bending", "bonded ice beam between supports and rising loading pins (calibrates sigma_c; Eq. 9-10)",
    declareBending, runBendingScene, nullptr, /*writesVtk=*/true});

}  // namespace
}  // namespace icebond::scenes
