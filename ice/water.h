#pragma once
// Water acting on ice particles: buoyancy of the submerged sphere cap and quadratic drag
// relative to a uniform current (DESIGN.md section 4; step phase 6).
#include <Eigen/Core>

#include "ice/particle_store.h"

namespace icebond::ice {

struct WaterConfig {
  bool enabled = false;
  double density = 1025.0;                            // rho_w [kg/m^3]
  double level = 0.0;                                 // still-water level z [m]
  Eigen::Vector3d current = Eigen::Vector3d::Zero();  // uniform current [m/s]
  double dragCoefficient = 0.5;                       // Cd on the submerged share of pi R^2 [-]
  double rotationalDragCoefficient = 0.0;  // torque -c rho_w R^5 |w| w on the submerged share [-]

  void validate() const;
};

// Force and torque of the water on one sphere. The drag area is pi R^2 times the submerged
// volume fraction (a simple, monotone stand-in for the wetted projected area).
struct WaterLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // [N]
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // [N m]
};

inline WaterLoad waterOnSphere(const WaterConfig& w, double gravity, const Eigen::Vector3d& centre, double r,
                               const Eigen::Vector3d& velocity, const Eigen::Vector3d& angularVelocity) {
  WaterLoad load;
  const double submergedHeight = w.level - (centre.z() - r);
  if (submergedHeight <= 0.0) return load;
  const double volume = sphereCapVolume(r, submergedHeight);
  const double fraction = volume / (4.0 / 3.0 * M_PI * r * r * r);
  load.force.z() = w.density * gravity * volume;
  const Eigen::Vector3d relative = w.current - velocity;
  load.force += 0.5 * w.density * w.dragCoefficient * M_PI * r * r * fraction * relative.norm() * relative;
  if (w.rotationalDragCoefficient > 0.0) {
    const double r5 = r * r * r * r * r;
    load.torque = -w.rotationalDragCoefficient * w.density * r5 * fraction * angularVelocity.norm() * angularVelocity;
  }
  return load;
}

}  // namespace icebond::ice
