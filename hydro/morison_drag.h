#pragma once
// Quadratic (Morison) drag on the submerged hull strips (Morison et al. 1950; DESIGN.md section 4;
// seed paper Eq. 2): per strip of diameter D and wetted length L,
//   dF = 1/2 rho Cd D L |u_n| u_n,  u_n = the part of (current - strip velocity) normal to the hull axis,
// and on the keel disc (area A_k) an axial term 1/2 rho Cd_keel A_k |u_a| u_a (heave-plate drag).
// Moments are about the reference point. Strips are built once; wrench() does not allocate.
#include <Eigen/Core>
#include <vector>

#include "hydro/hull_load.h"
#include "hydro/hull_profile.h"

namespace icebond::hydro {

struct MorisonOptions {
  double waterDensity = 1025.0;                       // rho [kg/m^3]
  double dragCoefficient = 1.0;                       // Cd normal to the axis [-]
  double keelDragCoefficient = 0.0;                   // Cd of the keel disc, axial [-]
  Eigen::Vector3d current = Eigen::Vector3d::Zero();  // uniform current, world [m/s]
  double stripLength = 2.0;                           // longest strip [m]
  double zTop = 0.0;  // strips are built up to this hull-frame level plus headroom for heave [m]
  void validate() const;
};

class MorisonDrag final : public HullLoad {
 public:
  MorisonDrag(const HullProfile& profile, const MorisonOptions& options);
  std::string name() const override { return "morison-drag"; }
  Vector6d wrench(const HullState& state) override;
  std::vector<std::string> columns() const override { return {"drag_Fx_N", "drag_Fz_N", "drag_My_Nm"}; }
  std::vector<double> values() const override { return {m_last(0), m_last(2), m_last(4)}; }
  std::size_t stripCount() const { return m_strips.size(); }

 private:
  MorisonOptions m_options;
  std::vector<HullStrip> m_strips;
  double m_keelZ = 0.0;     // [m] hull frame
  double m_keelArea = 0.0;  // [m^2]
  Vector6d m_last = Vector6d::Zero();
};

}  // namespace icebond::hydro
