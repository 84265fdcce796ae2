#pragma once
// The coupling contract between a floating hull and whatever loads it (hydrostatics, radiation
// memory, Morison drag, mooring lines, a constant force): hull kinematics in, a 6-DOF wrench out.
// Units SI; DOF order surge, sway, heave, roll, pitch, yaw (DESIGN.md section 5); moments about
// the hull reference point (0,0,0 at rest), in world axes.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "common/state_stream.h"

namespace icebond::hydro {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Kinematics of the hull reference point at one instant.
struct HullState {
  double time = 0.0;                                      // [s]
  Vector6d position = Vector6d::Zero();                   // [m m m rad rad rad] surge..yaw
  Vector6d velocity = Vector6d::Zero();                   // [m/s, rad/s] (angular part in world axes)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // hull frame -> world, origin at the reference point
};

// Checkpoint helpers for a HullState.
inline void saveHullState(StateWriter& out, const HullState& s) {
  out.write(s.time);
  out.write(s.position);
  out.write(s.velocity);
  out.write(s.pose);
}
inline void loadHullState(StateReader& in, HullState& s) {
  in.read(s.time);
  in.read(s.position);
  in.read(s.velocity);
  in.read(s.pose);
}

class HullLoad {
 public:
  virtual ~HullLoad() = default;
  virtual std::string name() const = 0;
  // Phase 7: the load at the start-of-step state [N, N m about the reference point, world axes].
  virtual Vector6d wrench(const HullState& state) = 0;
  // The load on the hull held at rest at `atRest` (zero velocity, no motion history): what a static
  // equilibrium balances (hydro/static_equilibrium.h). Default: none, for loads that act only on
  // motion (drag, damping, radiation memory). Must not change the load's state.
  virtual Vector6d restWrench(const HullState& atRest) const { (void)atRest; return Vector6d::Zero(); }
  // After the hull has been integrated over dt from `start` to `end`: advance own state
  // (line dynamics, velocity history). Default: stateless.
  virtual void advance(const HullState& start, const HullState& end, double dt) {
    (void)start; (void)end; (void)dt;
  }
  // Extra time-series columns (names with units) and their current values, same length.
  virtual std::vector<std::string> columns() const { return {}; }
  virtual std::vector<double> values() const { return {}; }
  // Checkpoint: the load's own state (line nodes, velocity history; default: stateless).
  virtual void saveState(StateWriter& out) const { (void)out; }
  virtual void loadState(StateReader& in) { (void)in; }
};

}  // namespace icebond::hydro
