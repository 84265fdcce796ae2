#pragma once
#include <ostream>
// Scene `impact`: two equal ice spheres head-on, or one sphere dropped on a plane. Measures the
// contact duration (vs Hertz theory) and the rebound restitution (vs the input e). The same
// function serves the CLI scene and the tests.
#include <string>

#include "ice/material.h"

namespace icebond::scenes {

struct ImpactSetup {
  bool sphereOnPlane = false;
  double radius = 0.38;          // [m]
  double approachSpeed = 1.0;    // relative normal speed at first touch [m/s]
  double timeStep = 1e-5;        // [s]
  double gravity = 0.0;          // [m/s^2] (0: pure impact)
  ice::Material sphere = ice::defaultIce();
  ice::Material plane = ice::defaultIce();  // sphere-on-plane only
  ice::RestitutionModel restitutionModel = ice::RestitutionModel::ExactHertz;
  double tangentialSpeed = 0.0;  // relative tangential speed [m/s] (oblique impact)
  std::ostream* log = nullptr;   // warnings (a dt above the advice)
};

struct ImpactResult {
  double contactDuration = 0.0;        // measured, overlap > 0 [s]
  double hertzContactDuration = 0.0;   // 2.868 (m*^2/(R* Y*^2 v0))^(1/5) [s]
  double restitution = 0.0;            // separation speed / approach speed [-]
  double maxOverlap = 0.0;             // [m]
  double maxNormalForce = 0.0;         // [N]
  // sphere 0 at separation: its centre's tangential velocity (along the tangential-speed direction), its
  // spin about the axis normal to the plane of the motion (positive: rolling with that velocity), and
  // the slip speed of the contact point
  double tangentialVelocityAfter = 0.0;  // [m/s]
  double spinAfter = 0.0;                // [rad/s]
  double contactSlipAfter = 0.0;         // [m/s]
  double effectiveMass = 0.0, effectiveRadius = 0.0, effectiveYoung = 0.0;
};

// Runs the impact; when csvPath is non-empty writes the time series there.
// With vtkEvery > 0 also writes particle snapshots every vtkEvery steps into vtkDir.
ImpactResult runImpact(const ImpactSetup& setup, const std::string& csvPath = "", int vtkEvery = 0,
                       const std::string& vtkDir = "");

}  // namespace icebond::scenes
