#include "ice/ice_feed.h"

#include <algorithm>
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
  if (!(removeBeyondX == removeBeyondX) || !(removeBeyondAbsY > 0))
    throw ParameterError("ice feed: removal limits must be numbers (x) and positive (|y|)");
}

IceFeed::IceFeed(IceFeedConfig config, std::shared_ptr<BondSystem> bonds)
    : m_config(config), m_bonds(std::move(bonds)) {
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
}

double IceFeed::speedAt(double time) const {
  if (!(m_config.rampTime > 0.0) || time >= m_config.rampTime) return m_config.speed;
  const double s = std::max(0.0, time / m_config.rampTime);
  return m_config.speed * s * s * (3.0 - 2.0 * s);
}

void IceFeed::drive(ParticleSystem& system, double speed) {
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
    // never the driven edge
    const bool out = (x.x() > beyondX || std::abs(x.y()) > beyondAbsY) && !(flags[i] & kParticlePrescribed);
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
  m_fedParticles += edge.size();
  ++m_fedColumns;
}

void IceFeed::remapParticles(const IndexMap& oldToNew, std::size_t) {
  for (auto& column : m_driven) {
    std::size_t w = 0;
    for (std::uint32_t p : column)
      if (oldToNew[p] != kIndexRemoved) column[w++] = oldToNew[p];
    column.resize(w);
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
}

}  // namespace icebond::ice
