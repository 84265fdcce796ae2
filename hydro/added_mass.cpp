#include "hydro/added_mass.h"

#include <cmath>

#include "common/validation.h"

namespace icebond::hydro {

void StripTheoryOptions::validate() const {
  requireRange("added-mass-coefficient", transverseCoefficient, 0.0, true, 10.0, true);
  requireRange("keel-added-mass-coefficient", keelDiscCoefficient, 0.0, true, 10.0, true);
}

Matrix6d stripTheoryAddedMass(const HullProfile& profile, double rho, const StripTheoryOptions& o) {
  o.validate();
  requirePositive("water-density", rho);
  const double ca = o.transverseCoefficient * rho;
  const double m0 = ca * profile.areaMoment(0, 0.0);
  const double m1 = ca * profile.areaMoment(1, 0.0);
  const double m2 = ca * profile.areaMoment(2, 0.0);
  Matrix6d a = Matrix6d::Zero();
  a(0, 0) = a(1, 1) = m0;
  a(0, 4) = a(4, 0) = m1;
  a(1, 3) = a(3, 1) = -m1;
  a(3, 3) = a(4, 4) = m2;
  if (profile.bottom() < 0.0) {
    const double d = 2.0 * profile.radiusAt(profile.bottom());
    a(2, 2) = o.keelDiscCoefficient * rho * d * d * d / 3.0;
  }
  return a;
}

}  // namespace icebond::hydro
