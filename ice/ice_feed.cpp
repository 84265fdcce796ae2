#include "ice/ice_feed.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "ice/bond_system.h"
#include "ice/particle_system.h"
#include "common/validation.h"

namespace icebond::ice {

void IceFeedConfig::validate() const {
  requireRange("ice-speed", speed, 0.0, true, 100.0, true);
  requireRange("driven-rows", drivenColumns, 1, true, 1000, true);
  requireRange("ice-ramp-time", rampTime, 0.0, true, 1e4, true);
  requireRange("touch tolerance", touchTolerance, 0.0, true, 0.1, true);
  if (beyondSheet()) {
    requireRange("beyond sheet: characteristic length", beyond.characteristicLength, 0.0, false, 1e6, true);
    requireRange("beyond sheet: row width", beyond.rowWidth, 0.0, false, 1e6, true);
    if (pushAlongXOnly)
      throw ParameterError("ice feed: the beyond sheet (feed-push = sheet) and the x-only push exclude each other");
  }
  if (!(removeBeyondX == removeBeyondX) || !(removeBeyondAbsY > 0))
    throw ParameterError("ice feed: removal limits must be numbers (x) and positive (|y|)");
}

IceFeed::IceFeed(IceFeedConfig config, std::shared_ptr<BondSystem> bonds)
    : m_config(config), m_bonds(std::move(bonds)), m_driveSpeed(config.speed) {
  m_config.validate();
  if (!m_bonds) throw ParameterError("ice feed: no bond system");
}

void IceFeed::attachSheet(ParticleSystem& system, const IceSheetInfo& sheet) {
  if (sheet.column.size() != sheet.particleCount)
    throw std::logic_error("ice feed: the sheet carries no lattice columns");
  auto& st = system.store();
  m_pitch = sheet.diameter;
  m_bondType = sheet.bondType;
  std::map<int, std::vector<std::uint32_t>> columns;  // ordered by k: upstream first
  for (std::size_t q = 0; q < sheet.particleCount; ++q)
    columns[sheet.column[q]].push_back(std::uint32_t(sheet.firstParticle + q));
  if (int(columns.size()) < m_config.drivenColumns + 1)
    throw ParameterError("ice feed: the sheet has " + std::to_string(columns.size()) +
                         " lattice columns; it needs more than driven-rows = " + std::to_string(m_config.drivenColumns));
  m_driven.clear();
  for (auto it = columns.begin(); int(m_driven.size()) < m_config.drivenColumns; ++it) {
    for (std::uint32_t p : it->second) st.flags[p] |= drivenFlags();
    m_driven.push_back(it->second);
  }
  m_boundaryX = 1e300;
  for (std::uint32_t p : m_driven.front()) m_boundaryX = std::min(m_boundaryX, st.position[p].x());
  m_section.clear();
  m_restZ.clear();
  if (!m_config.beyondSheet()) return;
  // sections: the lattice rows (y = y0 + row p, the odd layers shifted by p / 3 < p)
  const double rowPitch = sheet.diameter * std::sqrt(3.0) / 2.0;
  double y0 = 1e300;
  for (const auto& column : m_driven)
    for (std::uint32_t p : column) y0 = std::min(y0, st.position[p].y());
  std::uint32_t sections = 0;
  for (const auto& column : m_driven) {
    std::vector<std::uint32_t> ids;
    for (std::uint32_t p : column) {
      ids.push_back(std::uint32_t(std::floor((st.position[p].y() - y0) / rowPitch + 1e-6)));
      sections = std::max(sections, ids.back() + 1);
    }
    m_section.push_back(std::move(ids));
  }
  std::vector<double> mass(sections, 0.0);
  m_restZ.assign(sections, 0.0);
  for (std::size_t c = 0; c < m_driven.size(); ++c)
    for (std::size_t q = 0; q < m_driven[c].size(); ++q) {
      const std::uint32_t p = m_driven[c][q], s = m_section[c][q];
      mass[s] += st.mass[p];
      m_restZ[s] += st.mass[p] * st.position[p].z();
    }
  for (std::uint32_t s = 0; s < sections; ++s) m_restZ[s] = mass[s] > 0.0 ? m_restZ[s] / mass[s] : 0.0;
}

void IceFeed::semiInfiniteEndLoads(double k, double l, double heave, double slope, double& force, double& moment) {
  const double beta = 1.0 / (std::sqrt(2.0) * l);
  force = -(k / beta) * (heave + slope / (2.0 * beta));
  moment = -(k / beta) * (heave / (2.0 * beta) + slope / (2.0 * beta * beta));
}

void IceFeed::addForces(ParticleSystem& system, double dt) {
  if (!m_config.beyondSheet() || m_driven.empty()) return;
  auto& st = system.store();
  const std::size_t sections = m_restZ.size();
  m_sums.assign(sections, SectionSums{});
  m_ends.assign(sections, SectionEnd{});
  // the sections' heave, rotation about y (the particles' mean: bonds hold them together), x momentum
  // and x force, in a fixed order
  for (std::size_t c = 0; c < m_driven.size(); ++c)
    for (std::size_t q = 0; q < m_driven[c].size(); ++q) {
      const std::uint32_t p = m_driven[c][q], s = m_section[c][q];
      const double m = st.mass[p];
      const Eigen::Quaterniond& o = st.orientation[p];
      SectionSums& sum = m_sums[s];
      sum.mass += m;
      sum.massZ += m * st.position[p].z();
      sum.momentumX += m * st.velocity[p].x();
      sum.forceX += st.force[p].x();
      sum.rotation += 2.0 * std::atan2(o.y(), o.w());
      sum.count += 1.0;
    }
  // the beyond sheet begins at the lattice's continuum edge, half a pitch upstream of the edge column:
  // a = n D / 2 upstream of a section's centroid, n the driven columns. Its heave there is w + a phi, and
  // its end force F and moment M act on the centroid as F and M + a F
  const double k = m_config.beyond.foundationModulus * m_config.beyond.rowWidth;
  const double lever = 0.5 * double(m_config.drivenColumns) * m_pitch;
  for (std::size_t s = 0; s < sections; ++s) {
    const SectionSums& sum = m_sums[s];
    if (sum.count == 0.0) continue;
    SectionEnd& e = m_ends[s];
    // a rotation about +y lowers the downstream side: the slope into the beyond sheet (along -x) is +rotation
    e.rotation = sum.rotation / sum.count;
    e.heave = sum.massZ / sum.mass - m_restZ[s] + lever * e.rotation;
    semiInfiniteEndLoads(k, m_config.beyond.characteristicLength, e.heave, e.rotation, e.force, e.moment);
    e.moment += lever * e.force;
  }
  // the end loads (heave force by mass, moment shared equally), and the x drive: each section's x
  // force made m (v - vx_mean) / dt, so that its mean x velocity is the drift speed after this step
  for (std::size_t c = 0; c < m_driven.size(); ++c)
    for (std::size_t q = 0; q < m_driven[c].size(); ++q) {
      const std::uint32_t p = m_driven[c][q], s = m_section[c][q];
      const SectionSums& sum = m_sums[s];
      const double m = st.mass[p], share = m / sum.mass;
      const double meanVx = sum.momentumX / sum.mass;
      st.force[p].x() += m * (m_driveSpeed - meanVx) / dt - share * sum.forceX;
      st.force[p].z() += share * m_ends[s].force;
      st.torque[p].y() += m_ends[s].moment / sum.count;
    }
}

double IceFeed::speedAt(double time) const {
  if (!(m_config.rampTime > 0.0) || time >= m_config.rampTime) return m_config.speed;
  const double s = std::max(0.0, time / m_config.rampTime);
  return m_config.speed * s * s * (3.0 - 2.0 * s);
}

void IceFeed::drive(ParticleSystem& system, double speed) {
  m_driveSpeed = speed;
  if (m_config.beyondSheet()) return;  // addForces drives the sections
  auto& v = system.store().velocity;
  for (const auto& column : m_driven)
    for (std::uint32_t p : column) v[p].x() = speed;
}

void IceFeed::commit(ParticleSystem& system, double) {
  auto& st = system.store();
  // removal: downstream, and beyond free lateral edges
  const long n = long(st.size());
  m_remove.resize(std::size_t(n));
  // split over particles as integration is: each core reads the positions it writes (read on one
  // core, every line of the other core's share had to be fetched back before the next integration)
  const double beyondX = m_config.removeBeyondX, beyondAbsY = m_config.removeBeyondAbsY;
  const Eigen::Vector3d* position = st.position.data();
  const std::uint8_t* flags = st.flags.data();
  std::uint8_t* remove = m_remove.data();
  int any = 0;
#pragma omp parallel for schedule(static) reduction(| : any) if (n > 1024)
  for (long i = 0; i < n; ++i) {
    const Eigen::Vector3d& x = position[i];
    // never the driven edge (nor another prescribed particle)
    const bool out = (x.x() > beyondX || std::abs(x.y()) > beyondAbsY) &&
                     !(flags[i] & (kParticleFeedEdge | kParticlePrescribed));
    remove[i] = out;
    any |= int(out);
  }
  if (any) {
    for (long i = 0; i < n; ++i)
      if (remove[i]) m_removedMass += st.mass[std::size_t(i)];  // in index order: the same sum on any thread count
    m_removedParticles += system.removeParticles(m_remove);
  }
  // insertion: the edge has moved one pitch past the boundary
  if (!m_config.insert || m_driven.empty() || m_driven.front().empty()) return;
  double edgeX = 1e300;
  for (std::uint32_t p : m_driven.front()) edgeX = std::min(edgeX, st.position[p].x());
  if (edgeX - m_pitch >= m_boundaryX - 1e-9 * m_pitch) insertColumn(system);
}

void IceFeed::insertColumn(ParticleSystem& system) {
  auto& st = system.store();
  const PeriodicBox& box = system.config().periodic;
  const std::vector<std::uint32_t> edge = m_driven.front();
  const bool sections = m_config.beyondSheet();
  std::vector<std::uint32_t> fresh;
  fresh.reserve(edge.size());
  for (std::uint32_t e : edge) {
    Eigen::Vector3d c = st.position[e];
    c.x() -= m_pitch;
    const std::size_t p = system.addParticle(c, st.radius[e], st.material[e]);
    st.velocity[p] = st.velocity[e];
    st.orientation[p] = st.orientation[e];
    st.flags[p] = drivenFlags();
    fresh.push_back(std::uint32_t(p));
  }
  // bonds: new-new and new-edge pairs that touch (the column's own pattern; the rest of the sheet
  // is more than D away), at their current distance as rest length
  const double reach = 2.0 * st.radius[edge.front()] * (1.0 + m_config.touchTolerance);
  const double reach2 = reach * reach;
  for (std::size_t a = 0; a < fresh.size(); ++a) {
    const std::uint32_t i = fresh[a];
    for (std::size_t b = a + 1; b < fresh.size(); ++b)
      if (box.minimumImage(st.position[fresh[b]] - st.position[i]).squaredNorm() <= reach2)
        m_bonds->addBond(system, i, fresh[b], m_bondType);
    for (std::uint32_t j : edge)
      if (box.minimumImage(st.position[j] - st.position[i]).squaredNorm() <= reach2)
        m_bonds->addBond(system, i, j, m_bondType);
  }
  // the new column drives; the oldest driven column floats free
  for (std::uint32_t p : m_driven.back()) st.flags[p] &= std::uint8_t(~drivenFlags());
  m_driven.pop_back();
  m_driven.insert(m_driven.begin(), std::move(fresh));
  if (sections) {  // the new column's particles are copies of the edge's: the same sections
    std::vector<std::uint32_t> ids = m_section.front();
    m_section.pop_back();
    m_section.insert(m_section.begin(), std::move(ids));
  }
  m_fedParticles += edge.size();
  ++m_fedColumns;
}

void IceFeed::remapParticles(const IndexMap& oldToNew, std::size_t) {
  const bool sections = m_config.beyondSheet();
  for (std::size_t c = 0; c < m_driven.size(); ++c) {
    auto& column = m_driven[c];
    std::size_t w = 0;
    for (std::size_t q = 0; q < column.size(); ++q)
      if (oldToNew[column[q]] != kIndexRemoved) {
        if (sections) m_section[c][w] = m_section[c][q];
        column[w++] = oldToNew[column[q]];
      }
    column.resize(w);
    if (sections) m_section[c].resize(w);
  }
}

void IceFeed::saveState(StateWriter& out) const {
  out.tag("ice-feed");
  out.write(m_pitch);
  out.write(m_boundaryX);
  out.write(m_bondType);
  out.write(std::uint64_t(m_driven.size()));
  for (const auto& c : m_driven) out.writeVector(c);
  out.write(m_fedParticles);
  out.write(m_fedColumns);
  out.write(m_removedParticles);
  out.write(m_removedMass);
  if (m_config.beyondSheet()) {  // (absent otherwise: the rigid and x pushes' checkpoints are unchanged)
    for (const auto& c : m_section) out.writeVector(c);
    out.writeVector(m_restZ);
    out.write(m_driveSpeed);
  }
}

void IceFeed::loadState(StateReader& in) {
  in.expectTag("ice-feed");
  in.read(m_pitch);
  in.read(m_boundaryX);
  in.read(m_bondType);
  in.expectCount("driven columns", std::uint64_t(m_config.drivenColumns));
  m_driven.resize(std::size_t(m_config.drivenColumns));
  for (auto& c : m_driven) in.readVector(c);
  in.read(m_fedParticles);
  in.read(m_fedColumns);
  in.read(m_removedParticles);
  in.read(m_removedMass);
  if (m_config.beyondSheet()) {
    m_section.resize(m_driven.size());
    for (auto& c : m_section) in.readVector(c);
    in.readVector(m_restZ);
    in.read(m_driveSpeed);
  }
}

}  // namespace icebond::ice
