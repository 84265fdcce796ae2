#pragma once
// Built-in added-mass estimate for a slender axisymmetric hull when no WAMIT file is given
// (DESIGN.md section 6: "strip-theory added mass (Ca = 1, keel disc A33 ~ rho D^3/3)").
// Strip theory (Newman 1977, sec. 4.13 and 7.5; Faltinsen 1990, sec. 4.2): a strip at height z of
// the submerged hull has transverse added mass a(z) = Ca rho pi r(z)^2 per metre; a rigid motion
// moves it by x1 + z x5 (surge) and x2 - z x4 (sway), so
//   A11 = A22 = int a dz,  A15 = A51 = int a z dz,  A24 = A42 = -int a z dz,  A44 = A55 = int a z^2 dz.
// Heave: the keel is a flat disc of diameter D; a disc in unbounded fluid has A33 = (8/3) rho a^3 =
// rho D^3/3 (Newman 1977, table 4.2). No yaw added mass (axisymmetric, inviscid), no radiation damping.
#include "hydro/hull_load.h"
#include "hydro/hull_profile.h"

namespace icebond::hydro {

struct StripTheoryOptions {
  double transverseCoefficient = 1.0;  // Ca of a circular strip [-]
  double keelDiscCoefficient = 1.0;    // multiplier on the disc heave added mass rho D^3/3 [-]
  void validate() const;
};

// A_inf estimate about the reference point (0,0,0 at rest; water plane z = 0), SI units.
Matrix6d stripTheoryAddedMass(const HullProfile& profile, double waterDensity,
                              const StripTheoryOptions& options = {});

}  // namespace icebond::hydro
