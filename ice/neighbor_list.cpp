#include "ice/neighbor_list.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "common/validation.h"

namespace icebond::ice {

void PeriodicBox::validate() const {
  if (periodicX) requirePositive("periodic box length x", lengthX());
  if (periodicY) requirePositive("periodic box length y", lengthY());
}

void NeighborList::setSkin(double skin) {
  requireNonNegative("neighbour skin", skin);
  m_skin = skin;
}

bool NeighborList::needsRebuild(const std::vector<Eigen::Vector3d>& position, const PeriodicBox& box,
                                const PairExclusions& exclusions) const {
  if (m_positionAtBuild.size() != position.size() || exclusions.version() != m_exclusionVersion) return true;
  const double limit2 = 0.25 * m_skin * m_skin;
  const long n = static_cast<long>(position.size());
  int moved = 0;
#pragma omp parallel for reduction(| : moved) schedule(static) if (n > 4096)
  for (long i = 0; i < n; ++i) {
    if (box.minimumImage(position[i] - m_positionAtBuild[i]).squaredNorm() > limit2) moved |= 1;
  }
  return moved != 0;
}

template <class Visit>
void NeighborList::visitCandidates(std::uint32_t i, const std::vector<Eigen::Vector3d>& position,
                                   const std::vector<double>& radius, const PeriodicBox& box,
                                   const PairExclusions& exclusions, Visit&& visit) const {
  const std::uint32_t c = m_cellOf[i];
  const int cx = int(c % std::uint32_t(m_cells[0]));
  const int cy = int((c / std::uint32_t(m_cells[0])) % std::uint32_t(m_cells[1]));
  const int cz = int(c / (std::uint32_t(m_cells[0]) * std::uint32_t(m_cells[1])));
  const bool checkExclusions = exclusions.particleCount() > i && !exclusions.partners(i).empty();
  for (int dz = -1; dz <= 1; ++dz) {
    int z = cz + dz;
    if (z < 0 || z >= m_cells[2]) continue;
    for (int dy = -1; dy <= 1; ++dy) {
      int y = cy + dy;
      if (y < 0 || y >= m_cells[1]) {
        if (!m_wrap[1]) continue;
        y = (y + m_cells[1]) % m_cells[1];
      }
      for (int dx = -1; dx <= 1; ++dx) {
        int x = cx + dx;
        if (x < 0 || x >= m_cells[0]) {
          if (!m_wrap[0]) continue;
          x = (x + m_cells[0]) % m_cells[0];
        }
        const std::size_t cell = cellIndex(x, y, z);
        for (std::uint32_t k = m_cellStart[cell]; k < m_cellStart[cell + 1]; ++k) {
          const std::uint32_t j = m_cellParticle[k];
          if (j <= i) continue;
          const double reach = radius[i] + radius[j] + m_skin;
          if (box.minimumImage(position[i] - position[j]).squaredNorm() >= reach * reach) continue;
          if (checkExclusions && exclusions.contains(i, j)) continue;
          visit(j);
        }
      }
    }
  }
}

void NeighborList::build(const std::vector<Eigen::Vector3d>& position, const std::vector<double>& radius,
                         const PeriodicBox& box, const PairExclusions& exclusions) {
  const std::size_t n = position.size();
  ++m_buildCount;
  // particles appended since the last build have no pairs yet: empty rows, so the history of the
  // others carries over
  if (!m_rowStart.empty() && m_rowStart.size() < n + 1) m_rowStart.resize(n + 1, m_rowStart.back());
  m_prevRowStart.swap(m_rowStart);
  m_prevPartner.swap(m_partner);
  m_positionAtBuild = position;
  m_exclusionVersion = exclusions.version();
  if (n == 0) {
    m_rowStart.assign(1, 0);
    m_partner.clear(); m_pairFirst.clear(); m_previousPair.clear();
    m_cellStart.clear();
    return;
  }

  // grid extents: the particles' bounding box, or the periodic box along periodic axes
  double maxRadius = 0.0;
  Eigen::Vector3d lo = position[0], hi = position[0];
  for (std::size_t i = 0; i < n; ++i) {
    if (!position[i].allFinite())
      throw std::runtime_error("neighbour list: particle " + std::to_string(i) + " has a non-finite position");
    lo = lo.cwiseMin(position[i]);
    hi = hi.cwiseMax(position[i]);
    maxRadius = std::max(maxRadius, radius[i]);
  }
  const double minCell = 2.0 * maxRadius + m_skin;
  m_wrap[0] = box.periodicX;
  m_wrap[1] = box.periodicY;
  m_wrap[2] = false;
  if (box.periodicX) { lo.x() = box.lower.x(); hi.x() = box.upper.x(); }
  if (box.periodicY) { lo.y() = box.lower.y(); hi.y() = box.upper.y(); }
  // keep the dense grid at most ~4 cells per particle (flat sheets spread over kilometres,
  // scattered particles): coarsen the open axes only, periodic axes keep their cell size
  double openCell = minCell;
  for (int attempt = 0; attempt < 200; ++attempt) {
    double cells = 1.0;
    for (int d = 0; d < 3; ++d) cells *= std::floor((hi[d] - lo[d]) / (m_wrap[d] ? minCell : openCell)) + 1.0;
    if (cells <= 4.0 * double(n) + 64.0) break;
    openCell *= 1.25;
  }
  for (int d = 0; d < 3; ++d) {
    const double extent = hi[d] - lo[d];
    const double cell = m_wrap[d] ? minCell : openCell;
    if (m_wrap[d]) {
      m_cells[d] = int(std::floor(extent / cell));
      if (m_cells[d] < 3)
        throw ParameterError("periodic box is too small along " + std::string(d == 0 ? "x" : "y") +
                             ": it must be at least 3 neighbour cells (3 x " + std::to_string(minCell) + " m) long");
      m_cellSize[d] = extent / m_cells[d];
    } else {
      m_cells[d] = int(std::floor(extent / cell)) + 1;
      m_cellSize[d] = cell;
    }
    m_origin[d] = lo[d];
  }
  const std::size_t cellCount = std::size_t(m_cells[0]) * m_cells[1] * m_cells[2];

  // counting sort of particles into cells
  m_cellOf.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d p = position[i];
    box.wrap(p);
    int c[3];
    for (int d = 0; d < 3; ++d) {
      long k = long(std::floor((p[d] - m_origin[d]) / m_cellSize[d]));
      if (m_wrap[d]) k = ((k % m_cells[d]) + m_cells[d]) % m_cells[d];
      c[d] = clampCell(k, d);
    }
    m_cellOf[i] = std::uint32_t(cellIndex(c[0], c[1], c[2]));
  }
  m_cellStart.assign(cellCount + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++m_cellStart[m_cellOf[i] + 1];
  std::partial_sum(m_cellStart.begin(), m_cellStart.end(), m_cellStart.begin());
  m_cellParticle.resize(n);
  {
    std::vector<std::uint32_t> fill(m_cellStart.begin(), m_cellStart.end() - 1);
    for (std::size_t i = 0; i < n; ++i) m_cellParticle[fill[m_cellOf[i]]++] = std::uint32_t(i);
  }

  // pass 1: count pairs per row; pass 2: fill rows (each row sorted) -- deterministic in parallel
  m_rowStart.assign(n + 1, 0);
  const long ln = long(n);
#pragma omp parallel for schedule(dynamic, 256) if (ln > 1024)
  for (long i = 0; i < ln; ++i) {
    std::uint32_t count = 0;
    visitCandidates(std::uint32_t(i), position, radius, box, exclusions, [&](std::uint32_t) { ++count; });
    m_rowStart[i + 1] = count;
  }
  std::partial_sum(m_rowStart.begin(), m_rowStart.end(), m_rowStart.begin());
  m_partner.resize(m_rowStart[n]);
  m_pairFirst.resize(m_rowStart[n]);
#pragma omp parallel for schedule(dynamic, 256) if (ln > 1024)
  for (long i = 0; i < ln; ++i) {
    std::uint32_t k = m_rowStart[i];
    visitCandidates(std::uint32_t(i), position, radius, box, exclusions, [&](std::uint32_t j) {
      m_pairFirst[k] = std::uint32_t(i);
      m_partner[k++] = j;
    });
    std::sort(m_partner.begin() + m_rowStart[i], m_partner.begin() + m_rowStart[i + 1]);
  }

  // map each new pair to its index in the previous list (both rows sorted: merge)
  m_previousPair.assign(m_partner.size(), -1);
  if (m_prevRowStart.size() == n + 1) {
#pragma omp parallel for schedule(dynamic, 256) if (ln > 1024)
    for (long i = 0; i < ln; ++i) {
      std::uint32_t a = m_rowStart[i], b = m_prevRowStart[i];
      const std::uint32_t aEnd = m_rowStart[i + 1], bEnd = m_prevRowStart[i + 1];
      while (a < aEnd && b < bEnd) {
        if (m_partner[a] == m_prevPartner[b]) m_previousPair[a++] = b++;
        else if (m_partner[a] < m_prevPartner[b]) ++a;
        else ++b;
      }
    }
  }
}

void NeighborList::insertPairs(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
                               std::uint64_t exclusionVersion) {
  const std::size_t rows = rowCount();
  const std::size_t oldCount = m_partner.size();
  // the pairs not yet listed (a row's partners are sorted: binary search)
  std::size_t added = 0;
  for (const auto& [i, j] : pairs) {
    if (i >= j || j >= rows) throw std::logic_error("insertPairs: pair (" + std::to_string(i) + ", " +
                                                    std::to_string(j) + ") is not a pair i < j of the list's rows");
    const auto begin = m_partner.begin() + m_rowStart[i], end = m_partner.begin() + m_rowStart[i + 1];
    if (!std::binary_search(begin, end, j)) ++added;
  }
  m_previousPair.resize(oldCount + added);
  m_exclusionVersion = exclusionVersion;
  ++m_changeCount;
  if (added == 0) {
    std::iota(m_previousPair.begin(), m_previousPair.end(), std::int64_t(0));
    return;
  }
  m_partner.resize(oldCount + added);
  m_pairFirst.resize(oldCount + added);
  // merge from the back: each row's old partners and its inserted ones, both ascending; the rows
  // before the first inserted pair's do not move
  std::size_t write = oldCount + added;  // one past the next slot written
  std::size_t q = pairs.size();           // inserted pairs not yet placed: [0, q)
  for (std::size_t r = rows; r-- > 0 && write > m_rowStart[r + 1];) {
    const std::uint32_t oldBegin = m_rowStart[r];
    std::size_t read = m_rowStart[r + 1];  // one past the next old pair of the row
    m_rowStart[r + 1] = std::uint32_t(write);
    while (read > oldBegin || (q > 0 && pairs[q - 1].first == r)) {
      const bool takeInserted = q > 0 && pairs[q - 1].first == r &&
                                (read == oldBegin || pairs[q - 1].second > m_partner[read - 1]);
      --write;
      if (takeInserted) {
        m_partner[write] = pairs[q - 1].second;
        m_pairFirst[write] = std::uint32_t(r);
        m_previousPair[write] = -1;
        --q;
      } else {
        if (q > 0 && pairs[q - 1].first == r && pairs[q - 1].second == m_partner[read - 1]) --q;  // already listed
        --read;
        m_partner[write] = m_partner[read];
        m_pairFirst[write] = std::uint32_t(r);
        m_previousPair[write] = std::int64_t(read);
      }
    }
  }
  for (std::size_t k = 0; k < write; ++k) m_previousPair[k] = std::int64_t(k);
}

void NeighborList::remap(const std::vector<std::uint32_t>& oldToNew, std::size_t newCount,
                         std::vector<std::uint32_t>& pairMap, std::uint64_t exclusionVersion) {
  pairMap.clear();
  std::vector<std::uint32_t> rowStart(newCount + 1, 0), partner, first;
  partner.reserve(m_partner.size());
  first.reserve(m_partner.size());
  const std::size_t oldRows = rowCount();
  std::size_t row = 0;  // next new row to open
  for (std::size_t i = 0; i < oldRows && i < oldToNew.size(); ++i) {
    const std::uint32_t ni = oldToNew[i];
    if (ni == kIndexRemoved) continue;
    while (row <= ni) rowStart[row++] = std::uint32_t(partner.size());
    for (std::uint32_t k = m_rowStart[i]; k < m_rowStart[i + 1]; ++k) {
      const std::uint32_t j = m_partner[k];
      if (j >= oldToNew.size() || oldToNew[j] == kIndexRemoved) continue;
      partner.push_back(oldToNew[j]);  // the map keeps the order: the row stays sorted
      first.push_back(ni);
      pairMap.push_back(k);
    }
  }
  while (row <= newCount) rowStart[row++] = std::uint32_t(partner.size());
  m_rowStart.swap(rowStart);
  m_partner.swap(partner);
  m_pairFirst.swap(first);
  m_previousPair.assign(m_partner.size(), -1);
  const bool wholeGrid = m_positionAtBuild.size() == oldToNew.size() && m_cellOf.size() == oldToNew.size();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < m_positionAtBuild.size() && i < oldToNew.size(); ++i)
    if (oldToNew[i] != kIndexRemoved) m_positionAtBuild[kept++] = m_positionAtBuild[i];
  m_positionAtBuild.resize(kept);
  m_exclusionVersion = exclusionVersion;
  ++m_changeCount;
  if (!wholeGrid) {  // particles appended since the build: a rebuild is due (the counts differ)
    m_cellStart.clear();
    return;
  }
  // the cell grid without the removed particles, renumbered; each cell keeps its order
  const std::size_t cells = m_cellStart.empty() ? 0 : m_cellStart.size() - 1;
  std::size_t write = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    const std::uint32_t begin = m_cellStart[c], end = m_cellStart[c + 1];
    m_cellStart[c] = std::uint32_t(write);
    for (std::uint32_t k = begin; k < end; ++k)
      if (oldToNew[m_cellParticle[k]] != kIndexRemoved) m_cellParticle[write++] = oldToNew[m_cellParticle[k]];
  }
  if (cells > 0) m_cellStart[cells] = std::uint32_t(write);
  m_cellParticle.resize(write);
  kept = 0;
  for (std::size_t i = 0; i < m_cellOf.size(); ++i)
    if (oldToNew[i] != kIndexRemoved) m_cellOf[kept++] = m_cellOf[i];
  m_cellOf.resize(kept);
}

void NeighborList::saveState(StateWriter& out) const {
  out.tag("neighbours");
  out.write(m_skin);
  out.write(m_origin);
  out.write(m_cellSize);
  for (int d = 0; d < 3; ++d) out.write(std::int32_t(m_cells[d]));
  for (int d = 0; d < 3; ++d) out.write(std::uint8_t(m_wrap[d]));
  out.writeVector(m_cellStart);
  out.writeVector(m_cellParticle);
  out.writeVector(m_cellOf);
  out.writeVector(m_rowStart);
  out.writeVector(m_partner);
  out.writeVector(m_pairFirst);
  out.writeVector(m_prevRowStart);
  out.writeVector(m_prevPartner);
  out.writeVector(m_previousPair);
  out.writeVector(m_positionAtBuild);
  out.write(m_exclusionVersion);
  out.write(m_buildCount);
}

void NeighborList::loadState(StateReader& in) {
  in.expectTag("neighbours");
  in.read(m_skin);
  in.read(m_origin);
  in.read(m_cellSize);
  for (int d = 0; d < 3; ++d) m_cells[d] = in.read<std::int32_t>();
  for (int d = 0; d < 3; ++d) m_wrap[d] = in.read<std::uint8_t>() != 0;
  in.readVector(m_cellStart);
  in.readVector(m_cellParticle);
  in.readVector(m_cellOf);
  in.readVector(m_rowStart);
  in.readVector(m_partner);
  in.readVector(m_pairFirst);
  in.readVector(m_prevRowStart);
  in.readVector(m_prevPartner);
  in.readVector(m_previousPair);
  in.readVector(m_positionAtBuild);
  in.read(m_exclusionVersion);
  in.read(m_buildCount);
  // a damaged grid must not send forEachParticleNear or the pair loop out of bounds
  const std::size_t cells = std::size_t(std::max(m_cells[0], 0)) * std::size_t(std::max(m_cells[1], 0)) *
                            std::size_t(std::max(m_cells[2], 0));
  bool ok = m_cellStart.empty() || m_cellStart.size() == cells + 1;
  for (std::uint32_t c : m_cellStart) ok = ok && c <= m_cellParticle.size();
  ok = ok && (m_rowStart.empty() ? m_partner.empty() : m_rowStart.back() == m_partner.size()) &&
       m_pairFirst.size() == m_partner.size();
  for (std::size_t r = 1; ok && r < m_rowStart.size(); ++r) ok = m_rowStart[r - 1] <= m_rowStart[r];
  const std::size_t n = m_rowStart.empty() ? 0 : m_rowStart.size() - 1;
  for (std::uint32_t p : m_partner) ok = ok && p < n;
  for (std::uint32_t p : m_cellParticle) ok = ok && p < n;
  if (!ok) throw CheckpointError("checkpoint is corrupt: the neighbour list is inconsistent");
}

}  // namespace icebond::ice
