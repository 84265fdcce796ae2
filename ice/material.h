#pragma once
// Contact materials of ice particles and of the bodies they touch.
#include <string>

namespace icebond::ice {

// The smallest coefficient of restitution a material takes. Below it the damped Hertz contact of
// exact-hertz restitution hardly ends: at e = 0.01, 0.005, 0.002 it lasts 5.7, 8.4 and 14.4 undamped
// Hertz durations (impact scene, measured 2026-12-25), at 0.001 more than the 20 the impact check
// allows, and near 1e-6 the restitution ODE itself does not end.
constexpr double kMinRestitution = 0.002;

// Elastic and frictional properties of one material (ice, steel, seabed...).
struct Material {
  std::string name = "ice";
  double youngsModulus = 4.0e9;  // [Pa]
  double poissonRatio = 0.3;     // [-]
  double density = 900.0;        // [kg/m^3] (particles only; bodies carry their own mass)
  double restitution = 0.1;      // [-] normal coefficient of restitution with a like material
  double friction = 0.3;         // [-] Coulomb coefficient with a like material

  // Throws std::invalid_argument naming the field, its value and the allowed range.
  void validate() const;
};

// The default ice of DESIGN.md section 4 and the default structure (steel) material.
Material defaultIce();
Material defaultSteel();

// How the damping ratio beta is derived from the restitution coefficient e.
enum class RestitutionModel {
  // beta chosen so that the Hertz contact with sqrt(Sn m*) damping really rebounds with e
  // (solved once on the non-dimensional contact ODE; see docs/contact.md). Default.
  ExactHertz,
  // beta = ln e / sqrt(ln^2 e + pi^2), the closed form of the seed paper and LIGGGHTS; it is exact
  // only for a linear spring: for e = 0.1 the Hertz contact rebounds with e = 0.25.
  LinearSpringClosedForm,
  // LIGGGHTS' defaults (pair_style gran model hertz tangential history, limitForce off): the closed-form
  // beta, and the damped normal force may turn attractive at the end of a contact (it is not clipped at
  // zero); an input e = 0.1 then rebounds at about 0.1. Its tangential rule too (TangentialLaw::
  // LiggghtsSpringCap): the spring force alone meets the Coulomb cap, and a sliding contact is not
  // damped (docs/contact.md). For reproducing LIGGGHTS: oblique impacts agree with it to 1e-8.
  LiggghtsUnclipped,
};

// Damping ratio beta (< 0 for e < 1) for a restitution coefficient e in (0, 1].
double dampingRatioFromRestitution(double e, RestitutionModel model);

// Restitution of the Hertz contact with damping ratio beta (integrates the non-dimensional ODE).
double hertzRestitutionFromDampingRatio(double beta);

}  // namespace icebond::ice
