#include "mooring/line_properties.h"

#include <cmath>

#include "common/validation.h"

namespace icebond::mooring {

void LineProperties::validate() const {
  const std::string p = "line type '" + name + "' ";
  requirePositive(p + "diameter [m]", diameter);
  requirePositive(p + "massPerLength [kg/m]", massPerLength);
  requirePositive(p + "axialStiffness EA [N]", axialStiffness);
  requireNonNegative(p + "internalDamping BA [N s]", internalDamping);
  requireRange(p + "internalDampingRatio [-]", internalDampingRatio, 0.0, true, 10.0, true);
  requireRange(p + "normalDragCoefficient [-]", normalDragCoefficient, 0.0, true, 100.0, true);
  requireRange(p + "tangentialDragCoefficient [-]", tangentialDragCoefficient, 0.0, true, 100.0, true);
  requireRange(p + "normalAddedMassCoefficient [-]", normalAddedMassCoefficient, 0.0, true, 100.0, true);
  requireRange(p + "tangentialAddedMassCoefficient [-]", tangentialAddedMassCoefficient, 0.0, true, 100.0, true);
  requireRange(p + "maximumStrain [-]", maximumStrain, 0.0, false, 10.0, true);
}

double LineProperties::crossSectionArea() const { return M_PI / 4.0 * diameter * diameter; }

double LineProperties::submergedWeightPerLength(double waterDensity, double gravity) const {
  return (massPerLength - waterDensity * crossSectionArea()) * gravity;
}

double LineProperties::effectiveInternalDamping(double segmentLength) const {
  if (internalDampingRatio > 0.0)
    return internalDampingRatio * segmentLength * std::sqrt(axialStiffness * massPerLength);
  return internalDamping;
}

void MooringEnvironment::validate() const {
  requirePositive("waterDepth [m]", waterDepth);
  requirePositive("waterDensity [kg/m^3]", waterDensity);
  requireRange("gravity [m/s^2]", gravity, 0.0, true, 100.0, true);
  requireRange("currentVelocityX [m/s]", currentVelocityX, -20.0, true, 20.0, true);
  requireRange("currentVelocityY [m/s]", currentVelocityY, -20.0, true, 20.0, true);
  requirePositive("seabedStiffness [Pa/m]", seabedStiffness);
  requireNonNegative("seabedDamping [Pa s/m]", seabedDamping);
  requireRange("seabedFrictionCoefficient [-]", seabedFrictionCoefficient, 0.0, true, 10.0, true);
  requirePositive("seabedTangentialStiffness [Pa/m]", seabedTangentialStiffness);
  requirePositive("frictionDamping [N s/m]", frictionDamping);
  requireRange("staticDynamicFrictionScale [-]", staticDynamicFrictionScale, 0.0, false, 100.0, true);
}

}  // namespace icebond::mooring
