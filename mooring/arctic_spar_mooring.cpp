#include "mooring/arctic_spar_mooring.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "common/validation.h"

namespace icebond::mooring {

// Names are the CLI keys of mooring-static / mooring-surge-decay where the user can set them.
void ArcticSparMooringDesignInputs::validate() const {
  requirePositive("hull-mass", hullMass);
  requirePositive("hull-diameter", hullDiameter);
  requirePositive("draft", draft);
  requireNonNegative("surge-added-mass-coefficient", surgeAddedMassCoefficient);
  requireNonNegative("surgeAddedMassOverride [kg]", surgeAddedMassOverride);
  requirePositive("water-depth", waterDepth);
  requirePositive("waterDensity [kg/m^3]", waterDensity);
  requirePositive("gravity [m/s^2]", gravity);
  requireRange("lines", lineCount, 3, true, 64, true);
  requirePositive("fairlead-radius", fairleadRadius);
  requireRange("fairlead-z", fairleadZ, -waterDepth, false, 0.0, true);
  requirePositive("grounded-length", groundedLengthAtRest);
  requireRange("segments", segmentCount, 2, true, 10000, true);
  requirePositive("surge-period", surgePeriod);
  requirePositive("line8-tension", line8TensionTarget);
  requireNonNegative("ice-load", meanIceLoad);
  requireNonNegative("normalDragCoefficient [-]", normalDragCoefficient);
  requireNonNegative("tangentialDragCoefficient [-]", tangentialDragCoefficient);
  requireNonNegative("normalAddedMassCoefficient [-]", normalAddedMassCoefficient);
  requireNonNegative("tangentialAddedMassCoefficient [-]", tangentialAddedMassCoefficient);
  requireNonNegative("internalDampingRatio [-]", internalDampingRatio);
  if (lineCount < 8) requireRange("lines (line 8 must exist)", lineCount, 8, true, 64, true);
  requireRange("hullCentreOfGravityZ [m]", hullCentreOfGravityZ, -draft, true, draft, true);
  requireNonNegative("pitchRadiusOfGyration [m]", pitchRadiusOfGyration);
  requireNonNegative("pitchAddedMass [kg m^2]", pitchAddedMass);
  requireRange("surgePitchAddedMass [kg m]", surgePitchAddedMass, -1e20, true, 1e20, true);
  requireRange("hullPitchStiffness [N m/rad]", hullPitchStiffness, -1e20, true, 1e20, true);
  if (targetCoupledSurgePeriod && !hasCouplingData())
    requirePositive("pitchRadiusOfGyration (needed by targetCoupledSurgePeriod, with hullCentreOfGravityZ) [m]",
                    hasCouplingData() ? 1.0 : 0.0);
}

Eigen::Vector2d surgePitchPeriods(const ArcticSparMooringDesignInputs& in, double k11, double k15, double k55) {
  const double m = in.hullMass, zg = in.hullCentreOfGravityZ, r = in.pitchRadiusOfGyration;
  Eigen::Matrix2d mass, stiffness;
  mass << m + in.surgeAddedMass(), m * zg + in.surgePitchAddedMass, m * zg + in.surgePitchAddedMass,
      m * (r * r + zg * zg) + in.pitchAddedMass;
  stiffness << k11, k15, k15, in.hullPitchStiffness + k55;
  // generalized symmetric eigenproblem K x = w^2 M x
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> solver(stiffness, mass);
  const Eigen::Vector2d w2 = solver.eigenvalues();  // ascending: surge (low), pitch (high)
  if (!(w2(0) > 0)) return {0.0, 0.0};
  return {2 * M_PI / std::sqrt(w2(0)), 2 * M_PI / std::sqrt(w2(1))};
}

double ArcticSparMooringDesignInputs::surgeAddedMass() const {
  if (surgeAddedMassOverride > 0) return surgeAddedMassOverride;
  return surgeAddedMassCoefficient * waterDensity * M_PI * 0.25 * hullDiameter * hullDiameter * draft;
}

double ArcticSparMooringDesignInputs::surgeStiffnessTarget() const {
  const double omega = 2 * M_PI / surgePeriod;
  return (hullMass + surgeAddedMass()) * omega * omega;
}

LineProperties studlessChain(double d, const ArcticSparMooringDesignInputs& in) {
  LineProperties p;
  p.name = "studless chain";
  p.diameter = 1.8 * d;                 // volume-equivalent diameter
  p.massPerLength = 19.9e3 * d * d;     // [kg/m]
  p.axialStiffness = 0.854e11 * d * d;  // [N]
  p.internalDampingRatio = in.internalDampingRatio;
  p.normalDragCoefficient = in.normalDragCoefficient;
  p.tangentialDragCoefficient = in.tangentialDragCoefficient;
  p.normalAddedMassCoefficient = in.normalAddedMassCoefficient;
  p.tangentialAddedMassCoefficient = in.tangentialAddedMassCoefficient;
  return p;
}

namespace {

struct Trial {
  LineProperties chain;
  double length = 0, anchorRadius = 0, surgeStiffness = 0, meanOffset = 0, line8Tension = 0;
  double surgePitchStiffness = 0, pitchStiffness = 0;  // K15, K55 at rest
  MooringSystemConfig config;
};

// Lays out the mooring for chain diameter d and horizontal pretension h, and evaluates the targets.
Trial evaluate(const ArcticSparMooringDesignInputs& in, double d, double h) {
  Trial t;
  t.chain = studlessChain(d, in);
  const double w = t.chain.submergedWeightPerLength(in.waterDensity, in.gravity);
  const double ea = t.chain.axialStiffness;
  const double height = in.fairleadZ + in.waterDepth;
  // suspended part at rest: the contact-case Eq. 4-4 solved for V (increasing in V)
  double v = std::sqrt(height * height + 2 * height * h / w) * w;  // inextensible guess
  for (int k = 0; k < 100; ++k) {
    const double vh = v / h;
    const double z = h / w * (std::sqrt(1 + vh * vh) - 1) + v * v / (2 * ea * w);
    const double dz = vh / std::sqrt(1 + vh * vh) / w + v / (ea * w);
    const double step = (z - height) / dz;
    v -= step;
    if (std::abs(step) < 1e-10 * v) break;
  }
  const double suspended = v / w;
  const double suspendedSpan = h / w * std::asinh(v / h) + h * suspended / ea;
  t.length = suspended + in.groundedLengthAtRest;
  t.anchorRadius = in.fairleadRadius + suspendedSpan + in.groundedLengthAtRest * (1 + h / ea);
  MooringSystemConfig& c = t.config;
  c.environment.waterDepth = in.waterDepth;
  c.environment.waterDensity = in.waterDensity;
  c.environment.gravity = in.gravity;
  c.model = MooringModel::LumpedMass;
  for (int i = 0; i < in.lineCount; ++i) {
    const double a = 2 * M_PI * i / in.lineCount;
    MooringLineDefinition l;
    l.properties = t.chain;
    l.unstretchedLength = t.length;
    l.segmentCount = in.segmentCount;
    l.fairlead = Eigen::Vector3d(in.fairleadRadius * std::cos(a), in.fairleadRadius * std::sin(a), in.fairleadZ);
    l.anchor = Eigen::Vector3d(t.anchorRadius * std::cos(a), t.anchorRadius * std::sin(a), -in.waterDepth);
    c.lines.push_back(l);
  }
  MooringSystemConfig statics = c;
  statics.model = MooringModel::QuasiStaticCatenary;
  const MooringSystem system(statics);
  const Matrix6d k = system.stiffness(Eigen::Isometry3d::Identity());
  t.surgeStiffness = k(0, 0);
  t.surgePitchStiffness = 0.5 * (k(0, 4) + k(4, 0));
  t.pitchStiffness = k(4, 4);
  // mean offset: mooring surge force balances the ice load (surge only), Newton with the secant slope
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double x = in.meanIceLoad / t.surgeStiffness;
  for (int k = 0; k < 50; ++k) {
    pose.translation().x() = x;
    const double f = system.staticWrench(pose)(0) + in.meanIceLoad;
    const double kx = system.stiffness(pose, 0.01, 1e-4)(0, 0);
    const double step = f / kx;
    x += step;
    if (std::abs(step) < 1e-9) break;
  }
  t.meanOffset = x;
  pose.translation().x() = x;
  t.line8Tension = system.staticSolutions(pose)[7].topTension();
  return t;
}

}  // namespace

ArcticSparMooringDesign designArcticSparMooring(const ArcticSparMooringDesignInputs& in) {
  in.validate();
  ArcticSparMooringDesign out;
  out.inputs = in;
  out.surgeStiffnessTarget = in.surgeStiffnessTarget();
  // unknowns u = (d, H0); residuals r = (K11 / target - 1, T8 / target - 1)
  double d = 0.2;
  const double wGuess = studlessChain(d, in).submergedWeightPerLength(in.waterDensity, in.gravity);
  double h = std::max(in.line8TensionTarget - wGuess * (in.fairleadZ + in.waterDepth), 0.2 * in.line8TensionTarget);
  auto residual = [&](double dd, double hh) {
    const Trial t = evaluate(in, dd, hh);
    const double first =
        in.targetCoupledSurgePeriod
            ? surgePitchPeriods(in, t.surgeStiffness, t.surgePitchStiffness, t.pitchStiffness)(0) / in.surgePeriod - 1
            : t.surgeStiffness / out.surgeStiffnessTarget - 1;
    return Eigen::Vector2d(first, t.line8Tension / in.line8TensionTarget - 1);
  };
  Eigen::Vector2d r = residual(d, h);
  int it = 0;
  for (; it < 40 && r.cwiseAbs().maxCoeff() > 1e-7; ++it) {
    Eigen::Matrix2d j;
    const double ed = 1e-5 * d, eh = 1e-5 * h;
    j.col(0) = (residual(d + ed, h) - residual(d - ed, h)) / (2 * ed);
    j.col(1) = (residual(d, h + eh) - residual(d, h - eh)) / (2 * eh);
    Eigen::Vector2d step = -j.partialPivLu().solve(r);
    // keep the chain and the pretension positive, at most 30 % change per iteration
    const double scale = std::min({1.0, 0.3 * d / std::max(std::abs(step(0)), 1e-300),
                                   0.3 * h / std::max(std::abs(step(1)), 1e-300)});
    d += scale * step(0);
    h += scale * step(1);
    r = residual(d, h);
  }
  if (r.cwiseAbs().maxCoeff() > 1e-6) {
    std::ostringstream s;
    s << "Arctic Spar mooring design did not meet its targets (surge stiffness " << 100 * r(0) << " %, line-8 tension "
      << 100 * r(1) << " % off after " << it << " iterations): change the targets or the layout";
    throw std::runtime_error(s.str());
  }
  const Trial t = evaluate(in, d, h);
  out.newtonIterations = it;
  out.chainNominalDiameter = d;
  out.chain = t.chain;
  out.unstretchedLength = t.length;
  out.anchorRadius = t.anchorRadius;
  out.horizontalPretension = h;
  out.surgeStiffness = t.surgeStiffness;
  out.surgePeriodEstimate = 2 * M_PI * std::sqrt((in.hullMass + in.surgeAddedMass()) / t.surgeStiffness);
  if (in.hasCouplingData()) {
    const Eigen::Vector2d periods = surgePitchPeriods(in, t.surgeStiffness, t.surgePitchStiffness, t.pitchStiffness);
    out.coupledSurgePeriod = periods(0);
    out.coupledPitchPeriod = periods(1);
  }
  out.meanOffset = t.meanOffset;
  out.line8TensionAtMeanOffset = t.line8Tension;
  out.config = t.config;
  MooringSystemConfig statics = t.config;
  statics.model = MooringModel::QuasiStaticCatenary;
  const MooringSystem system(statics);
  const auto rest = system.staticSolutions(Eigen::Isometry3d::Identity());
  out.pretension = rest[0].topTension();
  out.verticalLoadOnHull = 0;
  for (const auto& s : rest) out.verticalLoadOnHull += s.verticalForce;
  out.stiffnessAtRest = system.stiffness(Eigen::Isometry3d::Identity());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().x() = out.meanOffset;
  const auto offset = system.staticSolutions(pose);
  out.line1TensionAtMeanOffset = offset[0].topTension();
  out.groundedLengthLine8AtMeanOffset = offset[7].groundedLength;
  return out;
}

std::unique_ptr<MooringSystem> makeArcticSparMooring(const ArcticSparMooringDesign& design, MooringModel model,
                                                     const Eigen::Isometry3d& pose, double settleDuration) {
  MooringSystemConfig c = design.config;
  c.model = model;
  auto system = std::make_unique<MooringSystem>(c, pose);
  if (model == MooringModel::LumpedMass && settleDuration > 0) system->settle(pose, settleDuration, 0.5);
  return system;
}

std::string ArcticSparMooringDesign::report() const {
  std::ostringstream s;
  char b[256];
  auto line = [&](const char* fmt, auto... v) {
    std::snprintf(b, sizeof(b), fmt, v...);
    s << b << "\n";
  };
  const auto& in = inputs;
  line("Arctic Spar mooring design (%d lines, fairleads r = %.1f m, z = %.1f m, depth %.1f m)", in.lineCount,
       in.fairleadRadius, in.fairleadZ, in.waterDepth);
  line("  hull mass M = %.4g kg, surge added mass A11 = %.4g kg (Ca = %.2f)", in.hullMass, in.surgeAddedMass(),
       in.surgeAddedMassCoefficient);
  line("  target surge period %.1f s -> surge stiffness K11 = %.6g N/m", in.surgePeriod, surgeStiffnessTarget);
  line("  studless chain d = %.1f mm: %.1f kg/m, submerged %.1f N/m, EA = %.4g N, hydrodynamic diameter %.3f m",
       1000 * chainNominalDiameter, chain.massPerLength,
       chain.submergedWeightPerLength(in.waterDensity, in.gravity), chain.axialStiffness, chain.diameter);
  line("  line length %.2f m, anchor radius %.2f m, grounded at rest %.1f m", unstretchedLength, anchorRadius,
       in.groundedLengthAtRest);
  line("  at rest: pretension %.4g N (H0 = %.4g N), vertical load on the hull %.4g N (= %.4g kg)", pretension,
       horizontalPretension, verticalLoadOnHull, verticalLoadOnHull / in.gravity);
  line("  surge stiffness K11 = %.6g N/m -> surge period %.2f s", surgeStiffness, surgePeriodEstimate);
  line("  mean ice load %.4g N in +x -> mean offset %.3f m; line 8 tension %.4g N (target %.4g N), line 1 %.4g N",
       in.meanIceLoad, meanOffset, line8TensionAtMeanOffset, in.line8TensionTarget, line1TensionAtMeanOffset);
  line("  line 8 grounded length at the mean offset %.1f m", groundedLengthLine8AtMeanOffset);
  if (coupledSurgePeriod > 0)
    line("  coupled surge-pitch periods (hull zG = %.2f m, r55 = %.1f m): surge %.2f s, pitch %.2f s%s",
         in.hullCentreOfGravityZ, in.pitchRadiusOfGyration, coupledSurgePeriod, coupledPitchPeriod,
         in.targetCoupledSurgePeriod ? " (coupled surge period targeted)" : "");
  s << "  6x6 stiffness at rest [N/m, N, N m/rad] (surge sway heave roll pitch yaw):\n";
  for (int i = 0; i < 6; ++i) {
    s << "   ";
    for (int j = 0; j < 6; ++j) {
      std::snprintf(b, sizeof(b), " %12.4e", stiffnessAtRest(i, j));
      s << b;
    }
    s << "\n";
  }
  return s.str();
}

}  // namespace icebond::mooring
