#pragma once
// Small hull loads: a constant force at a hull point, the linear spring that stands in for the
// mooring until the mooring system lands (horizontal stiffness at a fairlead point plus a yaw spring),
// and extra linear and quadratic damping (a floater definition's [damping]).
#include <Eigen/Core>

#include "hydro/hull_load.h"

namespace icebond::hydro {

// A constant world-axis force applied at a point fixed in the hull (for example the mooring's
// vertical pull at the fairlead level): its moment about the reference point follows the pose.
class ConstantForce final : public HullLoad {
 public:
  ConstantForce(const Eigen::Vector3d& force, const Eigen::Vector3d& pointInHull = Eigen::Vector3d::Zero(),
                std::string label = "constant-force");
  std::string name() const override { return m_label; }
  Vector6d wrench(const HullState& state) override { return restWrench(state); }
  Vector6d restWrench(const HullState& state) const override;

 private:
  Eigen::Vector3d m_force;  // world [N]
  Eigen::Vector3d m_point;  // hull frame [m]
  std::string m_label;
};

struct LinearSpringOptions {
  Eigen::Vector3d stiffness = Eigen::Vector3d::Zero();    // kx, ky, kz of the point spring [N/m]
  Eigen::Vector3d pointInHull = Eigen::Vector3d::Zero();  // attachment point, hull frame [m]
  double yawStiffness = 0.0;                              // [N m/rad]
  void validate() const;
};

// F = -K (P - P0) at the attachment point P (P0: its rest position), moment (P - ref) x F, plus
// M_z = -k_yaw yaw. Linear in the displacement of the point, so it couples surge and pitch exactly
// as a horizontal mooring stiffness acting at the fairlead level does.
class LinearSpring final : public HullLoad {
 public:
  explicit LinearSpring(const LinearSpringOptions& options);
  std::string name() const override { return "linear-spring"; }
  Vector6d wrench(const HullState& state) override;
  Vector6d restWrench(const HullState& state) const override;
  std::vector<std::string> columns() const override { return {"spring_Fx_N"}; }
  std::vector<double> values() const override { return {m_lastFx}; }

 private:
  LinearSpringOptions m_options;
  double m_lastFx = 0.0;  // [N]
};

// F_i = -B_ij v_j - Q_ij |v_j| v_j on the reference point's generalized velocity (world axes), as
// HydroDyn's AddBLin and AddBQuad.
class LinearQuadraticDamping final : public HullLoad {
 public:
  LinearQuadraticDamping(const Matrix6d& linear, const Matrix6d& quadratic) : m_linear(linear), m_quadratic(quadratic) {}
  std::string name() const override { return "extra-damping"; }
  Vector6d wrench(const HullState& state) override;

 private:
  Matrix6d m_linear, m_quadratic;
};

}  // namespace icebond::hydro
