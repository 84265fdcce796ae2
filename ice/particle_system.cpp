#include "ice/particle_system.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "ice/validation.h"

namespace icebond::ice {

void WaterConfig::validate() const {
  if (!enabled) return;
  requirePositive("water density", density);
  requireRange("water level", level, -1e5, true, 1e5, true);
  requireNonNegative("water drag coefficient", dragCoefficient);
  requireNonNegative("water rotational drag coefficient", rotationalDragCoefficient);
  if (!current.allFinite()) throw ParameterError("parameter 'water current' is not finite");
}

void ParticleSystemConfig::validate() const {
  if (!gravity.allFinite()) throw ParameterError("parameter 'gravity' is not finite");
  requirePositive("speed limit", speedLimit);
  water.validate();
  periodic.validate();
}

ParticleSystem::ParticleSystem(ParticleSystemConfig config) : m_config(std::move(config)) {
  m_config.validate();
  m_materials.push_back(defaultIce());
}

std::uint16_t ParticleSystem::addMaterial(const Material& m) {
  m.validate();
  m_materials.push_back(m);
  m_prepared = false;
  return std::uint16_t(m_materials.size() - 1);
}

void ParticleSystem::setMaterial(std::uint16_t index, const Material& m) {
  m.validate();
  m_materials.at(index) = m;
  m_prepared = false;
}

std::size_t ParticleSystem::addParticle(const Eigen::Vector3d& centre, double radius, std::uint16_t materialIndex) {
  if (materialIndex >= m_materials.size())
    throw ParameterError("particle material index " + std::to_string(materialIndex) + " does not exist");
  if (!centre.allFinite()) throw ParameterError("particle centre is not finite");
  m_prepared = false;
  return m_store.add(centre, radius, m_materials[materialIndex].density, materialIndex);
}

double ParticleSystem::maxRadius() const {
  if (m_prepared) return m_maxRadius;  // body contacts ask every step: no O(N) scan there
  double r = 0.0;
  for (double x : m_store.radius) r = std::max(r, x);
  return r;
}

void ParticleSystem::prepare() {
  const std::size_t nm = m_materials.size();
  m_pairMaterials.resize(nm * nm);
  for (std::size_t a = 0; a < nm; ++a)
    for (std::size_t b = 0; b < nm; ++b) {
      const double e = 0.5 * (m_materials[a].restitution + m_materials[b].restitution);
      const double mu = 0.5 * (m_materials[a].friction + m_materials[b].friction);
      m_pairMaterials[a * nm + b] =
          combineMaterials(m_materials[a], m_materials[b], m_config.restitutionModel, e, mu);
    }
  if (m_config.skin < 0.0) {
    double mean = 0.0;
    for (double r : m_store.radius) mean += r;
    mean = m_store.size() ? mean / double(m_store.size()) : 0.0;
    m_neighbors.setSkin(0.1 * mean);
  } else {
    m_neighbors.setSkin(m_config.skin);
  }
  m_exclusions.resize(m_store.size());
  m_maxRadius = 0.0;
  for (double r : m_store.radius) m_maxRadius = std::max(m_maxRadius, r);
  // periodic separations assume wrapped positions
  if (m_config.periodic.any())
    for (auto& x : m_store.position) m_config.periodic.wrap(x);
  m_prepared = true;
}

void ParticleSystem::rebuildNeighbors() {
  m_neighbors.build(m_store.position, m_store.radius, m_config.periodic, m_exclusions);
  const std::size_t np = m_neighbors.pairCount();
  const auto& prev = m_neighbors.previousPairIndex();
  m_springScratch.resize(np);
  for (std::size_t k = 0; k < np; ++k)
    m_springScratch[k] = prev[k] >= 0 && std::size_t(prev[k]) < m_pairSpring.size() ? m_pairSpring[prev[k]]
                                                                                      : Eigen::Vector3d::Zero();
  m_pairSpring.swap(m_springScratch);
  m_pairForce.resize(np);
  m_pairTorqueI.resize(np);
  m_pairTorqueJ.resize(np);
  m_pairOverlap.resize(np);
}

void ParticleSystem::computeForces(double dt) {
  if (!m_prepared) prepare();
  if (m_exclusions.particleCount() != m_store.size()) m_exclusions.resize(m_store.size());
  if (m_forceRebuild || m_neighbors.needsRebuild(m_store.position, m_config.periodic, m_exclusions)) {
    rebuildNeighbors();
    m_forceRebuild = false;
  }

  const auto& first = m_neighbors.pairFirst();
  const auto& second = m_neighbors.partner();
  const long np = long(m_neighbors.pairCount());
  const auto& x = m_store.position;
  const auto& v = m_store.velocity;
  const auto& w = m_store.angularVelocity;
  const auto& r = m_store.radius;
  const auto& m = m_store.mass;
  const auto& mat = m_store.material;
  const PeriodicBox& box = m_config.periodic;
  const std::size_t nm = m_materials.size();

  // pass 1: every listed pair, force into pair arrays (no write conflicts)
  std::size_t active = 0;
#pragma omp parallel for schedule(static) reduction(+ : active) if (np > 2048)
  for (long k = 0; k < np; ++k) {
    const std::uint32_t i = first[k], j = second[k];
    const Eigen::Vector3d d = box.minimumImage(x[i] - x[j]);
    const double dist2 = d.squaredNorm();
    const double reach = r[i] + r[j];
    if (dist2 >= reach * reach) {
      m_pairSpring[k].setZero();
      m_pairForce[k].setZero();
      m_pairTorqueI[k].setZero();
      m_pairTorqueJ[k].setZero();
      m_pairOverlap[k] = 0.0;
      continue;
    }
    ++active;
    const double dist = std::sqrt(dist2);
    const Eigen::Vector3d n = d / dist;  // j -> i
    const double overlap = reach - dist;
    const Eigen::Vector3d armI = -(r[i] - 0.5 * overlap) * n;
    const Eigen::Vector3d armJ = (r[j] - 0.5 * overlap) * n;
    const Eigen::Vector3d vRel = (v[i] + w[i].cross(armI)) - (v[j] + w[j].cross(armJ));
    const double effR = r[i] * r[j] / reach;
    const double effM = m[i] * m[j] / (m[i] + m[j]);
    const ContactOutput c = hertzMindlinContact(m_pairMaterials[std::size_t(mat[i]) * nm + mat[j]], effR, effM,
                                                overlap, n, vRel, m_pairSpring[k], dt);
    m_pairForce[k] = c.force;
    m_pairTorqueI[k] = armI.cross(c.force);
    m_pairTorqueJ[k] = armJ.cross(-c.force);
    m_pairOverlap[k] = overlap;
  }
  m_activeContacts = active;

  // pass 2: gather per particle in a fixed order, plus gravity and water
  const auto& rowStart = m_neighbors.rowStart();
  const auto& colStart = m_neighbors.colStart();
  const auto& colPair = m_neighbors.colPair();
  const long n = long(m_store.size());
  const Eigen::Vector3d g = m_config.gravity;
  const double gMagnitude = g.norm();
  const WaterConfig& water = m_config.water;
#pragma omp parallel for schedule(static) if (n > 1024)
  for (long i = 0; i < n; ++i) {
    Eigen::Vector3d f = m[i] * g;
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    for (std::uint32_t k = rowStart[i]; k < rowStart[i + 1]; ++k) {
      f += m_pairForce[k];
      t += m_pairTorqueI[k];
    }
    for (std::uint32_t c = colStart[i]; c < colStart[i + 1]; ++c) {
      const std::uint32_t k = colPair[c];
      f -= m_pairForce[k];
      t += m_pairTorqueJ[k];
    }
    if (water.enabled) {
      const WaterLoad wl = waterOnSphere(water, gMagnitude, x[i], r[i], v[i], w[i]);
      f += wl.force;
      t += wl.torque;
    }
    m_store.force[i] = f;
    m_store.torque[i] = t;
  }
  for (auto& model : m_interactions) model->addForces(*this, dt);
}

void ParticleSystem::addInteraction(std::shared_ptr<ParticleInteraction> interaction) {
  m_interactions.push_back(std::move(interaction));
}

void ParticleSystem::commit(double time) {
  for (auto& model : m_interactions) model->commit(*this, time);
}

void ParticleSystem::integrate(double dt) {
  const long n = long(m_store.size());
  auto& x = m_store.position;
  auto& v = m_store.velocity;
  auto& w = m_store.angularVelocity;
  auto& q = m_store.orientation;
  const PeriodicBox& box = m_config.periodic;
#pragma omp parallel for schedule(static) if (n > 1024)
  for (long i = 0; i < n; ++i) {
    const std::uint8_t fl = m_store.flags[i];
    if (fl & kParticleFixed) continue;
    if (fl & kParticlePrescribed) {
      x[i] += dt * v[i];
      if (box.any()) box.wrap(x[i]);
      continue;
    }
    v[i] += dt * m_store.inverseMass[i] * m_store.force[i];
    x[i] += dt * v[i];
    if (box.any()) box.wrap(x[i]);
    if (fl & kParticleNoRotation) {
      w[i].setZero();
      continue;
    }
    w[i] += dt * m_store.inverseInertia[i] * m_store.torque[i];
    // orientation: q <- normalize(q + dt/2 (0, w) q), first order in |w| dt (1e-4 rad per step
    // here), no trigonometry in the hot loop
    const Eigen::Vector3d h = 0.5 * dt * w[i];
    const Eigen::Quaterniond& a = q[i];
    const Eigen::Quaterniond next(a.w() - h.dot(a.vec()), a.x() + h.x() * a.w() + h.y() * a.z() - h.z() * a.y(),
                                  a.y() + h.y() * a.w() + h.z() * a.x() - h.x() * a.z(),
                                  a.z() + h.z() * a.w() + h.x() * a.y() - h.y() * a.x());
    q[i] = next.normalized();
  }
}

double ParticleSystem::kineticEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < m_store.size(); ++i)
    e += 0.5 * m_store.mass[i] * m_store.velocity[i].squaredNorm() +
         0.5 / m_store.inverseInertia[i] * m_store.angularVelocity[i].squaredNorm();
  return e;
}

double ParticleSystem::synchronizedKineticEnergy(double dt) const {
  double e = 0.0;
  for (std::size_t i = 0; i < m_store.size(); ++i) {
    if (m_store.flags[i] & kParticleFixed) continue;
    const Eigen::Vector3d v = m_store.velocity[i] + 0.5 * dt * m_store.inverseMass[i] * m_store.force[i];
    e += 0.5 * m_store.mass[i] * v.squaredNorm();
    if (m_store.flags[i] & kParticleNoRotation) continue;
    const Eigen::Vector3d w = m_store.angularVelocity[i] + 0.5 * dt * m_store.inverseInertia[i] * m_store.torque[i];
    e += 0.5 / m_store.inverseInertia[i] * w.squaredNorm();
  }
  return e;
}

double ParticleSystem::contactElasticEnergy() const {
  double e = 0.0;
  const auto& first = m_neighbors.pairFirst();
  const auto& second = m_neighbors.partner();
  const std::size_t nm = m_materials.size();
  for (std::size_t k = 0; k < m_pairOverlap.size(); ++k) {
    const double delta = m_pairOverlap[k];
    if (delta <= 0.0) continue;
    const std::uint32_t i = first[k], j = second[k];
    const double effR = m_store.radius[i] * m_store.radius[j] / (m_store.radius[i] + m_store.radius[j]);
    const HertzPairMaterial& pm = m_pairMaterials[std::size_t(m_store.material[i]) * nm + m_store.material[j]];
    e += hertzElasticEnergy(pm.effectiveYoung, effR, delta);
    const double kt = 8.0 * pm.effectiveShear * std::sqrt(effR * delta);
    e += 0.5 * kt * m_pairSpring[k].squaredNorm();
  }
  return e;
}

double ParticleSystem::gravitationalPotentialEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < m_store.size(); ++i) e -= m_store.mass[i] * m_config.gravity.dot(m_store.position[i]);
  return e;
}

TimeStepAdvice ParticleSystem::timeStepAdvice(double referenceSpeed) const {
  TimeStepAdvice a;
  a.referenceSpeed = referenceSpeed;
  if (m_store.size() == 0) return a;
  double best = 1e300, bestContact = 1e300;
  for (std::size_t i = 0; i < m_store.size(); ++i) {
    const Material& mt = m_materials[m_store.material[i]];
    const double shear = mt.youngsModulus / (2.0 * (1.0 + mt.poissonRatio));
    const double rayleigh =
        M_PI * m_store.radius[i] * std::sqrt(mt.density / shear) / (0.1631 * mt.poissonRatio + 0.8766);
    best = std::min(best, rayleigh);
    const double effY = mt.youngsModulus / (2.0 * (1.0 - mt.poissonRatio * mt.poissonRatio));
    const double tc = hertzContactDuration(0.5 * m_store.mass[i], 0.5 * m_store.radius[i], effY,
                                           std::max(referenceSpeed, 1e-6));
    bestContact = std::min(bestContact, tc);
  }
  a.rayleighStep = best;
  a.contactDuration = bestContact;
  a.recommendedStep = std::min(0.2 * best, bestContact / 20.0);
  return a;
}

std::uint64_t ParticleSystem::stateHash() const {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const Eigen::Vector3d& a) {
    unsigned char bytes[sizeof(double) * 3];
    std::memcpy(bytes, a.data(), sizeof(bytes));
    for (unsigned char b : bytes) {
      h ^= b;
      h *= 1099511628211ull;
    }
  };
  for (std::size_t i = 0; i < m_store.size(); ++i) {
    mix(m_store.position[i]);
    mix(m_store.velocity[i]);
    mix(m_store.angularVelocity[i]);
  }
  return h;
}

void ParticleSystem::checkFinite(double time) const {
  const double limit2 = m_config.speedLimit * m_config.speedLimit;
  for (std::size_t i = 0; i < m_store.size(); ++i) {
    const bool finite = m_store.position[i].allFinite() && m_store.velocity[i].allFinite() &&
                        m_store.angularVelocity[i].allFinite();
    if (!finite || m_store.velocity[i].squaredNorm() > limit2) {
      std::ostringstream s;
      s << "simulation became " << (finite ? "unstable" : "non-finite") << " at t = " << time << " s: particle " << i
        << " position (" << m_store.position[i].transpose() << ") m, velocity (" << m_store.velocity[i].transpose()
        << ") m/s" << (finite ? " exceeds the speed limit of " + std::to_string(m_config.speedLimit) + " m/s" : "")
        << "; the time step is probably too large for the contact stiffness (see the time-step advice)";
      throw std::runtime_error(s.str());
    }
  }
}

}  // namespace icebond::ice
