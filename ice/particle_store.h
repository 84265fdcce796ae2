#pragma once
// Structure-of-arrays storage of the ice particles (spheres).
// Hot arrays (touched every step) first, cold per-particle data after; all indexed by particle index.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "common/state_stream.h"
#include "ice/index_map.h"

namespace icebond::ice {

enum ParticleFlags : std::uint8_t {
  kParticleFixed = 1u << 0,          // not integrated (held in place; forces still computed)
  kParticleNoRotation = 1u << 1,     // translation only (angular velocity kept at zero)
  kParticlePrescribed = 1u << 2,     // moves with its stored velocity, whatever the forces (a driven ice edge)
  // with kParticlePrescribed: only the x velocity is held; y, z and the rotation follow the forces (a push
  // along the drift that neither clamps the edge's heave nor its rotation)
  kParticlePrescribedXOnly = 1u << 3,
  // held by the ice feed (its driven columns, whatever the push; ice/ice_feed.h): the feed never removes it
  kParticleFeedEdge = 1u << 4,
};

struct ParticleStore {
  // --- hot state (n) ---
  std::vector<Eigen::Vector3d> position;         // centre [m]
  std::vector<Eigen::Vector3d> velocity;         // [m/s]
  std::vector<Eigen::Vector3d> angularVelocity;  // [rad/s], world frame
  std::vector<Eigen::Vector3d> force;            // total force of the current step [N]
  std::vector<Eigen::Vector3d> torque;           // total torque about the centre [N m]
  std::vector<Eigen::Quaterniond> orientation;   // body-to-world rotation [-]

  // --- cold data (n) ---
  std::vector<double> radius;       // [m]
  std::vector<double> mass;         // [kg]
  std::vector<double> inverseMass;  // [1/kg]
  std::vector<double> inverseInertia;  // 1 / (2/5 m R^2) [1/(kg m^2)]
  std::vector<std::uint16_t> material;  // index into ParticleSystem materials
  std::vector<std::uint8_t> flags;      // ParticleFlags
  std::vector<std::uint64_t> id;        // stable identity: creation order, kept when indices change [-]
  std::uint64_t nextId = 0;             // id of the next particle added

  std::size_t size() const { return position.size(); }

  // Appends a sphere at rest; returns its index.
  std::size_t add(const Eigen::Vector3d& centre, double sphereRadius, double density, std::uint16_t materialIndex);

  void reserve(std::size_t n);
  void clear();
  // Keeps particle i at index oldToNew[i] (kIndexRemoved: dropped); the map keeps the order, so the
  // survivors stay in ascending order. The store then holds newCount particles (the survivors).
  void compact(const std::vector<std::uint32_t>& oldToNew, std::size_t newCount);
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);
};


// Volume of a sphere cap of height h of a sphere of radius R [m^3] (h clamped to [0, 2R]).
inline double sphereCapVolume(double sphereRadius, double capHeight) {
  const double h = capHeight < 0 ? 0 : (capHeight > 2 * sphereRadius ? 2 * sphereRadius : capHeight);
  return M_PI * h * h * (3.0 * sphereRadius - h) / 3.0;
}

}  // namespace icebond::ice
