#include "ice/particle_store.h"

#include "common/validation.h"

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
  id.push_back(nextId++);
  return position.size() - 1;
}

void ParticleStore::reserve(std::size_t n) {
  position.reserve(n); velocity.reserve(n); angularVelocity.reserve(n); force.reserve(n); torque.reserve(n);
  orientation.reserve(n); radius.reserve(n); mass.reserve(n); inverseMass.reserve(n); inverseInertia.reserve(n);
  material.reserve(n); flags.reserve(n); id.reserve(n);
}

void ParticleStore::clear() {
  position.clear(); velocity.clear(); angularVelocity.clear(); force.clear(); torque.clear();
  orientation.clear(); radius.clear(); mass.clear(); inverseMass.clear(); inverseInertia.clear();
  material.clear(); flags.clear(); id.clear();
}

namespace {
template <class T>
void compactArray(std::vector<T>& v, const std::vector<std::uint32_t>& oldToNew, std::size_t newCount) {
  for (std::size_t i = 0; i < oldToNew.size(); ++i)
    if (oldToNew[i] != kIndexRemoved && oldToNew[i] != i) v[oldToNew[i]] = v[i];
  v.resize(newCount);
}
}  // namespace

void ParticleStore::compact(const std::vector<std::uint32_t>& oldToNew, std::size_t newCount) {
  compactArray(position, oldToNew, newCount); compactArray(velocity, oldToNew, newCount);
  compactArray(angularVelocity, oldToNew, newCount); compactArray(force, oldToNew, newCount);
  compactArray(torque, oldToNew, newCount); compactArray(orientation, oldToNew, newCount);
  compactArray(radius, oldToNew, newCount); compactArray(mass, oldToNew, newCount);
  compactArray(inverseMass, oldToNew, newCount); compactArray(inverseInertia, oldToNew, newCount);
  compactArray(material, oldToNew, newCount); compactArray(flags, oldToNew, newCount);
  compactArray(id, oldToNew, newCount);
}

void ParticleStore::saveState(StateWriter& out) const {
  out.tag("particles");
  out.writeVector(position); out.writeVector(velocity); out.writeVector(angularVelocity);
  out.writeVector(force); out.writeVector(torque); out.writeVector(orientation);
  out.writeVector(radius); out.writeVector(mass); out.writeVector(inverseMass); out.writeVector(inverseInertia);
  out.writeVector(material); out.writeVector(flags); out.writeVector(id);
  out.write(nextId);
}

void ParticleStore::loadState(StateReader& in) {
  in.expectTag("particles");
  in.readVector(position); in.readVector(velocity); in.readVector(angularVelocity);
  in.readVector(force); in.readVector(torque); in.readVector(orientation);
  in.readVector(radius); in.readVector(mass); in.readVector(inverseMass); in.readVector(inverseInertia);
  in.readVector(material); in.readVector(flags); in.readVector(id);
  in.read(nextId);
  const std::size_t n = position.size();
  for (std::size_t size : {velocity.size(), angularVelocity.size(), force.size(), torque.size(), orientation.size(),
                           radius.size(), mass.size(), inverseMass.size(), inverseInertia.size(), material.size(),
                           flags.size(), id.size()})
    if (size != n) throw CheckpointError("checkpoint is corrupt: particle arrays differ in length");
}

}  // namespace icebond::ice
