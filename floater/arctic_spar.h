#pragma once
// IceBond's reference Arctic Spar (DESIGN.md section 6): the paper (Jang & Kim 2021, Table 2) gives
// only the hull form (round, 40 deg downward-breaking cone at the waterline) and the natural periods
// surge 272.3 s, heave 24.7 s, pitch 39.0 s. The particulars are produced here by a design
// calculation in code (docs/hydro.md, "Arctic Spar design calculation"):
//  1. profile: cylinder D from the keel to the cone, cone widening upwards at the given angle, upper
//     cylinder to the deck;
//  2. displaced volume V, centre of buoyancy z_B, waterplane A_wp and I_wp from the profile;
//  3. mass from the draft and the mooring's vertical load: m = rho V - F_v / g (floats at the draft);
//  4. added mass by strip theory (Ca per strip, keel disc rho D^3/3), no radiation damping;
//  5. KG and the mooring stand-in's horizontal stiffness k (at the fairlead level) solved together so
//     that the coupled surge–pitch eigenproblem
//        det(-w^2 [[m + A11, m zG + A15], [m zG + A15, m (r55^2 + zG^2) + A55]] + [[k, k zf], [k zf, C55 + k
//        zf^2]]) = 0, C55 = rho g (I_wp + V z_B) - m g zG - zf F_v
//     has the paper's surge and pitch periods (pitch radius of gyration r55 about the CG chosen);
//  6. the heave period 2 pi sqrt((m + A33)/(rho g A_wp)) is then a prediction, not a target;
//  7. yaw radius of gyration chosen (see yawRadiusOfGyration) and a yaw spring k R_f^2 as a placeholder.
#include <filesystem>
#include <optional>
#include <string>

#include "bullet_ext/hull_body.h"
#include "hydro/added_mass.h"
#include "hydro/hull_dynamics.h"
#include "hydro/hull_profile.h"
#include "hydro/hydrostatics.h"
#include "mooring/arctic_spar_mooring.h"
#include "floater/floater.h"

namespace icebond::scenes {

struct ArcticSparInputs {
  hydro::WaterProperties water;  // rho, g
  double waterDepth = 320.0;     // [m]
  double hullDiameter = 36.0;    // lower cylinder D [m]
  double draft = 204.0;          // keel depth below still water [m]
  double coneBottomZ = -3.0;     // cone starts (r = D/2) [m]
  double coneTopZ = 4.0;         // cone ends [m]
  double coneAngleDeg = 40.0;    // cone surface from the horizontal [deg]
  double deckZ = 20.0;           // top of the upper cylinder [m]
  // the mooring's pull on the hull at rest, downwards, summed over the 14 lines; assumption until
  // the mooring design supplies it: 14 x 1.75 MN (about 2.5 MN pretension at ~45 deg at the fairlead)
  double mooringVerticalLoad = 2.45e7;  // [N]
  double fairleadZ = -70.0;             // fairlead level [m]
  double pitchRadiusOfGyration = 61.0;  // about the CG, also roll [m]
  // yaw: between a solid cylinder (D/(2 sqrt 2) = 12.7 m) and a thin shell at the hull radius (18 m),
  // for a hull whose steel sits on the shell and whose ballast fills the keel tanks
  double yawRadiusOfGyration = 15.0;    // [m]
  double targetSurgePeriod = 272.3;     // Table 2 [s]
  double targetPitchPeriod = 39.0;      // Table 2 [s]
  hydro::StripTheoryOptions addedMass;  // Ca = 1, keel disc coefficient 1
  // When set, the added mass of steps 4-6 instead of strip theory: the floater file's radiation BEM A(w)
  // at the target pitch frequency (writeArcticSparFloater), so that the file's own hydrodynamics give
  // the paper's pitch period. Unset (floater=design): strip theory.
  std::optional<hydro::Matrix6d> addedMassOverride;
  // When set, the mooring's own 6x6 stiffness at rest replaces the stand-in (spring k at the fairlead
  // and the vertical-load moment -z_f F_v) in step 5; the surge period is then the mooring's, only KG
  // is solved for the pitch period, and the heave prediction includes the mooring's K33.
  bool useMooringStiffness = false;
  hydro::Matrix6d mooringStiffness = hydro::Matrix6d::Zero();  // [N/m, N, N m/rad]
  void validate() const;
};

struct ArcticSparDesign {
  ArcticSparInputs inputs;
  hydro::HullProfile profile;
  double waterlineRadius = 0.0;    // [m]
  double coneTopRadius = 0.0;      // [m]
  double displacedVolume = 0.0;    // V [m^3]
  double centreOfBuoyancyZ = 0.0;  // z_B [m]
  double waterplaneArea = 0.0;     // [m^2]
  double waterplaneInertia = 0.0;  // [m^4]
  double mass = 0.0;               // [kg]
  double kg = 0.0;                 // CG above the keel [m]
  double zG = 0.0;                 // CG height (reference point at still water) [m]
  double gm = 0.0;                 // metacentric height KB + BM - KG [m]
  hydro::HullMassProperties massProperties;
  hydro::Matrix6d addedMass = hydro::Matrix6d::Zero();  // strip theory's A_inf, or inputs.addedMassOverride [SI]
  hydro::Matrix6d hydrostaticStiffness = hydro::Matrix6d::Zero();  // buoyancy only [SI]
  double pitchStiffness = 0.0;   // C55 incl. weight and mooring vertical load [N m/rad]
  double springStiffness = 0.0;  // horizontal stand-in mooring stiffness at the fairlead [N/m]
  double yawStiffness = 0.0;     // stand-in yaw spring [N m/rad]
  // predictions of the linear model
  double heavePeriod = 0.0;           // [s]
  double surgePeriod = 0.0;           // coupled surge mode [s]
  double pitchPeriod = 0.0;           // coupled pitch mode [s]
  double pitchPeriodUncoupled = 0.0;  // pitch alone about the reference point [s]
  double yawPeriod = 0.0;             // [s]
  int iterations = 0;
  std::string report() const;
};

ArcticSparDesign designArcticSpar(const ArcticSparInputs& inputs = {});

// Hull and mooring designed together (mooring/arctic_spar_mooring.h): the mooring design takes the
// hull mass and returns its vertical load and 6x6 stiffness at rest, which the hull design takes back
// (mass = rho V - F_v / g, KG for the pitch period with the mooring's stiffness); iterated until the
// mass changes by less than 1e-9 of itself.
struct CoupledArcticSparDesign {
  ArcticSparDesign hull;
  mooring::ArcticSparMooringDesign mooring;
  int iterations = 0;
};
CoupledArcticSparDesign designArcticSparWithMooring(
    const ArcticSparInputs& hullInputs = {},
    const mooring::ArcticSparMooringDesignInputs& mooringInputs = {});

// Linear 2-DOF surge–pitch periods (surge mode, pitch mode) [s] for a given KG and spring stiffness.
struct SurgePitchPeriods {
  double surge = 0.0, pitch = 0.0;
};
SurgePitchPeriods surgePitchPeriods(const ArcticSparDesign& design, double kg, double springStiffness);

// How the spar's loads are modelled when it is put in a world (free-decay, spar-ice).
enum class SparMooring { Spring, Catenary, LumpedMass };
struct SparLoadOptions {
  bool nonlinearHydrostatics = false;     // exact submerged volume instead of the linear matrix
  const hydro::Matrix6d* hydrostaticStiffness = nullptr;  // linear C (null: the design's strip estimate)
  double dragCoefficient = 1.0;           // Morison Cd of the hull strips [-]
  double keelDragCoefficient = 0.0;       // axial Cd of the keel disc [-]
  SparMooring mooring = SparMooring::Catenary;
  double mooringSettle = 60.0;            // lumped-mass lines relax this long at the start pose [s]
  double springStiffness = 0.0;           // stand-in horizontal stiffness [N/m]; 0: from the design
  double yawStiffness = 0.0;              // stand-in yaw stiffness [N m/rad]; 0: from the design
};

// The hull body definition of a design: profile, rigid-body mass, A_inf (strip theory).
btx::HullBodyDef arcticSparHullDef(const ArcticSparDesign& design, const ice::Material* iceMaterial);

// Adds hydrostatics, Morison drag and the mooring (the 14-line system of `coupled`, or the linear
// stand-in: constant vertical pull and a spring at the fairlead level) to the spar's hull body.
// `coupled` is required unless options.mooring is Spring.
void addArcticSparLoads(btx::HullBody& hull, const ArcticSparDesign& design,
                        const CoupledArcticSparDesign* coupled, const SparLoadOptions& options);

// Heave (axial) drag coefficient of the Arctic Spar's keel disc, F = -1/2 rho Cd A_keel |w| w
// (hydro/morison_drag.h, A_keel = pi 18^2 m^2): the steady-flow drag coefficient of a circular cylinder moving
// along its axis, 0.87 at l/d = 4 and 0.99 at l/d = 7 on the area pi d^2/4 (C. Matthews, Aeronautical
// Engineer's Data Book, Butterworth-Heinemann, section 5 "Basic fluid mechanics", Fig. 5.13(b), "Cylinder
// (flow direction)"), interpolated linearly to the spar's wetted l/d = 204/36 = 5.67 (0.937) and rounded to
// the table's two digits. The limits of that choice (steady flow, both ends wet, KC ~ 0.35 in a 2-m heave
// decay) are in docs/hydro.md section 6. The built-in design (floater=design) keeps SparLoadOptions' 0.
inline constexpr double kArcticSparKeelDragCoefficient = 0.94;

// The coupled design as a floater definition (floater/floater.h): its mass properties, profile, the
// radiation BEM of the profile (hydrodynamics.model = bem: 2-m panels, the lid that removes the irregular
// frequencies, 200 frequencies 0.02-4 rad/s), strip Morison drag of SparLoadOptions' default, the keel drag
// above, the paper's Table 2 periods, and its 14-line mooring as the MoorDyn file `moordynFile` (written by
// writeArcticSparFloater). The strip-theory coefficients of the design stay in the definition (unused by bem).
FloaterDefinition arcticSparFloaterDefinition(const CoupledArcticSparDesign& design,
                                              const std::filesystem::path& moordynFile);
// A(w) about (0,0,0) of a definition's profile by the radiation BEM with the definition's water, depth,
// panel sizes and lid (bemOptions), at one frequency [kg, kg m, kg m^2].
hydro::Matrix6d bemAddedMass(const FloaterDefinition& definition, double omega);
// Writes DIR/arctic_spar.ini and DIR/arctic_spar_mooring.dat for the design of these inputs, KG solved with
// the file's BEM A(w) at the target pitch frequency (the shipped files in floaters/arctic_spar are this
// function's output for the defaults).
void writeArcticSparFloater(const std::filesystem::path& dir, const ArcticSparInputs& hullInputs = {},
                            const mooring::ArcticSparMooringDesignInputs& mooringInputs = {});

}  // namespace icebond::scenes
