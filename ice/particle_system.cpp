#include "ice/particle_system.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "ice/chunked_force_sum.h"
#include "ice/pair_batch.h"
#include "common/validation.h"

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
  if (m_neighbors.skin() > 0.0) {
    // chosen at the first preparation and kept: particles fed in later must not move it by an ulp
  } else if (m_config.skin < 0.0) {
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
  m_released.clear();  // the build has them
  carryContactHistory();
}

void ParticleSystem::carryContactHistory() {
  const std::size_t np = m_neighbors.pairCount();
  const auto& prev = m_neighbors.previousPairIndex();
  m_springScratch.resize(np);
  for (std::size_t k = 0; k < np; ++k)
    m_springScratch[k] = prev[k] >= 0 && std::size_t(prev[k]) < m_pairSpring.size() ? m_pairSpring[prev[k]]
                                                                                      : Eigen::Vector3d::Zero();
  m_pairSpring.swap(m_springScratch);
}

void ParticleSystem::bodyLoads() {
  const long n = long(m_store.size());
  const Eigen::Vector3d g = m_config.gravity;
  const double gMagnitude = g.norm();
  const WaterConfig& water = m_config.water;
  const auto& x = m_store.position;
  const auto& v = m_store.velocity;
  const auto& w = m_store.angularVelocity;
  const auto& r = m_store.radius;
  const auto& m = m_store.mass;
#pragma omp parallel for schedule(static) if (n > 1024)
  for (long i = 0; i < n; ++i) {
    Eigen::Vector3d f = m[i] * g;
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    if (water.enabled) {
      const WaterLoad wl = waterOnSphere(water, gMagnitude, x[i], r[i], v[i], w[i]);
      f += wl.force;
      t += wl.torque;
    }
    m_store.force[i] = f;
    m_store.torque[i] = t;
  }
}

std::size_t ParticleSystem::contactRows(std::uint32_t rowBegin, std::uint32_t rowEnd, Eigen::Vector3d* force,
                                        Eigen::Vector3d* torque, std::uint32_t base, double dt) {
  const auto& rowStart = m_neighbors.rowStart();
  const auto& partner = m_neighbors.partner();
  const auto& x = m_store.position;
  const auto& v = m_store.velocity;
  const auto& w = m_store.angularVelocity;
  const auto& r = m_store.radius;
  const auto& m = m_store.mass;
  const auto& mat = m_store.material;
  const PeriodicBox box = m_config.periodic;  // a local copy: stores to forces cannot alias it
  const std::size_t nm = m_materials.size();
  Eigen::Vector3d* spring = m_pairSpring.data();
  PairBatch b;
  b.normalForceFloor = m_pairMaterials.empty() ? 0.0 : m_pairMaterials[0].normalForceFloor;
  b.tangentialLaw = tangentialLawOf(m_config.restitutionModel);
  auto setMaterial = [&b](int l, const HertzPairMaterial& pm) {
    b.young[l] = pm.effectiveYoung; b.shear[l] = pm.effectiveShear; b.beta[l] = pm.beta;
    b.friction[l] = pm.friction; b.shearRoot[l] = pm.shearToNormalStiffnessRoot;
  };
  // one material (the usual case): its pair coefficients fill every lane once, not per pair
  const bool oneMaterial = nm == 1;
  if (oneMaterial)
    for (int l = 0; l < kPairBatchSize; ++l) setMaterial(l, m_pairMaterials[0]);
  auto flush = [&] {
    evaluatePairBatch(b, dt);
    // consecutive lanes mostly share their first particle (one row): sum those in registers
    std::uint32_t current = b.first[0] - base;
    Eigen::Vector3d fi = Eigen::Vector3d::Zero(), ti = Eigen::Vector3d::Zero();
    for (int l = 0; l < b.count; ++l) {
      const std::uint32_t i = b.first[l] - base, j = b.second[l] - base;
      if (i != current) {
        force[current] += fi;
        torque[current] += ti;
        fi.setZero();
        ti.setZero();
        current = i;
      }
      spring[b.pair[l]] = Eigen::Vector3d(b.sx[l], b.sy[l], b.sz[l]);
      const Eigen::Vector3d f(b.fx[l], b.fy[l], b.fz[l]);
      fi += f;
      ti += Eigen::Vector3d(b.tix[l], b.tiy[l], b.tiz[l]);
      force[j] -= f;
      torque[j] += Eigen::Vector3d(b.tjx[l], b.tjy[l], b.tjz[l]);
    }
    force[current] += fi;
    torque[current] += ti;
    b.count = 0;
  };
  // The gather reads plain doubles through local pointers and keeps the lane count, the pair's
  // separation and the row particle's state in registers: with Eigen's 3-vectors and b.count in
  // memory the loop reloaded the arrays' base pointers every pair, stalled on store forwarding
  // (the separation stored as two halves and reloaded whole) and chained every pair through the
  // count's store and reload. Same operations in the same order, so the same bits.
  const double* __restrict X = reinterpret_cast<const double*>(x.data());
  const double* __restrict V = reinterpret_cast<const double*>(v.data());
  const double* __restrict W = reinterpret_cast<const double*>(w.data());
  const double* __restrict R = r.data();
  const double* __restrict M = m.data();
  const std::uint32_t* __restrict rows = rowStart.data();
  const std::uint32_t* __restrict partners = partner.data();
  double* S = reinterpret_cast<double*>(spring);  // (flush writes the same array through `spring`)
  const bool periodicX = box.periodicX, periodicY = box.periodicY;
  const double lengthX = box.lengthX(), lengthY = box.lengthY();
  const double halfX = 0.5 * lengthX, halfY = 0.5 * lengthY;
  std::size_t active = 0;
  int count = 0;
  for (std::uint32_t i = rowBegin; i < rowEnd; ++i) {
    const std::uint32_t kBegin = rows[i], kEnd = rows[i + 1];
    // a row without partners reads nothing of its particle: in a bonded sheet almost every row is
    // empty, the rows run on one thread, and reading every particle's state there made the other
    // core's integration fetch its lines back before writing them
    if (kBegin == kEnd) continue;
    const double xi = X[3 * i], yi = X[3 * i + 1], zi = X[3 * i + 2];
    const double ri = R[i], mi = M[i];
    const double vix = V[3 * i], viy = V[3 * i + 1], viz = V[3 * i + 2];
    const double wix = W[3 * i], wiy = W[3 * i + 1], wiz = W[3 * i + 2];
    const HertzPairMaterial* pairRow = &m_pairMaterials[std::size_t(mat[i]) * nm];
    for (std::uint32_t k = kBegin; k < kEnd; ++k) {
      const std::uint32_t j = partners[k];
      double dx = xi - X[3 * j], dy = yi - X[3 * j + 1];
      const double dz = zi - X[3 * j + 2];
      if (periodicX) PeriodicBox::minimumImageAxis(dx, lengthX, halfX);
      if (periodicY) PeriodicBox::minimumImageAxis(dy, lengthY, halfY);
      const double dist2 = dx * dx + dy * dy + dz * dz;
      const double rj = R[j];
      const double reach = ri + rj;
      double* sk = S + 3 * std::size_t(k);
      if (dist2 >= reach * reach) {
        sk[0] = sk[1] = sk[2] = 0.0;  // a pair that separates forgets its history
        continue;
      }
      ++active;
      const int l = count++;
      b.pair[l] = k;
      b.first[l] = i;
      b.second[l] = j;
      b.dx[l] = dx; b.dy[l] = dy; b.dz[l] = dz; b.dist2[l] = dist2;
      b.ri[l] = ri; b.rj[l] = rj; b.mi[l] = mi; b.mj[l] = M[j];
      b.vix[l] = vix; b.viy[l] = viy; b.viz[l] = viz;
      b.wix[l] = wix; b.wiy[l] = wiy; b.wiz[l] = wiz;
      b.vjx[l] = V[3 * j]; b.vjy[l] = V[3 * j + 1]; b.vjz[l] = V[3 * j + 2];
      b.wjx[l] = W[3 * j]; b.wjy[l] = W[3 * j + 1]; b.wjz[l] = W[3 * j + 2];
      b.sx[l] = sk[0]; b.sy[l] = sk[1]; b.sz[l] = sk[2];
      if (!oneMaterial) setMaterial(l, pairRow[mat[j]]);
      if (count == kPairBatchSize) {
        b.count = count;
        flush();
        count = 0;
      }
    }
  }
  b.count = count;
  if (b.count > 0) flush();
  return active;
}

void ParticleSystem::releasePair(std::uint32_t i, std::uint32_t j) {
  // the list can take the pair in only if it matched the exclusions before, up to the pairs already
  // pending (each removal is one version); else a rebuild is due and takes them all
  const bool listCurrent = m_neighbors.exclusionVersion() + m_released.size() == m_exclusions.version();
  m_exclusions.remove(i, j);
  if (listCurrent)
    m_released.emplace_back(std::min(i, j), std::max(i, j));
  else
    m_released.clear();
}

void ParticleSystem::flushReleasedPairs() {
  if (m_released.empty()) return;
  const bool listUsable = !m_forceRebuild && m_neighbors.rowCount() == m_store.size() &&
                          m_neighbors.exclusionVersion() + m_released.size() == m_exclusions.version();
  if (listUsable) {
    std::sort(m_released.begin(), m_released.end());
    m_released.erase(std::unique(m_released.begin(), m_released.end()), m_released.end());
    m_neighbors.insertPairs(m_released, m_exclusions.version());
    carryContactHistory();
  }
  m_released.clear();
}

void ParticleSystem::computeForces(double dt) {
  if (!m_prepared) prepare();
  if (m_exclusions.particleCount() != m_store.size()) m_exclusions.resize(m_store.size());
  flushReleasedPairs();
  if (m_forceRebuild || m_neighbors.needsRebuild(m_store.position, m_config.periodic, m_exclusions)) {
    rebuildNeighbors();
    m_forceRebuild = false;
  }
  bodyLoads();

  const std::uint32_t n = std::uint32_t(m_store.size());
  const int threads = threadsFor(m_neighbors.pairCount(), 8192);
  if (threads <= 1) {
    m_activeContacts = contactRows(0, n, m_store.force.data(), m_store.torque.data(), 0, dt);
  } else {
    if (m_chunks.chunkCount() != threads || m_chunksForBuild != m_neighbors.changeCount()) {
      const auto& rowStart = m_neighbors.rowStart();
      const auto& partner = m_neighbors.partner();
      m_chunks.partition(
          n, threads, [&](std::uint32_t row) { return rowStart[row]; },
          [&](std::uint32_t row, auto&& mark) {
            mark(row);
            for (std::uint32_t k = rowStart[row]; k < rowStart[row + 1]; ++k) mark(partner[k]);
          });
      m_chunksForBuild = m_neighbors.changeCount();
    }
    m_activeContacts = m_chunks.run(
        m_store.force, m_store.torque,
        [&](std::uint32_t rowBegin, std::uint32_t rowEnd, Eigen::Vector3d* force, Eigen::Vector3d* torque,
            std::uint32_t base) { return contactRows(rowBegin, rowEnd, force, torque, base, dt); });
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
  // plain doubles through local pointers: with Eigen's 3-vectors the compiler reloaded the rows'
  // base pointers every particle, and reading v[i] right after its two-part store stalled on store
  // forwarding (a 16-byte load across an 8- and a 16-byte store); same operations, same bits
  // (the rows reinterpreted, not dereferenced: an empty store's data() may be null)
  double* __restrict x = reinterpret_cast<double*>(m_store.position.data());
  double* __restrict v = reinterpret_cast<double*>(m_store.velocity.data());
  double* __restrict w = reinterpret_cast<double*>(m_store.angularVelocity.data());
  double* __restrict q = reinterpret_cast<double*>(m_store.orientation.data());  // x, y, z, w per particle
  const double* __restrict f = reinterpret_cast<const double*>(m_store.force.data());
  const double* __restrict t = reinterpret_cast<const double*>(m_store.torque.data());
  const double* __restrict inverseMass = m_store.inverseMass.data();
  const double* __restrict inverseInertia = m_store.inverseInertia.data();
  const std::uint8_t* __restrict flags = m_store.flags.data();
  const PeriodicBox box = m_config.periodic;
  const bool periodicX = box.periodicX, periodicY = box.periodicY;
  const double loX = box.lower.x(), hiX = box.upper.x(), loY = box.lower.y(), hiY = box.upper.y();
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double) && sizeof(Eigen::Quaterniond) == 4 * sizeof(double));
  // Two passes, translation then rotation, each over this thread's share (the same static split of
  // the same range, so no barrier between them): five streams at a time instead of nine. When the
  // other core has read the positions (gathers at chunk boundaries, hull candidates), each write
  // must first fetch the line back; in one fused loop those fetches stalled the rotation's work too
  // (bench spar-ice on two threads: 0.17 s per 500 steps fused, 0.12-0.13 s split; one thread 0.115 s
  // either way; same operations, same bits).
#pragma omp parallel if (n > 1024)
  {
#pragma omp for schedule(static) nowait
    for (long i = 0; i < n; ++i) {
      const std::uint8_t fl = flags[i];
      if (fl & kParticleFixed) continue;
      double* xi = x + 3 * i;
      double* vi = v + 3 * i;
      double vx = vi[0], vy = vi[1], vz = vi[2];
      if (!(fl & kParticlePrescribed)) {
        const double* fi = f + 3 * i;
        const double a = dt * inverseMass[i];
        vx += a * fi[0];
        vy += a * fi[1];
        vz += a * fi[2];
        vi[0] = vx;
        vi[1] = vy;
        vi[2] = vz;
      } else if (fl & kParticlePrescribedXOnly) {
        const double* fi = f + 3 * i;
        const double a = dt * inverseMass[i];
        vy += a * fi[1];
        vz += a * fi[2];
        vi[1] = vy;
        vi[2] = vz;
      }
      xi[0] += dt * vx;
      xi[1] += dt * vy;
      xi[2] += dt * vz;
      if (periodicX) PeriodicBox::wrapCoordinate(xi[0], loX, hiX);
      if (periodicY) PeriodicBox::wrapCoordinate(xi[1], loY, hiY);
    }
#pragma omp for schedule(static) nowait
    for (long i = 0; i < n; ++i) {
      const std::uint8_t fl = flags[i];
      if ((fl & kParticleFixed) || (fl & (kParticlePrescribed | kParticlePrescribedXOnly)) == kParticlePrescribed) continue;
      double* wi = w + 3 * i;
      if (fl & kParticleNoRotation) {
        wi[0] = wi[1] = wi[2] = 0.0;
        continue;
      }
      const double* ti = t + 3 * i;
      const double b = dt * inverseInertia[i];
      const double wx = wi[0] + b * ti[0], wy = wi[1] + b * ti[1], wz = wi[2] + b * ti[2];
      wi[0] = wx;
      wi[1] = wy;
      wi[2] = wz;
      // orientation: q <- normalize(q + dt/2 (0, w) q), first order in |w| dt (1e-4 rad per step
      // here), no trigonometry in the hot loop
      const double hx = 0.5 * dt * wx, hy = 0.5 * dt * wy, hz = 0.5 * dt * wz;
      double* qi = q + 4 * i;  // x, y, z, w
      const double ax = qi[0], ay = qi[1], az = qi[2], aw = qi[3];
      const double nw = aw - (hx * ax + hy * ay + hz * az);
      const double nx = ax + hx * aw + hy * az - hz * ay;
      const double ny = ay + hy * aw + hz * ax - hx * az;
      const double nz = az + hz * aw + hx * ay - hy * ax;
      // renormalise; |next|^2 = 1 + eps with eps ~ (|w| dt / 2)^2, where one Newton step for
      // 1/sqrt, (3 - |next|^2) / 2, is exact to ~eps^2 and needs neither sqrt nor division
      const double norm2 = nx * nx + ny * ny + nz * nz + nw * nw;
      const double scale = std::abs(norm2 - 1.0) < 1e-7 ? 0.5 * (3.0 - norm2) : 1.0 / std::sqrt(norm2);
      qi[0] = nx * scale;
      qi[1] = ny * scale;
      qi[2] = nz * scale;
      qi[3] = nw * scale;
    }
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
  for (std::size_t k = 0; k < m_pairSpring.size(); ++k) {
    const std::uint32_t i = first[k], j = second[k];
    const double reach = m_store.radius[i] + m_store.radius[j];
    const double delta = reach - m_config.periodic.minimumImage(m_store.position[i] - m_store.position[j]).norm();
    if (delta <= 0.0) continue;
    const double effR = m_store.radius[i] * m_store.radius[j] / reach;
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

std::size_t ParticleSystem::removeParticles(const std::vector<std::uint8_t>& remove) {
  const std::size_t n = m_store.size();
  if (remove.size() != n)
    throw std::logic_error("removeParticles: mask of " + std::to_string(remove.size()) + " for " + std::to_string(n) +
                           " particles");
  m_indexMap.assign(n, kIndexRemoved);
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!remove[i]) m_indexMap[i] = next++;
  const std::size_t removed = n - next;
  if (removed == 0) return 0;
  flushReleasedPairs();
  m_store.compact(m_indexMap, next);
  const bool listCurrent = m_neighbors.exclusionVersion() == m_exclusions.version();
  m_exclusions.remap(m_indexMap, next);
  m_neighbors.remap(m_indexMap, next, m_pairMap,
                    listCurrent ? m_exclusions.version() : m_neighbors.exclusionVersion());
  m_springScratch.resize(m_pairMap.size());
  for (std::size_t k = 0; k < m_pairMap.size(); ++k) m_springScratch[k] = m_pairSpring[m_pairMap[k]];
  m_pairSpring.swap(m_springScratch);
  m_chunksForBuild = ~0ull;
  for (auto& model : m_interactions) model->remapParticles(m_indexMap, next);
  for (auto& listener : m_remapListeners) listener(m_indexMap, next);
  return removed;
}

void ParticleSystem::saveState(StateWriter& out) const {
  // released pairs are flushed by whoever releases them (BondSystem) before a step ends
  if (!m_released.empty()) throw std::logic_error("ParticleSystem::saveState: released pairs not flushed");
  out.tag("particle-system");
  m_store.saveState(out);
  m_exclusions.saveState(out);
  m_neighbors.saveState(out);
  out.writeVector(m_pairSpring);
  out.write(std::uint64_t(m_activeContacts));
  out.write(std::uint8_t(m_forceRebuild));
  out.write(std::uint64_t(m_interactions.size()));
  for (const auto& model : m_interactions) model->saveState(out);
}

void ParticleSystem::loadState(StateReader& in) {
  in.expectTag("particle-system");
  m_store.loadState(in);
  m_exclusions.loadState(in);
  m_neighbors.loadState(in);
  in.readVector(m_pairSpring);
  if (m_pairSpring.size() != m_neighbors.pairCount())
    throw CheckpointError("checkpoint is corrupt: contact history and pair list differ in length");
  if (m_exclusions.particleCount() != m_store.size() || m_neighbors.rowStart().size() > m_store.size() + 1)
    throw CheckpointError("checkpoint is corrupt: particle count differs between its sections");
  m_activeContacts = std::size_t(in.read<std::uint64_t>());
  m_forceRebuild = in.read<std::uint8_t>() != 0;
  in.expectCount("particle interactions", m_interactions.size());
  for (auto& model : m_interactions) model->loadState(in);
  // derived data: recomputed from the loaded state exactly as the saved run had it
  m_prepared = false;
  prepare();
  m_chunksForBuild = ~0ull;
}

}  // namespace icebond::ice
