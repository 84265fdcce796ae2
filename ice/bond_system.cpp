#include "ice/bond_system.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "ice/bond_batch.h"
#include "ice/particle_system.h"
#include "common/validation.h"

namespace icebond::ice {

namespace {
// Below this many intact bonds the loops run on one thread: a parallel region costs more than the
// work (and on an oversubscribed machine, much more).
constexpr std::size_t kParallelBonds = 4096;
// A run of consecutive bond rows at least this long is a batch of its own, read from the rows; a
// shorter one (a sheet broken into bits) is gathered with the bonds after it into a full batch.
constexpr int kMinRowRun = 8;

// Lanes l, l + 1 of x, y, z from the vectors a (lane l) and b (lane l + 1).
[[gnu::always_inline]] inline void transposePair(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double* x,
                                                 double* y, double* z) {
#ifdef __SSE2__
  const __m128d pa = _mm_loadu_pd(a.data()), pb = _mm_loadu_pd(b.data());
  _mm_storeu_pd(x, _mm_unpacklo_pd(pa, pb));
  _mm_storeu_pd(y, _mm_unpackhi_pd(pa, pb));
  _mm_storeu_pd(z, _mm_loadh_pd(_mm_load_sd(a.data() + 2), b.data() + 2));
#else
  x[0] = a.x(); y[0] = a.y(); z[0] = a.z();
  x[1] = b.x(); y[1] = b.y(); z[1] = b.z();
#endif
}
}  // namespace

BondSystem::BondSystem(BondSystemConfig config) : m_config(std::move(config)) {
  m_criterion = m_config.criterion ? m_config.criterion : std::make_shared<BeamStressCriterion>(m_config.normalStress);
  m_beam = dynamic_cast<const BeamStressCriterion*>(m_criterion.get());
}

std::size_t BondSystem::addBond(ParticleSystem& system, std::uint32_t i, std::uint32_t j, std::uint16_t type) {
  const auto& store = system.store();
  if (i >= store.size() || j >= store.size())
    throw ParameterError("bond: particle index " + std::to_string(std::max(i, j)) + " is out of range [0, " +
                         std::to_string(store.size()) + ")");
  if (i > j) std::swap(i, j);
  const Eigen::Vector3d d = system.config().periodic.minimumImage(store.position[j] - store.position[i]);
  const double length = d.norm();
  const std::size_t b = m_bonds.add(i, j, length, d / length, type, store.radius[i], store.radius[j], store.mass[i],
                                    store.mass[j], 1.0 / store.inverseInertia[i], 1.0 / store.inverseInertia[j]);
  if (system.exclusions().particleCount() < store.size()) system.exclusions().resize(store.size());
  system.exclusions().add(i, j);
  // as much room as the store reserved (a sheet reserves its bonds exactly; push_back would double)
  if (m_active.capacity() < m_bonds.first.capacity()) m_active.reserve(m_bonds.first.capacity());
  m_active.push_back(std::uint32_t(b));
  m_chunksDirty = true;
  return b;
}

std::size_t BondSystem::evaluateBonds(ParticleSystem& system, std::uint32_t activeBegin, std::uint32_t activeEnd,
                                      Eigen::Vector3d* force, Eigen::Vector3d* torque, std::uint32_t base,
                                      double dt) {
  const auto& st = system.store();
  const PeriodicBox box = system.config().periodic;  // a local copy: force stores cannot alias it
  BondStore& B = m_bonds;
  const bool breakable = m_config.breakable;
  const BeamStressCriterion* beam = m_beam;
  const BondFailureCriterion* criterion = m_criterion.get();
  std::size_t flagged = 0;
  // loads onto both particles
  auto addLoads = [&](std::uint32_t b, const Eigen::Vector3d& forceOnJ, const Eigen::Vector3d& torqueOnI,
                      const Eigen::Vector3d& torqueOnJ) {
    const std::uint32_t i = B.first[b] - base, j = B.second[b] - base;
    force[i] -= forceOnJ;
    force[j] += forceOnJ;
    torque[i] += torqueOnI;
    torque[j] += torqueOnJ;
  };
  // the stress test's outcome: the bond flagged when it failed (sigma, tau and mode are not stored:
  // assessment() recomputes them from the state)
  auto flagIfFailed = [&](std::uint32_t b, BondFailureMode mode) {
    if (breakable && mode != BondFailureMode::None) {
      B.status[b] = BondStatus::Flagged;
      ++flagged;
    }
  };
  auto assess = [&](std::uint32_t b, double shearMagnitude, double bendMagnitude) {
    const BondLoadMeasure m = loadMeasure(b, shearMagnitude, bendMagnitude);
    return beam ? beam->assess(m) : criterion->assess(m);
  };
  // the scalar law, for bonds that turned too far in one step for the batch's series
  auto scalarBond = [&](std::uint32_t b) {
    const std::uint32_t i = B.first[b], j = B.second[b];
    BondKinematics k;
    k.separation = box.minimumImage(st.position[j] - st.position[i]);
    k.radiusI = st.radius[i];
    k.radiusJ = st.radius[j];
    k.velocityI = st.velocity[i];
    k.velocityJ = st.velocity[j];
    k.angularVelocityI = st.angularVelocity[i];
    k.angularVelocityJ = st.angularVelocity[j];
    const BondUpdate u = advanceParallelBond(B.state(b), k, B.stiffness(b), dt);
    B.setState(b, u.state);
    const BondLoads loads = parallelBondLoads(u, B.damping(b));
    addLoads(b, loads.forceOnJ, loads.torqueOnI, loads.torqueOnJ);
    flagIfFailed(b, assess(b, u.state.shearForce.norm(), u.state.bendMoment.norm()).mode);
  };
  BondBatch batch;  // on the stack: one per thread
  const BondLaneConstants* lanes = m_laneConstants.data();
  batch.uniformConstants = m_laneConstants.size() == 1;
  if (batch.uniformConstants) batch.uniform = lanes[0];
  batch.absoluteNormalStress = beam && beam->measure() == NormalStressMeasure::Absolute;
  // the rows as local pointers: the stores of the write-back (doubles, and the status byte, which
  // may alias anything) then do not make the compiler reload them lane by lane
  const std::uint32_t* active = m_active.data();
  const std::uint32_t* first = B.first.data();
  const std::uint32_t* second = B.second.data();
  const std::uint32_t* constantsIndex = B.constantsIndex.data();
  const double* restLength = B.restLength.data();
  const Eigen::Vector3d* position = st.position.data();
  const Eigen::Vector3d* velocity = st.velocity.data();
  const Eigen::Vector3d* angularVelocity = st.angularVelocity.data();
  const double* radius = st.radius.data();
  double *nx = B.normal.x.data(), *ny = B.normal.y.data(), *nz = B.normal.z.data();
  double *fsx = B.shearForce.x.data(), *fsy = B.shearForce.y.data(), *fsz = B.shearForce.z.data();
  double *mbx = B.bendMoment.x.data(), *mby = B.bendMoment.y.data(), *mbz = B.bendMoment.z.data();
  double* normalForce = B.normalForce.data();
  double* twistMoment = B.twistMoment.data();
  BondStatus* status = B.status.data();
  const bool periodicX = box.periodicX, periodicY = box.periodicY;
  const double lengthX = box.lengthX(), lengthY = box.lengthY();
  // the batch's state back into the store's rows (a batch not evaluated in place)
  auto writeState = [&](int l) {
    const std::uint32_t b = batch.bond[l];
    nx[b] = batch.nx[l]; ny[b] = batch.ny[l]; nz[b] = batch.nz[l];
    normalForce[b] = batch.normalForce[l];
    fsx[b] = batch.fsx[l]; fsy[b] = batch.fsy[l]; fsz[b] = batch.fsz[l];
    twistMoment[b] = batch.twist[l];
    mbx[b] = batch.mbx[l]; mby[b] = batch.mby[l]; mbz[b] = batch.mbz[l];
  };
  // a batch with a lane that needs the scalar law: lane by lane, as the scalar path interleaves (the
  // store's row of a lane handed back still holds the old state, which the scalar law starts from)
  auto flushMixed = [&] {
    for (int l = 0; l < batch.count; ++l) {
      const std::uint32_t b = batch.bond[l];
      if (batch.needsScalar[l] != 0.0) {
        scalarBond(b);
        continue;
      }
      writeState(l);
      addLoads(b, Eigen::Vector3d(batch.fjx[l], batch.fjy[l], batch.fjz[l]),
               Eigen::Vector3d(batch.tix[l], batch.tiy[l], batch.tiz[l]),
               Eigen::Vector3d(batch.tjx[l], batch.tjy[l], batch.tjz[l]));
      flagIfFailed(b, beam ? BondFailureMode(int(batch.mode[l])) : assess(b, batch.shearMagnitude[l], batch.bendMagnitude[l]).mode);
    }
  };
  // lanes' particle state: separation, radii, velocities; two lanes at a time, then in a periodic
  // box the minimum image over the lanes (PeriodicBox::minimumImageAxis's operations as selects, so
  // the same values; it had made a periodic sheet's gather run one lane at a time, with branches)
  const double halfX = 0.5 * lengthX, halfY = 0.5 * lengthY;
  auto gatherParticles = [&](int count) {
    int l = 0;
    for (; l + 2 <= count; l += 2) {
      const std::uint32_t i0 = batch.first[l], j0 = batch.second[l];
      const std::uint32_t i1 = batch.first[l + 1], j1 = batch.second[l + 1];
#ifdef __SSE2__
      const __m128d pi0 = _mm_loadu_pd(position[i0].data()), pj0 = _mm_loadu_pd(position[j0].data());
      const __m128d pi1 = _mm_loadu_pd(position[i1].data()), pj1 = _mm_loadu_pd(position[j1].data());
      const __m128d s0 = _mm_sub_pd(pj0, pi0), s1 = _mm_sub_pd(pj1, pi1);
      _mm_storeu_pd(batch.sx + l, _mm_unpacklo_pd(s0, s1));
      _mm_storeu_pd(batch.sy + l, _mm_unpackhi_pd(s0, s1));
      const __m128d zi = _mm_loadh_pd(_mm_load_sd(position[i0].data() + 2), position[i1].data() + 2);
      const __m128d zj = _mm_loadh_pd(_mm_load_sd(position[j0].data() + 2), position[j1].data() + 2);
      _mm_storeu_pd(batch.sz + l, _mm_sub_pd(zj, zi));
      _mm_storeu_pd(batch.ri + l, _mm_loadh_pd(_mm_load_sd(radius + i0), radius + i1));
      _mm_storeu_pd(batch.rj + l, _mm_loadh_pd(_mm_load_sd(radius + j0), radius + j1));
#else
      for (int k = 0; k < 2; ++k) {
        const std::uint32_t i = k ? i1 : i0, j = k ? j1 : j0;
        batch.sx[l + k] = position[j].x() - position[i].x();
        batch.sy[l + k] = position[j].y() - position[i].y();
        batch.sz[l + k] = position[j].z() - position[i].z();
        batch.ri[l + k] = radius[i];
        batch.rj[l + k] = radius[j];
      }
#endif
      transposePair(velocity[i0], velocity[i1], batch.vix + l, batch.viy + l, batch.viz + l);
      transposePair(velocity[j0], velocity[j1], batch.vjx + l, batch.vjy + l, batch.vjz + l);
      transposePair(angularVelocity[i0], angularVelocity[i1], batch.wix + l, batch.wiy + l, batch.wiz + l);
      transposePair(angularVelocity[j0], angularVelocity[j1], batch.wjx + l, batch.wjy + l, batch.wjz + l);
    }
    for (; l < count; ++l) {
      const std::uint32_t i = batch.first[l], j = batch.second[l];
      const Eigen::Vector3d &pi = position[i], &pj = position[j];
      batch.sx[l] = pj.x() - pi.x(); batch.sy[l] = pj.y() - pi.y(); batch.sz[l] = pj.z() - pi.z();
      batch.ri[l] = radius[i]; batch.rj[l] = radius[j];
      const Eigen::Vector3d &vi = velocity[i], &vj = velocity[j];
      const Eigen::Vector3d &wi = angularVelocity[i], &wj = angularVelocity[j];
      batch.vix[l] = vi.x(); batch.viy[l] = vi.y(); batch.viz[l] = vi.z();
      batch.vjx[l] = vj.x(); batch.vjy[l] = vj.y(); batch.vjz[l] = vj.z();
      batch.wix[l] = wi.x(); batch.wiy[l] = wi.y(); batch.wiz[l] = wi.z();
      batch.wjx[l] = wj.x(); batch.wjy[l] = wj.y(); batch.wjz[l] = wj.z();
    }
    if (periodicX) PeriodicBox::minimumImageLanes(batch.sx, count, lengthX, halfX);
    if (periodicY) PeriodicBox::minimumImageLanes(batch.sy, count, lengthY, halfY);
  };
  int count = 0;
  for (std::uint32_t a0 = activeBegin; a0 < activeEnd; a0 += std::uint32_t(count)) {
    count = int(std::min<std::uint32_t>(kBondBatchSize, activeEnd - a0));
    // gather: the bond's pair (and its state, unless the law reads the store's rows), then its
    // particles' state
    const std::uint32_t b0 = active[a0];
    // a batch of consecutive rows (an intact sheet): the law reads the store's rows. Where broken
    // bonds left holes, a run of at least kMinRowRun rows up to the hole is such a batch too
    bool consecutive = active[a0 + std::uint32_t(count - 1)] - b0 == std::uint32_t(count - 1);
    if (!consecutive) {
      int run = 1;
      while (run < count && active[a0 + std::uint32_t(run)] == b0 + std::uint32_t(run)) ++run;
      if (run >= kMinRowRun) {
        count = run;
        consecutive = true;
      }
    }
    batch.count = count;
    BondStateLanes state;
    if (consecutive) {
      for (int l = 0; l < count; ++l) batch.bond[l] = b0 + std::uint32_t(l);
      std::memcpy(batch.first, first + b0, sizeof(std::uint32_t) * std::size_t(count));
      std::memcpy(batch.second, second + b0, sizeof(std::uint32_t) * std::size_t(count));
      state = {restLength + b0, nx + b0,  ny + b0,  nz + b0,  fsx + b0,        fsy + b0,
               fsz + b0,        mbx + b0, mby + b0, mbz + b0, twistMoment + b0};
    } else {
      for (int l = 0; l < count; ++l) {
        const std::uint32_t b = active[a0 + std::uint32_t(l)];
        batch.bond[l] = b;
        batch.first[l] = first[b];
        batch.second[l] = second[b];
        batch.restLength[l] = restLength[b];
        batch.nx[l] = nx[b]; batch.ny[l] = ny[b]; batch.nz[l] = nz[b];
        batch.fsx[l] = fsx[b]; batch.fsy[l] = fsy[b]; batch.fsz[l] = fsz[b];
        batch.mbx[l] = mbx[b]; batch.mby[l] = mby[b]; batch.mbz[l] = mbz[b];
        batch.twist[l] = twistMoment[b];
      }
      state = ownStateLanes(batch);
    }
    if (!batch.uniformConstants)
      for (int l = 0; l < count; ++l) setLaneConstants(batch, l, lanes[constantsIndex[batch.bond[l]]]);
    gatherParticles(count);
    evaluateBondBatch(batch, state, dt);
    // any lane for the scalar law (needsScalar is +0.0 or 1.0: OR of the bit patterns)
    std::uint64_t anyScalar = 0;
    for (int l = 0; l < count; ++l) {
      std::uint64_t bits;
      std::memcpy(&bits, &batch.needsScalar[l], sizeof bits);
      anyScalar |= bits;
    }
    if (anyScalar != 0) {
      flushMixed();
      continue;
    }
    // write-back: state (consecutive rows as blocks), loads onto both particles (in bond order), flags
    if (consecutive) {
      const std::size_t bytes = sizeof(double) * std::size_t(count);
      double* rows[11] = {nx + b0,  ny + b0,  nz + b0,  fsx + b0,         fsy + b0,        fsz + b0,
                          mbx + b0, mby + b0, mbz + b0, twistMoment + b0, normalForce + b0};
      const double* lanesOut[11] = {batch.nx,  batch.ny,  batch.nz,  batch.fsx,   batch.fsy,        batch.fsz,
                                    batch.mbx, batch.mby, batch.mbz, batch.twist, batch.normalForce};
      if (count == kBondBatchSize)
        for (int k = 0; k < 11; ++k) std::memcpy(rows[k], lanesOut[k], sizeof(double) * kBondBatchSize);
      else
        for (int k = 0; k < 11; ++k) std::memcpy(rows[k], lanesOut[k], bytes);
    } else {
      for (int l = 0; l < count; ++l) writeState(l);
    }
    for (int l = 0; l < count; ++l) {
      const std::uint32_t i = batch.first[l] - base, j = batch.second[l] - base;
      const Eigen::Vector3d forceOnJ(batch.fjx[l], batch.fjy[l], batch.fjz[l]);
      force[i] -= forceOnJ;
      force[j] += forceOnJ;
      torque[i] += Eigen::Vector3d(batch.tix[l], batch.tiy[l], batch.tiz[l]);
      torque[j] += Eigen::Vector3d(batch.tjx[l], batch.tjy[l], batch.tjz[l]);
    }
    if (beam) {  // the batch ran the default criterion: any failed lane (mode +0.0, 1.0 or 2.0: OR of the bits)
      std::uint64_t anyFailed = 0;
      for (int l = 0; l < count; ++l) {
        std::uint64_t bits;
        std::memcpy(&bits, &batch.mode[l], sizeof bits);
        anyFailed |= bits;
      }
      if (breakable && anyFailed != 0)
        for (int l = 0; l < count; ++l)
          if (batch.mode[l] != 0.0) {
            status[batch.bond[l]] = BondStatus::Flagged;
            ++flagged;
          }
    } else {  // any other criterion is called here
      for (int l = 0; l < count; ++l) {
        const std::uint32_t b = batch.bond[l];
        flagIfFailed(b, assess(b, batch.shearMagnitude[l], batch.bendMagnitude[l]).mode);
      }
    }
  }
  return flagged;
}

void BondSystem::refreshLaneConstants() {
  const BondStore& B = m_bonds;
  if (m_laneConstantsVersion == B.constantsVersion()) return;
  m_laneConstants.assign(B.constants.size(), BondLaneConstants{});
  std::vector<char> filled(B.constants.size(), 0);
  for (std::size_t b = 0; b < B.size(); ++b) {  // a row belongs to one type (it is part of the row's key)
    const std::uint32_t r = B.constantsIndex[b];
    if (filled[r]) continue;
    filled[r] = 1;
    const BondConstants& c = B.constants[r];
    const BondType& t = B.types[B.type[b]];
    m_laneConstants[r] = {c.stiffness.normal, c.stiffness.shear, c.stiffness.twist, c.stiffness.bend,
                          c.damping.normal,   c.damping.shear,   c.damping.twist,   c.damping.bend,
                          c.section.area,     c.section.radius,  c.section.inertia, c.section.polarInertia,
                          t.tensileStrength,  t.shearStrength};
  }
  m_laneConstantsVersion = B.constantsVersion();
}

void BondSystem::addForces(ParticleSystem& system, double dt) {
  auto& st = system.store();
  refreshLaneConstants();
  const std::uint32_t na = std::uint32_t(m_active.size());
  const int threads = threadsFor(na, kParallelBonds);
  if (threads <= 1) {
    m_flagged = evaluateBonds(system, 0, na, st.force.data(), st.torque.data(), 0, dt);
  } else {
    if (m_chunksDirty || m_chunks.chunkCount() != threads) {
      m_chunks.partition(
          na, threads, [](std::uint32_t a) { return a; },
          [&](std::uint32_t a, auto&& mark) {
            mark(m_bonds.first[m_active[a]]);
            mark(m_bonds.second[m_active[a]]);
          });
      m_chunksDirty = false;
    }
    m_flagged = m_chunks.run(st.force, st.torque,
                             [&](std::uint32_t begin, std::uint32_t end, Eigen::Vector3d* force,
                                 Eigen::Vector3d* torque, std::uint32_t base) {
                               return evaluateBonds(system, begin, end, force, torque, base, dt);
                             });
  }
  m_updates += std::uint64_t(na);
}

BondLoadMeasure BondSystem::loadMeasure(std::size_t b, double shearMagnitude, double bendMagnitude) const {
  const BondType& t = m_bonds.types[m_bonds.type[b]];
  return {m_bonds.normalForce[b], shearMagnitude,      std::abs(m_bonds.twistMoment[b]), bendMagnitude,
          m_bonds.section(b),     t.tensileStrength, t.shearStrength};
}

BondAssessment BondSystem::assessment(std::size_t b) const {
  if (b >= m_bonds.size()) throw ParameterError("assessment: bond " + std::to_string(b) + " does not exist");
  return m_criterion->assess(loadMeasure(b, m_bonds.shearForce[b].norm(), m_bonds.bendMoment[b].norm()));
}

void BondSystem::recordBreak(ParticleSystem& system, std::uint32_t b, double time, bool failed) {
  const auto& st = system.store();
  const std::uint32_t i = m_bonds.first[b], j = m_bonds.second[b];
  const Eigen::Vector3d d = system.config().periodic.minimumImage(st.position[j] - st.position[i]);
  BondBreakEvent e;
  e.time = time;
  e.first = st.id[i];
  e.second = st.id[j];
  e.position = st.position[i] + d * (st.radius[i] / (st.radius[i] + st.radius[j]));
  const BondAssessment stress = assessment(b);
  e.mode = failed ? stress.mode : BondFailureMode::None;
  e.sigma = stress.sigma;
  e.tau = stress.tau;
  m_events.push_back(e);
  m_bonds.status[b] = BondStatus::Broken;
  system.releasePair(i, j);  // contact takes the pair over (flushReleasedPairs)
  ++m_brokenCount;
  m_chunksDirty = true;
}

void BondSystem::breakBond(ParticleSystem& system, std::size_t b, double time) {
  if (b >= m_bonds.size()) throw ParameterError("breakBond: bond " + std::to_string(b) + " does not exist");
  if (m_bonds.status[b] == BondStatus::Broken) return;
  const bool flagged = m_bonds.status[b] == BondStatus::Flagged;
  if (flagged && m_flagged > 0) --m_flagged;
  recordBreak(system, std::uint32_t(b), time, flagged);
  system.flushReleasedPairs();
  std::size_t w = 0;  // drop from the active list (kept ascending)
  for (std::size_t a = 0; a < m_active.size(); ++a)
    if (m_active[a] != b) m_active[w++] = m_active[a];
  m_active.resize(w);
  m_chunksDirty = true;
}

void BondSystem::commit(ParticleSystem& system, double time) {
  if (m_flagged == 0) return;
  std::size_t w = 0;
  for (std::size_t a = 0; a < m_active.size(); ++a) {
    const std::uint32_t b = m_active[a];
    if (m_bonds.status[b] == BondStatus::Flagged)
      recordBreak(system, b, time, true);
    else
      m_active[w++] = b;
  }
  m_active.resize(w);
  m_flagged = 0;
  m_chunksDirty = true;
  system.flushReleasedPairs();
}

void BondSystem::intactBondsPerParticle(std::size_t particleCount, std::vector<double>& out) const {
  out.assign(particleCount, 0.0);
  for (std::uint32_t b : m_active) {
    if (m_bonds.first[b] < particleCount) out[m_bonds.first[b]] += 1.0;
    if (m_bonds.second[b] < particleCount) out[m_bonds.second[b]] += 1.0;
  }
}

void BondSystem::pieceIds(const std::vector<std::uint64_t>& ids, std::vector<double>& out) const {
  const std::size_t n = ids.size();
  std::vector<std::uint32_t> parent(n);
  for (std::size_t p = 0; p < n; ++p) parent[p] = std::uint32_t(p);
  auto root = [&](std::uint32_t p) {
    while (parent[p] != p) p = parent[p] = parent[parent[p]];  // path halving
    return p;
  };
  for (std::uint32_t b : m_active) {
    const std::uint32_t i = m_bonds.first[b], j = m_bonds.second[b];
    if (i >= n || j >= n) continue;
    const std::uint32_t ri = root(i), rj = root(j);
    if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
  }
  std::vector<std::uint64_t> smallest(n, ~std::uint64_t(0));
  for (std::size_t p = 0; p < n; ++p) {
    std::uint64_t& s = smallest[root(std::uint32_t(p))];
    s = std::min(s, ids[p]);
  }
  out.resize(n);
  for (std::size_t p = 0; p < n; ++p) out[p] = double(smallest[root(std::uint32_t(p))]);
}

double BondSystem::advisedTimeStep(const ParticleSystem& system) const {
  const auto& st = system.store();
  std::vector<double> kt(st.size(), 0.0), kr(st.size(), 0.0);
  for (std::uint32_t b : m_active) {
    const std::uint32_t i = m_bonds.first[b], j = m_bonds.second[b];
    const BondStiffness& k = m_bonds.stiffness(b);
    kt[i] += k.normal + k.shear;
    kt[j] += k.normal + k.shear;
    kr[i] += k.bend + k.twist + k.shear * st.radius[i] * st.radius[i];
    kr[j] += k.bend + k.twist + k.shear * st.radius[j] * st.radius[j];
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < st.size(); ++p) {
    if (kt[p] > 0) best = std::min(best, std::sqrt(st.mass[p] / kt[p]));
    if (kr[p] > 0) best = std::min(best, std::sqrt(1.0 / (st.inverseInertia[p] * kr[p])));
  }
  return 0.4 * best;
}

double BondSystem::elasticEnergy(const ParticleSystem& system) const {
  (void)system;
  double e = 0.0;
  for (std::uint32_t b : m_active) {
    const BondStiffness& k = m_bonds.stiffness(b);
    e += 0.5 * m_bonds.normalForce[b] * m_bonds.normalForce[b] / k.normal +
         0.5 * m_bonds.shearForce[b].squaredNorm() / k.shear +
         0.5 * m_bonds.twistMoment[b] * m_bonds.twistMoment[b] / k.twist +
         0.5 * m_bonds.bendMoment[b].squaredNorm() / k.bend;
  }
  return e;
}

void BondSystem::remapParticles(const IndexMap& oldToNew, std::size_t newCount) {
  (void)newCount;
  BondStore& B = m_bonds;
  m_keep.assign(B.size(), kIndexRemoved);
  std::uint32_t kept = 0;
  for (std::size_t b = 0; b < B.size(); ++b) {
    if (B.status[b] == BondStatus::Broken) continue;
    const std::uint32_t i = oldToNew[B.first[b]], j = oldToNew[B.second[b]];
    if (i == kIndexRemoved || j == kIndexRemoved) {
      ++m_removedCount;
      continue;
    }
    B.first[b] = i;  // the map keeps the order: still i < j
    B.second[b] = j;
    m_keep[b] = kept++;
  }
  B.compact(m_keep, kept);
  // every kept bond is intact (breaks were committed before any removal): the active list is all rows
  m_active.resize(kept);
  for (std::uint32_t b = 0; b < kept; ++b) m_active[b] = b;
  m_chunksDirty = true;
}

void BondSystem::saveState(StateWriter& out) const {
  out.tag("bond-system");
  m_bonds.saveState(out);
  out.writeVector(m_active);
  out.write(std::uint64_t(m_flagged));
  out.write(std::uint64_t(m_brokenCount));
  out.write(std::uint64_t(m_removedCount));
  out.write(m_updates);
  out.writeVector(m_events);
}

void BondSystem::loadState(StateReader& in) {
  in.expectTag("bond-system");
  m_bonds.loadState(in);
  in.readVector(m_active);
  for (std::uint32_t b : m_active)
    if (b >= m_bonds.size()) throw CheckpointError("checkpoint is corrupt: an active bond does not exist");
  m_flagged = std::size_t(in.read<std::uint64_t>());
  m_brokenCount = std::size_t(in.read<std::uint64_t>());
  m_removedCount = std::size_t(in.read<std::uint64_t>());
  in.read(m_updates);
  in.readVector(m_events);
  m_chunksDirty = true;
  m_laneConstantsVersion = ~std::uint64_t(0);
}

}  // namespace icebond::ice
