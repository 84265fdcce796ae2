#pragma once
// The 14-line spread mooring of IceBond's reference Arctic Spar (DESIGN.md section 6), designed by
// a documented calculation rather than hidden constants (docs/mooring.md, "Design of the Arctic
// Spar mooring"):
//   targets  (1) surge period T = 2 pi sqrt((M + A11) / K11) = 272.3 s at rest, i.e. the surge
//                stiffness of the mooring K11 = (M + A11) (2 pi / T)^2, A11 = Ca rho pi R^2 draft;
//            (2) line-8 top tension 3.33 MN (Jang & Kim 2021, Table 3 mean) at the mean offset under
//                the mean ice load in +x;
//   make-up  studless chain, nominal diameter d: mass 19.9e3 d^2 kg/m, EA 0.854e11 d^2 N, volume-
//            equivalent (hydrodynamic) diameter 1.8 d; the same chain from anchor to fairlead;
//   geometry fairleads at r = 18 m, z = -70 m, 14 lines 360/14 deg apart, line 1 at +x, anchors on
//            the seabed; each line keeps groundedLengthAtRest on the seabed at rest;
//   unknowns d and the horizontal pretension H0, solved by Newton's method on the two targets with
//            every tension and stiffness taken from the elastic catenary (Jonkman 2007); the line
//            length and anchor radius follow from the catenary of H0.
#include <memory>
#include <string>

#include "mooring/mooring_system.h"

namespace icebond::mooring {

struct ArcticSparMooringDesignInputs {
  // hull (values of the hull design; see the hull engineer's docs)
  double hullMass = 2.11e8;                   // [kg]
  double hullDiameter = 36.0;                 // lower cylinder [m]
  double draft = 204.0;                       // [m]
  double surgeAddedMassCoefficient = 1.0;     // strip theory Ca [-]
  double surgeAddedMassOverride = 0.0;        // A11 from the hull model [kg] (0: Ca rho pi R^2 draft)
  // environment
  double waterDepth = 320.0;                  // [m]
  double waterDensity = 1025.0;               // [kg/m^3]
  double gravity = 9.81;                      // [m/s^2]
  // layout
  int lineCount = 14;
  double fairleadRadius = 18.0;               // [m]
  double fairleadZ = -70.0;                   // [m]
  double groundedLengthAtRest = 300.0;        // chain on the seabed at rest, every line [m]
  int segmentCount = 80;                      // lumped-mass segments per line (8.6 m each) [-]
  // targets
  double surgePeriod = 272.3;                 // [s]
  double line8TensionTarget = 3.33e6;         // at the mean offset [N]
  double meanIceLoad = 1.5e6;                 // along +x, applied at the reference point [N]
  // chain hydrodynamic coefficients on the volume-equivalent diameter 1.8 d
  double normalDragCoefficient = 1.333;       // 2.4 on d  [-]
  double tangentialDragCoefficient = 0.064;   // 1.15 on d, per pi * 1.8 d [-] (0.203 on 1.8 d, /pi)
  double normalAddedMassCoefficient = 1.0;    // [-]
  double tangentialAddedMassCoefficient = 0.5;// [-]
  double internalDampingRatio = 0.8;          // MoorDyn -zeta [-]
  // Optional surge-pitch coupling (from the hull design; all zero: not evaluated). With them the
  // design reports the coupled surge and pitch periods of det(K - w^2 M) = 0 about the reference
  // point, M = [[m + A11, m zG + A15], [m zG + A15, m (r55^2 + zG^2) + A55]],
  // K = [[K11, K15], [K51, C55 + K55]] with the mooring's own K11, K15, K55; and, if
  // targetCoupledSurgePeriod, hits surgePeriod with the coupled surge mode instead of M + A11 alone.
  double hullCentreOfGravityZ = 0.0;          // zG below still water [m] (0: no coupling data)
  double pitchRadiusOfGyration = 0.0;         // about the CG [m]
  double surgePitchAddedMass = 0.0;           // A15 about the reference point [kg m]
  double pitchAddedMass = 0.0;                // A55 about the reference point [kg m^2]
  double hullPitchStiffness = 0.0;            // C55 of buoyancy and weight, without the mooring [N m/rad]
  bool targetCoupledSurgePeriod = false;

  void validate() const;
  double surgeAddedMass() const;              // A11 = Ca rho pi R^2 draft, or the override [kg]
  double surgeStiffnessTarget() const;        // (M + A11)(2 pi / T)^2 [N/m]
  bool hasCouplingData() const { return hullCentreOfGravityZ != 0.0 && pitchRadiusOfGyration > 0.0; }
};

struct ArcticSparMooringDesign {
  ArcticSparMooringDesignInputs inputs;
  double chainNominalDiameter = 0.0;          // d [m]
  LineProperties chain;                       // the line type (volume-equivalent diameter 1.8 d)
  double unstretchedLength = 0.0;             // every line [m]
  double anchorRadius = 0.0;                  // anchors at this horizontal radius [m]
  double horizontalPretension = 0.0;          // H0 per line at rest [N]
  double pretension = 0.0;                    // top tension per line at rest [N]
  double verticalLoadOnHull = 0.0;            // sum of fairlead V at rest (downwards) [N]
  double surgeStiffness = 0.0;                // K11 at rest [N/m]
  double surgeStiffnessTarget = 0.0;          // [N/m]
  double surgePeriodEstimate = 0.0;           // 2 pi sqrt((M + A11)/K11) [s]
  double meanOffset = 0.0;                    // surge where the mooring balances the mean ice load [m]
  double line8TensionAtMeanOffset = 0.0;      // [N]
  double line1TensionAtMeanOffset = 0.0;      // the down-drift line [N]
  double groundedLengthLine8AtMeanOffset = 0.0;  // [m]
  Matrix6d stiffnessAtRest = Matrix6d::Zero();   // 6x6 at rest [N/m, N, N m/rad]
  double coupledSurgePeriod = 0.0;            // surge-pitch eigenproblem (0: no coupling data) [s]
  double coupledPitchPeriod = 0.0;            // [s]
  int newtonIterations = 0;
  MooringSystemConfig config;                 // lumped-mass model, fairleads in the hull frame

  std::string report() const;                 // the numbers above, readable
};

ArcticSparMooringDesign designArcticSparMooring(const ArcticSparMooringDesignInputs& inputs = {});

// The designed mooring as a hull load: lines placed on their catenaries for the hull at `pose`;
// lumped-mass lines are then relaxed for settleDuration seconds with settling damping 0.5 1/s so
// that they start at their own discrete equilibrium (no start-up transient).
std::unique_ptr<MooringSystem> makeArcticSparMooring(const ArcticSparMooringDesign& design,
                                                     MooringModel model = MooringModel::LumpedMass,
                                                     const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity(),
                                                     double settleDuration = 60.0);

// Coupled surge and pitch periods {surge, pitch} for mooring stiffness K11, K15 (= K51), K55 [s].
Eigen::Vector2d surgePitchPeriods(const ArcticSparMooringDesignInputs& inputs, double k11, double k15, double k55);

// Studless chain of nominal diameter d [m] with the inputs' coefficients.
LineProperties studlessChain(double nominalDiameter, const ArcticSparMooringDesignInputs& inputs);

}  // namespace icebond::mooring
