#pragma once
// Axisymmetric hull profile: a list of (z, r) stations joined by straight lines (cylinders and cone
// frustums), in the hull frame (origin at the reference point, z along the hull axis, up at rest).
// Provides the upright geometric integrals used by linear hydrostatics and strip theory, and the
// exact submerged volume and centre of buoyancy at an arbitrary pose (DESIGN.md section 4,
// "nonlinear hydrostatics"). A solid of revolution is the union of the discs perpendicular to its
// axis, so V = int A_sub(s) ds with A_sub the area of the disc at axial station s below the water
// plane (a circular segment): exact up to quadrature, which is split at every kink of the integrand.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace icebond::hydro {

struct ProfileStation {
  double z = 0.0;       // axial position in the hull frame [m]
  double radius = 0.0;  // hull radius at z [m]
};

// Upright (untilted) integrals of the part of the hull below the body-frame level zw.
struct UprightDisplacement {
  double volume = 0.0;             // V [m^3]
  double centroidZ = 0.0;          // z_B, centre of buoyancy height [m]
  double waterplaneArea = 0.0;     // A_wp = pi r(zw)^2 [m^2]
  double waterplaneInertia = 0.0;  // second moment of the waterplane about a diameter, pi r^4/4 [m^4]
  double waterlineRadius = 0.0;    // r(zw) [m]
};

// Submerged part at a pose.
struct SubmergedVolume {
  double volume = 0.0;                                 // [m^3]
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // centre of buoyancy, world [m]
};

// A piece of the hull between two body-frame levels, for Morison drag and strip theory.
struct HullStrip {
  double zLow = 0.0, zHigh = 0.0;  // axial extent, hull frame [m]
  double diameter = 0.0;           // mean diameter over the strip [m]
};

class HullProfile {
 public:
  HullProfile() = default;
  // Stations with strictly increasing z and radius > 0 (throws ParameterError otherwise).
  explicit HullProfile(std::vector<ProfileStation> stations);

  const std::vector<ProfileStation>& stations() const { return m_stations; }
  double bottom() const { return m_stations.front().z; }  // keel [m]
  double top() const { return m_stations.back().z; }      // [m]
  double radiusAt(double z) const;                        // 0 outside [bottom, top] [m]
  double maxRadius() const;                               // [m]

  // Upright integrals below body level zw (zw = 0: still water at rest).
  UprightDisplacement uprightBelow(double zw = 0.0) const;
  // int_{bottom}^{min(zw,top)} pi r(z)^2 z^k dz for k = 0..2 [m^(3+k)]
  double areaMoment(int k, double zw = 0.0) const;

  // Exact submerged volume and centre of buoyancy, water plane world z = 0; pose maps hull frame
  // to world. gaussPoints per sub-interval (>= 2).
  SubmergedVolume submerged(const Eigen::Isometry3d& pose, int gaussPoints = 8) const;

  // Strips of at most maxLength [m] covering [bottom, min(zTop, top)], segment boundaries respected.
  std::vector<HullStrip> strips(double maxLength, double zTop) const;

 private:
  std::vector<ProfileStation> m_stations;
};

}  // namespace icebond::hydro
