#pragma once
// The names of a rigid body's six degrees of freedom in IceBond's order (DESIGN.md, conventions):
// translations along x, y, z, then rotations about them. Parameter keys (dof=, amplitude-surge, ...),
// output columns and reports all use these.
#include <array>

namespace icebond::hydro {

inline constexpr std::array<const char*, 6> kDofNames = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

}  // namespace icebond::hydro
