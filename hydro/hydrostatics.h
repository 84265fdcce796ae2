#pragma once
// Hydrostatic loads on the hull (DESIGN.md section 4; Newman, "Marine Hydrodynamics", 1977, sec. 6.16;
// Faltinsen, "Sea Loads on Ships and Offshore Structures", 1990, ch. 2).
//  - linear: F = F0 - C x with F0 = (0, 0, rho g V0, 0, 0, 0) and the buoyancy part of C only,
//      C33 = rho g A_wp, C44 = C55 = rho g (I_wp + V0 z_B)   (axisymmetric hull, reference on the axis)
//    The body weight is NOT in C: the hull integrator applies the weight at the rotated centre of
//    gravity, which adds -m g z_G to C44/C55 exactly as WAMIT's .hst convention expects.
//  - nonlinear: F = rho g V_sub(pose) e_z acting at the instantaneous centre of buoyancy.
#include "hydro/hull_load.h"
#include "hydro/hull_profile.h"

#include <string>

namespace icebond::hydro {

struct WaterProperties {
  double density = 1025.0;   // rho [kg/m^3]
  double gravity = 9.80665;  // g [m/s^2]
  void validate() const;
};

// Buoyancy restoring matrix (no body weight) of an upright axisymmetric profile about the reference
// point [N/m, N/rad, N m/rad].
Matrix6d buoyancyStiffness(const HullProfile& profile, const WaterProperties& water);
// Gravity contribution of a body of mass m with its CG at height zG above the reference point:
// C44 = C55 = -m g zG [N m/rad] (for checks; the integrator applies the weight itself).
Matrix6d gravityStiffness(double mass, double zG, double gravity);

class LinearHydrostatics final : public HullLoad {
 public:
  // C: buoyancy stiffness [SI]; restForce: wrench at x = 0 (the buoyancy rho g V0 in heave).
  LinearHydrostatics(const Matrix6d& stiffness, const Vector6d& restForce, std::string label = "hydrostatics-linear");
  static LinearHydrostatics fromProfile(const HullProfile& profile, const WaterProperties& water);
  std::string name() const override { return m_label; }
  Vector6d wrench(const HullState& state) override { return restWrench(state); }
  Vector6d restWrench(const HullState& state) const override;
  const Matrix6d& stiffness() const { return m_stiffness; }
  const Vector6d& restForce() const { return m_restForce; }

 private:
  Matrix6d m_stiffness;  // [N/m .. N m/rad]
  Vector6d m_restForce;  // [N, N m]
  std::string m_label;
};

class NonlinearBuoyancy final : public HullLoad {
 public:
  NonlinearBuoyancy(HullProfile profile, const WaterProperties& water);
  std::string name() const override { return "hydrostatics-nonlinear"; }
  Vector6d wrench(const HullState& state) override;
  Vector6d restWrench(const HullState& state) const override;
  std::vector<std::string> columns() const override { return {"submerged_volume_m3"}; }
  std::vector<double> values() const override { return {m_lastVolume}; }

 private:
  HullProfile m_profile;
  WaterProperties m_water;
  double m_lastVolume = 0.0;  // [m^3]
};

}  // namespace icebond::hydro
