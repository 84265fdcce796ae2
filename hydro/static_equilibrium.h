#pragma once
// The static equilibrium of a floating hull under a constant applied load (DESIGN.md section 8): the
// position at which the rest wrenches of its loads (hydrostatics, the mooring lines' static shape,
// constant forces; hydro/hull_load.h), its weight and the applied load sum to zero in the chosen DOFs.
// Newton's method on a central-difference Jacobian, with the step halved while the residual grows.
// The paper starts its cases there: "the initial surge position of the structure is properly set so
// that the structural dynamic motion reaches the steady state earlier" (Jang & Kim 2021, section 4).
#include <array>
#include <functional>

#include "hydro/hull_load.h"

namespace icebond::hydro {

struct StaticEquilibriumOptions {
  std::array<bool, 6> free{true, false, true, false, true, false};  // solved DOFs (default surge, heave, pitch)
  double positionTolerance = 1e-9;  // converged when the Newton step is below this [m, rad]
  int maxIterations = 60;
  double translationStep = 1e-3, rotationStep = 1e-6;  // finite-difference steps [m, rad]
};

struct StaticEquilibrium {
  Vector6d position = Vector6d::Zero();  // [m, rad] surge..yaw (held DOFs as given)
  Vector6d residual = Vector6d::Zero();  // rest wrench + applied at `position`, solved DOFs [N, N m]
  Matrix6d stiffness = Matrix6d::Zero(); // -d(rest wrench)/d(position) there (solved rows and columns)
  int iterations = 0;
  bool converged = false;
};

// The hull's state at rest at a generalized position (angles roll, pitch, yaw as R = Rz Ry Rx).
HullState restState(const Vector6d& position, double time = 0.0);

// Solves restWrench(x) + applied = 0 for the free DOFs of x, the others held at `start`'s values.
StaticEquilibrium solveStaticEquilibrium(const std::function<Vector6d(const Vector6d&)>& restWrench,
                                         const Vector6d& applied, const Vector6d& start,
                                         const StaticEquilibriumOptions& options = {});

}  // namespace icebond::hydro
