#include "ice/particle_store.h"

#include "ice/validation.h"

namespace icebond::ice {

std::size_t ParticleStore::add(const Eigen::Vector3d& centre, double sphereRadius, double density,
                               std::uint16_t materialIndex) {
  requirePositive("particle radius", sphereRadius);
  requirePositive("particle density", density);
  const double m = density * 4.0 / 3.0 * M_PI * sphereRadius * sphereRadius * sphereRadius;
  position.push_back(centre);
  velocity.push_back(Eigen::Vector3d::Zero());
  angularVelocity.push_back(Eigen::Vector3d::Zero());
  force.push_back(Eigen::Vector3d::Zero());
  torque.push_back(Eigen::Vector3d::Zero());
  orientation.push_back(Eigen::Quaterniond::Identity());
  radius.push_back(sphereRadius);
  mass.push_back(m);
  inverseMass.push_back(1.0 / m);
  inverseInertia.push_back(1.0 / (0.4 * m * sphereRadius * sphereRadius));
  material.push_back(materialIndex);
  flags.push_back(0);
  return position.size() - 1;
}

void ParticleStore::reserve(std::size_t n) {
  position.reserve(n); velocity.reserve(n); angularVelocity.reserve(n); force.reserve(n); torque.reserve(n);
  orientation.reserve(n); radius.reserve(n); mass.reserve(n); inverseMass.reserve(n); inverseInertia.reserve(n);
  material.reserve(n); flags.reserve(n);
}

void ParticleStore::clear() {
  position.clear(); velocity.clear(); angularVelocity.clear(); force.clear(); torque.clear();
  orientation.clear(); radius.clear(); mass.clear(); inverseMass.clear(); inverseInertia.clear();
  material.clear(); flags.clear();
}

}  // namespace icebond::ice
