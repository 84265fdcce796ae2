#pragma once
// O(N) neighbour search: a cell list (counting sort of particles into cells of size 2 Rmax + skin)
// builds a Verlet pair list that is reused until some particle has moved more than skin/2.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "common/state_stream.h"
#include "ice/index_map.h"
#include "ice/pair_exclusions.h"
#include "ice/periodic_box.h"

namespace icebond::ice {

class NeighborList {
 public:
  // Verlet skin [m]: pairs closer than Ri + Rj + skin are listed.
  void setSkin(double skin);
  double skin() const { return m_skin; }

  // True when a particle moved more than skin/2 since the last build, or the particle count or
  // the exclusion set changed (a change the list has taken in, insertPairs, excepted).
  bool needsRebuild(const std::vector<Eigen::Vector3d>& position, const PeriodicBox& box,
                    const PairExclusions& exclusions) const;

  // Rebuilds the cell grid and the pair list. After it, previousPairIndex()[k] is the index that
  // pair k had in the previous list, or -1 if it is new (for carrying contact history over).
  void build(const std::vector<Eigen::Vector3d>& position, const std::vector<double>& radius,
             const PeriodicBox& box, const PairExclusions& exclusions);

  // Pair list, CSR by the lower index i: pairs rowStart[i] .. rowStart[i+1]-1 are (i, partner[k]),
  // partner sorted ascending and > i.
  const std::vector<std::uint32_t>& rowStart() const { return m_rowStart; }
  const std::vector<std::uint32_t>& partner() const { return m_partner; }
  std::size_t pairCount() const { return m_partner.size(); }
  const std::vector<std::int64_t>& previousPairIndex() const { return m_previousPair; }
  // First particle (row) of each pair.
  const std::vector<std::uint32_t>& pairFirst() const { return m_pairFirst; }

  std::uint64_t buildCount() const { return m_buildCount; }
  // Changes with every build, insertPairs and remap: what a cache of the pair list (thread chunks)
  // keys on. Not part of the state (a loaded list counts from zero; caches start empty).
  std::uint64_t changeCount() const { return m_changeCount; }
  // Rows of the list: the particle count at the last build or remap.
  std::size_t rowCount() const { return m_rowStart.empty() ? 0 : m_rowStart.size() - 1; }

  // Adds pairs (i < j, sorted, unique; a pair already listed is skipped) to the current list
  // without a rebuild: the pairs that a broken bond hands to contact. Every listed pair keeps its
  // place in its row's ascending order, so the touching pairs are visited in the order a rebuild
  // would give them. previousPairIndex() then maps each pair to its index before the insertion
  // (-1: inserted). exclusionVersion is the exclusion set's version that the list now matches.
  void insertPairs(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs, std::uint64_t exclusionVersion);
  // The exclusion set's version the list was built for (or has caught up with).
  std::uint64_t exclusionVersion() const { return m_exclusionVersion; }

  // Particle indices changed (IndexMap: old -> new; order kept): the pair list keeps the pairs of
  // surviving particles, renumbered, and pairMap[k] is the old index of new pair k (for carrying
  // contact history). The cell grid and the positions at the build keep the survivors, renumbered,
  // so the list stays valid (a removal costs no rebuild). exclusionVersion as in insertPairs.
  void remap(const std::vector<std::uint32_t>& oldToNew, std::size_t newCount, std::vector<std::uint32_t>& pairMap,
             std::uint64_t exclusionVersion);
  // Everything a later step depends on: the pair list, the positions at the last build (rebuild
  // trigger), the cell grid (body-contact candidates and their order) and the counters.
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

  // Calls f(index) for every particle whose centre was, at the last build, in a cell touching the
  // axis-aligned box [lo, hi] (callers pad the box by their reach plus skin/2). Not periodic.
  template <class F>
  void forEachParticleNear(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, F&& f) const {
    if (m_cellStart.empty()) return;
    int a[3], b[3];
    for (int d = 0; d < 3; ++d) {
      a[d] = clampCellReal(std::floor((lo[d] - m_origin[d]) / m_cellSize[d]), d);
      b[d] = clampCellReal(std::floor((hi[d] - m_origin[d]) / m_cellSize[d]), d);
      if (hi[d] < m_origin[d] - m_cellSize[d] || lo[d] > m_origin[d] + (m_cells[d] + 1) * m_cellSize[d]) return;
    }
    for (int z = a[2]; z <= b[2]; ++z)
      for (int y = a[1]; y <= b[1]; ++y)
        for (int x = a[0]; x <= b[0]; ++x) {
          const std::size_t c = cellIndex(x, y, z);
          for (std::uint32_t k = m_cellStart[c]; k < m_cellStart[c + 1]; ++k) f(m_cellParticle[k]);
        }
  }

 private:
  int clampCellReal(double c, int d) const {
    return c < 0.0 ? 0 : (c >= double(m_cells[d]) ? m_cells[d] - 1 : int(c));
  }
  int clampCell(long c, int d) const { return c < 0 ? 0 : (c >= m_cells[d] ? m_cells[d] - 1 : int(c)); }
  std::size_t cellIndex(int x, int y, int z) const {
    return std::size_t(x) + std::size_t(m_cells[0]) * (std::size_t(y) + std::size_t(m_cells[1]) * std::size_t(z));
  }
  template <class Visit>
  void visitCandidates(std::uint32_t i, const std::vector<Eigen::Vector3d>& position,
                       const std::vector<double>& radius, const PeriodicBox& box,
                       const PairExclusions& exclusions, Visit&& visit) const;

  double m_skin = 0.0;
  // cell grid
  Eigen::Vector3d m_origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d m_cellSize = Eigen::Vector3d::Ones();
  int m_cells[3] = {0, 0, 0};
  bool m_wrap[3] = {false, false, false};
  std::vector<std::uint32_t> m_cellStart;     // (cells + 1)
  std::vector<std::uint32_t> m_cellParticle;  // particles sorted by cell
  std::vector<std::uint32_t> m_cellOf;        // cell of each particle at build
  // pair list
  std::vector<std::uint32_t> m_rowStart, m_partner, m_pairFirst;
  std::vector<std::uint32_t> m_prevRowStart, m_prevPartner;
  std::vector<std::int64_t> m_previousPair;
  std::vector<Eigen::Vector3d> m_positionAtBuild;
  std::uint64_t m_exclusionVersion = ~0ull;
  std::uint64_t m_buildCount = 0;
  std::uint64_t m_changeCount = 0;
};

}  // namespace icebond::ice
