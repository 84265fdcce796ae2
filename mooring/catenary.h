#pragma once
// The analytic elastic catenary with seabed contact and seabed friction, as used by MAP and FAST:
// J. M. Jonkman, "Dynamics modeling and loads analysis of an offshore floating wind turbine",
// NREL/TP-500-41958, 2007, section 4.2 (Eqs. 4-1..4-2 for a fully suspended line and 4-3..4-4 for a
// line resting partly on the seabed, friction coefficient C_B). The line runs in a vertical plane
// from its anchor (s = 0) to its fairlead (s = L); the fairlead is horizontalSpan away and
// verticalSpan above the anchor.
//
// Sign conventions: H > 0 is the horizontal force the line pulls the fairlead with, towards the
// anchor; V > 0 is the vertical force it pulls the fairlead with, downwards.
#include <Eigen/Dense>
#include <vector>

namespace icebond::mooring {

struct CatenaryLine {
  double unstretchedLength = 100.0;        // L [m]
  double submergedWeightPerLength = 100.0; // w [N/m] (> 0)
  double axialStiffness = 1.0e8;           // EA [N]
  double seabedFrictionCoefficient = 0.0;  // C_B [-]
  // The anchor lies on a seabed that extends under the line (the contact equations apply when
  // V < w L); otherwise the line may hang below its anchor and only Eqs. 4-1..4-2 are used.
  bool anchorOnSeabed = true;
  double maximumStrain = 0.1;              // largest accepted strain (too-short check) [-]

  void validate() const;
};

struct CatenarySolution {
  double horizontalForce = 0.0;         // H at the fairlead [N]
  double verticalForce = 0.0;           // V at the fairlead [N]
  double anchorHorizontalForce = 0.0;   // H_A [N]
  double anchorVerticalForce = 0.0;     // V_A (> 0: the line pulls the anchor up) [N]
  double groundedLength = 0.0;          // unstretched length lying on the seabed, L_B [m]
  int iterations = 0;
  double topTension() const;            // sqrt(H^2 + V^2) [N]
};

// Fairlead spans (x_F, z_F) for given fairlead forces (H, V): Jonkman's closed-form equations.
Eigen::Vector2d catenarySpans(const CatenaryLine& line, double horizontalForce, double verticalForce);
// Their partial derivatives d(x_F, z_F)/d(H, V), analytic.
Eigen::Matrix2d catenarySpanJacobian(const CatenaryLine& line, double horizontalForce, double verticalForce);

// Solves the spans equations for H and V by Newton's method (initial guess of Peyrot & Goulois
// 1979, as in FAST). Throws ParameterError for bad input (a line too short to span the distance,
// a fairlead not above the anchor, non-positive spans) and std::runtime_error if it fails to converge.
CatenarySolution solveCatenary(const CatenaryLine& line, double horizontalSpan, double verticalSpan);

// Stiffness of the fairlead forces with respect to the fairlead spans, d(H, V)/d(x_F, z_F) [N/m]:
// the inverse of the span Jacobian at the solution.
Eigen::Matrix2d catenaryForceJacobian(const CatenaryLine& line, const CatenarySolution& solution);

// Line shape: horizontal distance from the anchor x(s) and height above the anchor z(s) at the
// unstretched arc lengths s (0 <= s <= L), integrated piecewise (grounded part with friction,
// suspended part); the end point reproduces the spans. Also the tension T(s) [N] if requested.
void catenaryShape(const CatenaryLine& line, const CatenarySolution& solution, const std::vector<double>& arcLengths,
                   std::vector<double>& horizontal, std::vector<double>& vertical,
                   std::vector<double>* tension = nullptr);

}  // namespace icebond::mooring
