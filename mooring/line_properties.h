#pragma once
// Mooring line properties and the environment the lines live in (water, gravity, flat seabed).
// Units SI; z up, z = 0 still water, seabed at z = -waterDepth (DESIGN.md sections 4-5).
// Coefficients follow MoorDyn v2 (Hall & Goupee 2015, Ocean Eng. 104:590-603): one volume-equivalent
// diameter for weight, added mass and drag; tangential drag on the surface pi d l.
#include <string>

namespace icebond::mooring {

// How seabed friction is modelled on grounded nodes (docs/mooring.md, "Seabed contact").
enum class SeabedFrictionModel {
  // Coulomb friction with a tangential stick spring per grounded node (elastic-plastic, as the
  // tangential spring of a DEM contact): the node stays put (up to a small elastic creep) while
  // the pull stays below mu * normal force and slides at mu * normal force above it. Default.
  StickSlip,
  // MoorDyn v2's saturated damping: F = -min(mu * frictionDamping * |v|, mu * N) v/|v| per node. A
  // line under a steady pull below mu * N creeps at |v| = pull / (nodes * mu * frictionDamping): it never sticks.
  MoorDynSaturatedDamping,
};

// Properties of one line type (per unit unstretched length).
struct LineProperties {
  std::string name = "chain";
  double diameter = 0.1;                       // volume-equivalent diameter [m]
  double massPerLength = 150.0;                // dry mass per unstretched length [kg/m]
  double axialStiffness = 1.0e8;               // EA [N]
  // Internal (axial) damping BA: damping force = BA * strain rate [N s]. If dampingRatio > 0 it
  // overrides BA with MoorDyn's automatic value BA = dampingRatio * l_seg * sqrt(EA * massPerLength).
  double internalDamping = 0.0;                // BA [N s]
  double internalDampingRatio = 0.0;           // MoorDyn's "-zeta" input [-] (0: use internalDamping)
  double normalDragCoefficient = 1.2;          // on d * l [-]
  double tangentialDragCoefficient = 0.05;     // on pi * d * l [-]
  double normalAddedMassCoefficient = 1.0;     // on rho * pi d^2/4 * l [-]
  double tangentialAddedMassCoefficient = 0.0; // on rho * pi d^2/4 * l [-]
  // Largest static strain the catenary accepts; a line that would need more to span its anchor and
  // fairlead is reported as too short [-].
  double maximumStrain = 0.1;

  // Throws icebond::ParameterError naming the field, its value and the allowed range.
  void validate() const;
  double crossSectionArea() const;                       // pi d^2 / 4 [m^2]
  double submergedWeightPerLength(double waterDensity, double gravity) const;  // (m - rho A) g [N/m]
  // BA actually used for a segment of unstretched length segmentLength [N s].
  double effectiveInternalDamping(double segmentLength) const;
};

// Water, gravity and the flat seabed.
struct MooringEnvironment {
  double waterDepth = 320.0;           // seabed at z = -waterDepth [m]
  double waterDensity = 1025.0;        // [kg/m^3]
  double gravity = 9.81;               // [m/s^2]
  double currentVelocityX = 0.0;       // uniform current [m/s]
  double currentVelocityY = 0.0;       // [m/s]
  // Seabed contact per unit contact area d * l (MoorDyn's kBot and cBot).
  double seabedStiffness = 3.0e6;      // [Pa/m]
  double seabedDamping = 3.0e5;        // [Pa s/m]
  double seabedFrictionCoefficient = 0.0;  // Coulomb mu [-] (0: frictionless)
  SeabedFrictionModel frictionModel = SeabedFrictionModel::StickSlip;
  // StickSlip: tangential stick-spring stiffness per unit contact area [Pa/m].
  double seabedTangentialStiffness = 3.0e6;
  // MoorDynSaturatedDamping: MoorDyn's FricDamp, a damper per node whatever its length, scaled
  // by mu (force = mu * frictionDamping * |v|) [N s/m], and StatDynFricScale [-].
  double frictionDamping = 200.0;
  double staticDynamicFrictionScale = 1.0;

  void validate() const;
  double seabedLevel() const { return -waterDepth; }  // [m]
};

}  // namespace icebond::mooring
