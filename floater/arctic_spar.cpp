#include "floater/arctic_spar.h"

#include "hydro/simple_loads.h"

#include "hydro/morison_drag.h"

#include "hydro/hydrostatics.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <sstream>

#include "mooring/moordyn_reader.h"

#include "common/validation.h"

namespace icebond::scenes {

void ArcticSparInputs::validate() const {
  water.validate();
  requireRange("hull-diameter", hullDiameter, 1.0, true, 500.0, true);
  requireRange("draft", draft, 1.0, true, waterDepth, false);
  // the cone's levels are not CLI keys: a draft that does not reach below the cone is the draft's fault
  if (!(coneBottomZ > -draft))
    throw ParameterError("parameter 'draft' = " + std::to_string(draft) + " m must reach below the ice cone, which "
                         "starts at z = " + std::to_string(coneBottomZ) + " m");
  requireRange("cone-bottom-z", coneBottomZ, -draft, false, 0.0, true);
  requireRange("cone-top-z", coneTopZ, 0.0, false, deckZ, false);
  requireRange("cone-angle", coneAngleDeg, 5.0, true, 85.0, true);
  requireRange("deck-z", deckZ, 0.0, false, 200.0, true);
  requireNonNegative("mooring-vertical-load", mooringVerticalLoad);
  requireRange("fairlead-z", fairleadZ, -draft, true, 0.0, true);
  requireRange("pitch-gyradius", pitchRadiusOfGyration, 1.0, true, 500.0, true);
  requireRange("yaw-gyradius", yawRadiusOfGyration, 1.0, true, 500.0, true);
  requireRange("surge-period", targetSurgePeriod, 10.0, true, 5000.0, true);
  requireRange("pitch-period", targetPitchPeriod, 5.0, true, 500.0, true);
  addedMass.validate();
}

namespace {

Eigen::Matrix2d surgePitchMass(const ArcticSparDesign& d, double zG) {
  const double m = d.mass;
  const double i55 = m * (d.inputs.pitchRadiusOfGyration * d.inputs.pitchRadiusOfGyration + zG * zG);
  Eigen::Matrix2d mm;
  mm << m + d.addedMass(0, 0), m * zG + d.addedMass(0, 4), m * zG + d.addedMass(0, 4),
      i55 + d.addedMass(4, 4);
  return mm;
}

// hydrostatic + weight pitch restoring, plus the stand-in mooring's vertical-load moment
double pitchRestoring(const ArcticSparDesign& d, double zG) {
  const double rg = d.inputs.water.density * d.inputs.water.gravity;
  const double moor = d.inputs.useMooringStiffness ? 0.0 : -d.inputs.fairleadZ * d.inputs.mooringVerticalLoad;
  return rg * (d.waterplaneInertia + d.displacedVolume * d.centreOfBuoyancyZ) -
         d.mass * d.inputs.water.gravity * zG + moor;
}

template <class F>
double bisect(F f, double lo, double hi, double target, bool increasing) {
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    const bool above = f(mid) > target;
    if (above == increasing)
      hi = mid;
    else
      lo = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

SurgePitchPeriods surgePitchPeriods(const ArcticSparDesign& d, double kg, double k) {
  const double zG = -d.inputs.draft + kg;
  const double zf = d.inputs.fairleadZ;
  Eigen::Matrix2d kk;
  if (d.inputs.useMooringStiffness) {
    const hydro::Matrix6d& km = d.inputs.mooringStiffness;
    const double k15 = 0.5 * (km(0, 4) + km(4, 0));
    kk << km(0, 0), k15, k15, pitchRestoring(d, zG) + km(4, 4);
  } else {
    kk << k, k * zf, k * zf, pitchRestoring(d, zG) + k * zf * zf;
  }
  // generalized symmetric eigenproblem K v = w^2 M v
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(kk, surgePitchMass(d, zG));
  const Eigen::Vector2d w2 = es.eigenvalues();  // ascending: surge mode first
  SurgePitchPeriods p;
  p.surge = w2(0) > 0 ? 2 * M_PI / std::sqrt(w2(0)) : INFINITY;
  p.pitch = w2(1) > 0 ? 2 * M_PI / std::sqrt(w2(1)) : INFINITY;
  return p;
}

ArcticSparDesign designArcticSpar(const ArcticSparInputs& in) {
  in.validate();
  ArcticSparDesign d;
  d.inputs = in;
  const double r = 0.5 * in.hullDiameter;
  const double slope = 1.0 / std::tan(in.coneAngleDeg * M_PI / 180.0);  // dr/dz
  d.coneTopRadius = r + (in.coneTopZ - in.coneBottomZ) * slope;
  // 1. profile
  d.profile = hydro::HullProfile(
      {{-in.draft, r}, {in.coneBottomZ, r}, {in.coneTopZ, d.coneTopRadius}, {in.deckZ, d.coneTopRadius}});
  // 2. hydrostatics
  const hydro::UprightDisplacement u = d.profile.uprightBelow(0.0);
  d.waterlineRadius = u.waterlineRadius;
  d.displacedVolume = u.volume;
  d.centreOfBuoyancyZ = u.centroidZ;
  d.waterplaneArea = u.waterplaneArea;
  d.waterplaneInertia = u.waterplaneInertia;
  d.hydrostaticStiffness = hydro::buoyancyStiffness(d.profile, in.water);
  // 3. mass: floats at the draft with the mooring pulling down
  const double g = in.water.gravity, rho = in.water.density;
  d.mass = rho * d.displacedVolume - in.mooringVerticalLoad / g;
  requirePositive("hull mass (rho V - mooring-vertical-load / g)", d.mass);
  // 4. added mass
  d.addedMass = in.addedMassOverride ? *in.addedMassOverride : hydro::stripTheoryAddedMass(d.profile, rho, in.addedMass);
  // 5. KG and spring stiffness for the surge and pitch periods
  const double extraPitch =
      in.useMooringStiffness ? in.mooringStiffness(4, 4) : -in.fairleadZ * in.mooringVerticalLoad;
  const double kgMax =
      in.draft +
      (rho * g * (d.waterplaneInertia + d.displacedVolume * d.centreOfBuoyancyZ) + extraPitch) / (d.mass * g);
  double k = (d.mass + d.addedMass(0, 0)) * std::pow(2 * M_PI / in.targetSurgePeriod, 2);
  double kg = 0.5 * kgMax;
  for (d.iterations = 1; d.iterations <= 50; ++d.iterations) {
    const double kgLo = 1e-3 * in.draft, kgHi = kgMax * (1 - 1e-9);
    auto pitchOf = [&](double x) { return surgePitchPeriods(d, x, k).pitch; };
    if (!(pitchOf(kgLo) < in.targetPitchPeriod && pitchOf(kgHi) > in.targetPitchPeriod))
      throw ParameterError("arctic spar design: no KG in (0, " + std::to_string(kgMax) +
                           ") m gives the pitch period " + std::to_string(in.targetPitchPeriod) +
                           " s (pitch period at KG -> 0: " + std::to_string(pitchOf(kgLo)) +
                           " s); change pitch-gyradius or the geometry");
    const double kgNew = bisect(pitchOf, kgLo, kgHi, in.targetPitchPeriod, true);
    auto surgeOf = [&](double x) { return surgePitchPeriods(d, kgNew, x).surge; };
    // with the mooring's stiffness the surge period is the mooring design's, not solved here
    const double kNew = in.useMooringStiffness ? in.mooringStiffness(0, 0)
                                               : bisect(surgeOf, 1.0, 1e12, in.targetSurgePeriod, false);
    const bool done = std::abs(kgNew - kg) < 1e-9 * in.draft && std::abs(kNew - k) < 1e-9 * k;
    kg = kgNew;
    k = kNew;
    if (done) break;
  }
  d.kg = kg;
  d.zG = -in.draft + kg;
  d.springStiffness = k;
  d.pitchStiffness = pitchRestoring(d, d.zG);
  d.gm = (d.centreOfBuoyancyZ + in.draft) + d.waterplaneInertia / d.displacedVolume - kg;
  d.massProperties.mass = d.mass;
  d.massProperties.centreOfGravity = {0, 0, d.zG};
  const double i55 = d.mass * in.pitchRadiusOfGyration * in.pitchRadiusOfGyration;
  d.massProperties.inertiaAboutCentreOfGravity =
      Eigen::Vector3d(i55, i55, d.mass * in.yawRadiusOfGyration * in.yawRadiusOfGyration).asDiagonal();
  // 6. predictions
  const double k33 = in.useMooringStiffness ? in.mooringStiffness(2, 2) : 0.0;
  d.heavePeriod = 2 * M_PI * std::sqrt((d.mass + d.addedMass(2, 2)) / (d.hydrostaticStiffness(2, 2) + k33));
  const SurgePitchPeriods sp = surgePitchPeriods(d, kg, k);
  d.surgePeriod = sp.surge;
  d.pitchPeriod = sp.pitch;
  const Eigen::Matrix2d mm = surgePitchMass(d, d.zG);
  const double mooringPitch =
      in.useMooringStiffness ? in.mooringStiffness(4, 4) : k * in.fairleadZ * in.fairleadZ;
  d.pitchPeriodUncoupled = 2 * M_PI * std::sqrt(mm(1, 1) / (d.pitchStiffness + mooringPitch));
  // 7. yaw placeholder: the horizontal stiffness acting tangentially at the hull radius
  d.yawStiffness = in.useMooringStiffness ? in.mooringStiffness(5, 5) : k * r * r;
  d.yawPeriod = 2 * M_PI * std::sqrt(d.massProperties.inertiaAboutCentreOfGravity(2, 2) / d.yawStiffness);
  return d;
}

CoupledArcticSparDesign designArcticSparWithMooring(
    const ArcticSparInputs& hullInputs, const mooring::ArcticSparMooringDesignInputs& mooringInputs) {
  CoupledArcticSparDesign c;
  ArcticSparInputs hin = hullInputs;
  mooring::ArcticSparMooringDesignInputs min = mooringInputs;
  min.hullDiameter = hin.hullDiameter;
  min.draft = hin.draft;
  min.fairleadZ = hin.fairleadZ;
  min.fairleadRadius = 0.5 * hin.hullDiameter;
  min.waterDepth = hin.waterDepth;
  min.waterDensity = hin.water.density;
  min.gravity = hin.water.gravity;
  min.surgePeriod = hin.targetSurgePeriod;
  min.surgeAddedMassCoefficient = hin.addedMass.transverseCoefficient;
  double mass = designArcticSpar(hin).mass;  // stand-in estimate to start from
  for (c.iterations = 1; c.iterations <= 30; ++c.iterations) {
    min.hullMass = mass;
    c.mooring = mooring::designArcticSparMooring(min);
    hin.mooringVerticalLoad = c.mooring.verticalLoadOnHull;
    hin.useMooringStiffness = true;
    hin.mooringStiffness = c.mooring.stiffnessAtRest;
    c.hull = designArcticSpar(hin);
    const bool done = std::abs(c.hull.mass - mass) < 1e-9 * mass;
    mass = c.hull.mass;
    if (done) break;
  }
  return c;
}

std::string ArcticSparDesign::report() const {
  std::ostringstream s;
  s.precision(6);
  const auto& in = inputs;
  s << "Arctic Spar design calculation (docs/hydro.md)\n"
    << "  geometry: D = " << in.hullDiameter << " m, draft = " << in.draft << " m, cone " << in.coneAngleDeg
    << " deg from z = " << in.coneBottomZ << " to " << in.coneTopZ << " m (r = " << 0.5 * in.hullDiameter
    << " -> " << coneTopRadius << " m), waterline r = " << waterlineRadius << " m, deck z = " << in.deckZ
    << " m\n"
    << "  V = " << displacedVolume << " m^3, z_B = " << centreOfBuoyancyZ << " m, A_wp = " << waterplaneArea
    << " m^2, I_wp = " << waterplaneInertia << " m^4\n"
    << "  mooring vertical load F_v = " << in.mooringVerticalLoad << " N -> mass = rho V - F_v/g = " << mass
    << " kg\n"
    << "  added mass (" << (in.addedMassOverride ? "given: the radiation BEM at the pitch period" : "strip theory")
    << "): A11 = " << addedMass(0, 0) << " kg, A15 = " << addedMass(0, 4)
    << " kg m, A55 = " << addedMass(4, 4) << " kg m^2, A33 = " << addedMass(2, 2) << " kg\n"
    << "  pitch r_gyr = " << in.pitchRadiusOfGyration << " m (about CG) -> KG = " << kg << " m (zG = " << zG
    << " m), GM = " << gm << " m, C55 = " << pitchStiffness << " N m/rad\n"
    << (in.useMooringStiffness ? "  mooring 6x6 stiffness (14 lines): K11 = " : "  stand-in mooring: k = ")
    << springStiffness << " N/m at z = " << in.fairleadZ << " m; yaw r_gyr = " << in.yawRadiusOfGyration
    << " m, k_yaw = " << yawStiffness << " N m/rad\n"
    << "  linear periods: heave " << heavePeriod << " s (paper 24.7), pitch " << pitchPeriod << " s (target "
    << in.targetPitchPeriod << "; uncoupled about the reference " << pitchPeriodUncoupled << "), surge "
    << surgePeriod << " s (target " << in.targetSurgePeriod << "), yaw " << yawPeriod << " s\n";
  return s.str();
}

btx::HullBodyDef arcticSparHullDef(const ArcticSparDesign& d, const ice::Material* iceMaterial) {
  btx::HullBodyDef def;
  def.profile = d.profile;
  def.mass = d.massProperties;
  def.addedMassInfinite = d.addedMass;
  def.iceMaterial = iceMaterial;
  return def;
}

void addArcticSparLoads(btx::HullBody& hull, const ArcticSparDesign& d, const CoupledArcticSparDesign* coupled,
                        const SparLoadOptions& o) {
  const hydro::WaterProperties& water = d.inputs.water;
  if (o.nonlinearHydrostatics) {
    hull.addLoad(std::make_unique<hydro::NonlinearBuoyancy>(d.profile, water));
  } else {
    hydro::Vector6d f0 = hydro::Vector6d::Zero();
    f0(2) = water.density * water.gravity * d.displacedVolume;
    hull.addLoad(std::make_unique<hydro::LinearHydrostatics>(
        o.hydrostaticStiffness ? *o.hydrostaticStiffness : d.hydrostaticStiffness, f0));
  }
  hydro::MorisonOptions mo;
  mo.waterDensity = water.density;
  mo.dragCoefficient = o.dragCoefficient;
  mo.keelDragCoefficient = o.keelDragCoefficient;
  hull.addLoad(std::make_unique<hydro::MorisonDrag>(d.profile, mo));
  if (o.mooring != SparMooring::Spring) {
    if (!coupled) throw std::logic_error("addArcticSparLoads: the 14-line mooring needs the coupled design");
    // the 14-line system, lines on their equilibrium for the start pose
    requireRange("mooring-settle", o.mooringSettle, 0.0, true, 1e4, true);
    const auto model = o.mooring == SparMooring::Catenary ? mooring::MooringModel::QuasiStaticCatenary
                                                         : mooring::MooringModel::LumpedMass;
    hull.addLoad(mooring::makeArcticSparMooring(coupled->mooring, model, hull.state().pose, o.mooringSettle));
    return;
  }
  // mooring stand-in: vertical pull and horizontal spring at the fairlead level, yaw spring
  const Eigen::Vector3d fairlead(0, 0, d.inputs.fairleadZ);
  hull.addLoad(std::make_unique<hydro::ConstantForce>(Eigen::Vector3d(0, 0, -d.inputs.mooringVerticalLoad),
                                                      fairlead, "mooring-vertical-load"));
  hydro::LinearSpringOptions so;
  const double k = o.springStiffness > 0 ? o.springStiffness : d.springStiffness;
  so.stiffness = {k, k, 0};
  so.pointInHull = fairlead;
  so.yawStiffness = o.yawStiffness > 0 ? o.yawStiffness : d.yawStiffness;
  hull.addLoad(std::make_unique<hydro::LinearSpring>(so));
}

FloaterDefinition arcticSparFloaterDefinition(const CoupledArcticSparDesign& c, const std::filesystem::path& moordynFile) {
  const ArcticSparDesign& d = c.hull;
  FloaterDefinition f;
  f.name = "Arctic Spar";
  f.water = d.inputs.water;
  f.waterDepth = d.inputs.waterDepth;
  f.mass = d.massProperties;
  f.profile = d.profile;
  f.hydrodynamics = FloaterHydrodynamics::Bem;
  f.stripTheory = d.inputs.addedMass;
  // the panel and frequency settings of the study in docs/hydro.md section 13 (A33 within 0.7 % of the
  // extrapolated panel limit, B within 0.1 %); the lid removes the irregular frequencies, so the table goes on to
  // 4 rad/s (7.7 waterline panels to a wavelength; B within 0.3 % of 1-m panels), where B33 has fallen to half its
  // peak and the Kramers-Kronig share of the tail above in A(w_n) is 0.11 % for A33, 0.03 % or less for the others
  // (docs/hydro.md section 14)
  f.bemPanelSize = 2.0;
  f.bemWaterlinePanelSize = 0.5;
  f.bemFrequencyMin = 0.02;
  f.bemFrequencyMax = 4.0;
  f.bemFrequencyCount = 200;
  f.bemRemoveIrregularFrequencies = true;
  const SparLoadOptions loads;
  f.dragCoefficient = loads.dragCoefficient;
  f.keelDragCoefficient = kArcticSparKeelDragCoefficient;
  f.mooring = FloaterMooring::MoorDyn;
  f.moordynFile = std::filesystem::absolute(moordynFile);
  f.referencePeriods = {d.inputs.targetSurgePeriod, d.inputs.targetSurgePeriod, 24.7,
                        d.inputs.targetPitchPeriod, d.inputs.targetPitchPeriod, 0.0};
  f.referenceSource = "Jang & Kim 2021, Table 2 (sway and roll by symmetry; yaw not given)";
  return f;
}

hydro::Matrix6d bemAddedMass(const FloaterDefinition& f, double omega) {
  return hydro::AxisymmetricRadiationSolver(hydro::wettedMeridian(f.profile), bemOptions(f)).solve({omega}).addedMass.front();
}

void writeArcticSparFloater(const std::filesystem::path& dir, const ArcticSparInputs& hullInputs,
                            const mooring::ArcticSparMooringDesignInputs& mooringInputs) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path moordyn = dir / "arctic_spar_mooring.dat";
  // KG for the paper's pitch period with the file's own hydrodynamics: the design with strip theory gives
  // the profile (which does not depend on the added mass), its BEM gives A(w) at the target pitch
  // frequency, and the design is solved again with that A (strip theory's A55 is 17 % larger, and with it
  // the BEM pitch period was 37.6 s instead of 39 s)
  const CoupledArcticSparDesign stripDesign = designArcticSparWithMooring(hullInputs, mooringInputs);
  ArcticSparInputs bemInputs = hullInputs;
  bemInputs.addedMassOverride =
      bemAddedMass(arcticSparFloaterDefinition(stripDesign, moordyn), 2 * M_PI / hullInputs.targetPitchPeriod);
  const CoupledArcticSparDesign c = designArcticSparWithMooring(bemInputs, mooringInputs);
  {
    std::ofstream out(moordyn);
    if (!out) throw ParameterError("cannot write '" + moordyn.string() + "'");
    mooring::writeMoorDyn(c.mooring.config, out,
                          "IceBond reference Arctic Spar: 14-line chain mooring (mooring/arctic_spar_mooring.h, "
                          "written by `icebond floater write-arctic-spar`)");
  }
  writeFloaterFile(arcticSparFloaterDefinition(c, moordyn), dir / "arctic_spar.ini",
                   "IceBond floater definition: the reference Arctic Spar (DESIGN.md section 6).\n"
                   "Written by `icebond floater write-arctic-spar DIR` from the design calculation in\n"
                   "floater/arctic_spar.h (docs/hydro.md, docs/mooring.md); docs/floaters.md describes every key.\n"
                   "Hull frame: origin on the axis at still water, z up. SI units.\n"
                   "Hydrodynamics: the radiation BEM of the profile (docs/hydro.md section 13), computed at set-up.\n"
                   "keel-drag-coefficient: axial drag of a cylinder moving along its axis, l/d = 5.67 (Matthews,\n"
                   "Aeronautical Engineer's Data Book, Fig. 5.13(b); floater/arctic_spar.h, docs/hydro.md section 6).");
}

}  // namespace icebond::scenes
