// Neighbour list vs a brute-force O(N^2) search (the simple oracle), open and periodic.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "ice/neighbor_list.h"

using namespace icebond::ice;

namespace {
std::set<std::pair<int, int>> bruteForce(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& r,
                                         double skin, const PeriodicBox& box, const PairExclusions& ex) {
  std::set<std::pair<int, int>> s;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double reach = r[i] + r[j] + skin;
      if (box.minimumImage(x[i] - x[j]).squaredNorm() < reach * reach && !ex.contains(i, j)) s.insert({int(i), int(j)});
    }
  return s;
}

void checkAgainstBruteForce(const PeriodicBox& box) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.0, 12.0), uz(-1.0, 2.0), ur(0.2, 0.5);
  std::vector<Eigen::Vector3d> x;
  std::vector<double> r;
  for (int i = 0; i < 600; ++i) {
    x.emplace_back(ux(rng), ux(rng), uz(rng));
    r.push_back(ur(rng));
  }
  PairExclusions ex;
  ex.resize(x.size());
  ex.add(3, 17);
  ex.add(5, 6);
  NeighborList nl;
  nl.setSkin(0.1);
  nl.build(x, r, box, ex);
  std::set<std::pair<int, int>> got;
  for (std::size_t i = 0; i + 1 < nl.rowStart().size(); ++i)
    for (std::uint32_t k = nl.rowStart()[i]; k < nl.rowStart()[i + 1]; ++k) {
      EXPECT_GT(nl.partner()[k], i);
      EXPECT_EQ(nl.pairFirst()[k], i);
      got.insert({int(i), int(nl.partner()[k])});
    }
  EXPECT_EQ(got, bruteForce(x, r, 0.1, box, ex));
}
}  // namespace

TEST(NeighborList, MatchesBruteForceOpen) { checkAgainstBruteForce(PeriodicBox{}); }

TEST(NeighborList, MatchesBruteForcePeriodic) {
  PeriodicBox box;
  box.periodicX = box.periodicY = true;
  box.lower = {0, 0};
  box.upper = {12, 12};
  checkAgainstBruteForce(box);
}

TEST(NeighborList, RebuildCriterionAndHistoryMap) {
  std::vector<Eigen::Vector3d> x = {{0, 0, 0}, {0.9, 0, 0}, {3, 0, 0}};
  std::vector<double> r = {0.5, 0.5, 0.5};
  PairExclusions ex;
  ex.resize(3);
  NeighborList nl;
  nl.setSkin(0.2);
  nl.build(x, r, PeriodicBox{}, ex);
  ASSERT_EQ(nl.pairCount(), 1u);
  x[2].x() -= 0.09;  // less than skin/2
  EXPECT_FALSE(nl.needsRebuild(x, PeriodicBox{}, ex));
  x[2].x() = 1.95;  // now touching particle 1
  EXPECT_TRUE(nl.needsRebuild(x, PeriodicBox{}, ex));
  nl.build(x, r, PeriodicBox{}, ex);
  ASSERT_EQ(nl.pairCount(), 2u);
  EXPECT_EQ(nl.previousPairIndex()[0], 0);   // (0,1) kept its slot
  EXPECT_EQ(nl.previousPairIndex()[1], -1);  // (1,2) is new
  ex.remove(0, 1);
  ex.add(0, 1);
  EXPECT_TRUE(nl.needsRebuild(x, PeriodicBox{}, ex));  // exclusion set changed
}

TEST(NeighborList, TooSmallPeriodicBoxIsAnError) {
  std::vector<Eigen::Vector3d> x = {{0.5, 0.5, 0}};
  std::vector<double> r = {0.5};
  PeriodicBox box;
  box.periodicX = true;
  box.lower = {0, 0};
  box.upper = {2, 2};
  PairExclusions ex;
  NeighborList nl;
  nl.setSkin(0.1);
  EXPECT_THROW(nl.build(x, r, box, ex), std::invalid_argument);
}

namespace {
// 600 random spheres in a 12 m box (as checkAgainstBruteForce), with every third listed pair excluded.
struct Cloud {
  std::vector<Eigen::Vector3d> x;
  std::vector<double> r;
  PairExclusions ex;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> excluded;  // i < j, sorted
};
Cloud cloud(const PeriodicBox& box) {
  Cloud c;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(0.0, 12.0), uz(-1.0, 2.0), ur(0.2, 0.5);
  for (int i = 0; i < 600; ++i) {
    c.x.emplace_back(ux(rng), ux(rng), uz(rng));
    c.r.push_back(ur(rng));
  }
  c.ex.resize(c.x.size());
  NeighborList all;
  all.setSkin(0.1);
  all.build(c.x, c.r, box, c.ex);
  for (std::size_t k = 0; k < all.pairCount(); k += 3) {
    c.excluded.emplace_back(all.pairFirst()[k], all.partner()[k]);
    c.ex.add(all.pairFirst()[k], all.partner()[k]);
  }
  return c;
}
}  // namespace

// A broken bond's pair enters the list without a rebuild (ParticleSystem::releasePair): the list
// after the insertion is the list a rebuild at the same positions gives, element for element, so
// contact visits the touching pairs in the same order; the history map points each kept pair at
// its old slot.
TEST(NeighborList, InsertedPairsGiveTheListOfARebuild) {
  PeriodicBox box;
  box.periodicX = true;
  box.lower = {0, 0};
  box.upper = {12, 12};
  Cloud c = cloud(box);
  ASSERT_GT(c.excluded.size(), 100u);
  NeighborList nl;
  nl.setSkin(0.1);
  nl.build(c.x, c.r, box, c.ex);
  const std::vector<std::uint32_t> oldFirst = nl.pairFirst(), oldPartner = nl.partner();
  // release every fourth excluded pair, plus one pair that is listed already (skipped)
  std::vector<std::pair<std::uint32_t, std::uint32_t>> released;
  for (std::size_t e = 0; e < c.excluded.size(); e += 4) {
    released.push_back(c.excluded[e]);
    c.ex.remove(c.excluded[e].first, c.excluded[e].second);
  }
  released.emplace_back(oldFirst[5], oldPartner[5]);
  std::sort(released.begin(), released.end());
  nl.insertPairs(released, c.ex.version());
  EXPECT_FALSE(nl.needsRebuild(c.x, box, c.ex)) << "the list caught up with the exclusions";
  NeighborList rebuilt;
  rebuilt.setSkin(0.1);
  rebuilt.build(c.x, c.r, box, c.ex);
  EXPECT_EQ(nl.rowStart(), rebuilt.rowStart());
  EXPECT_EQ(nl.partner(), rebuilt.partner());
  EXPECT_EQ(nl.pairFirst(), rebuilt.pairFirst());
  EXPECT_EQ(nl.pairCount(), oldPartner.size() + released.size() - 1);
  std::size_t inserted = 0;
  for (std::size_t k = 0; k < nl.pairCount(); ++k) {
    const std::int64_t old = nl.previousPairIndex()[k];
    if (old < 0) {
      ++inserted;
      continue;
    }
    EXPECT_EQ(oldFirst[std::size_t(old)], nl.pairFirst()[k]);
    EXPECT_EQ(oldPartner[std::size_t(old)], nl.partner()[k]);
  }
  EXPECT_EQ(inserted, released.size() - 1);
}

// A removal keeps the list and its cell grid (no rebuild): the pairs and the particles near a box
// are those of the survivors, renumbered, in the same order.
TEST(NeighborList, RemapKeepsPairsAndCellGridOfTheSurvivors) {
  Cloud c = cloud(PeriodicBox{});
  NeighborList nl;
  nl.setSkin(0.1);
  nl.build(c.x, c.r, PeriodicBox{}, c.ex);
  const Eigen::Vector3d lo(3, 3, -1), hi(7, 6, 1);
  std::vector<std::uint32_t> nearBefore;
  nl.forEachParticleNear(lo, hi, [&](std::uint32_t i) { nearBefore.push_back(i); });
  ASSERT_GT(nearBefore.size(), 50u);
  IndexMap oldToNew(c.x.size(), kIndexRemoved);
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < c.x.size(); ++i)
    if (i % 7 != 3) oldToNew[i] = next++;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairsBefore;
  for (std::size_t k = 0; k < nl.pairCount(); ++k) {
    const std::uint32_t i = oldToNew[nl.pairFirst()[k]], j = oldToNew[nl.partner()[k]];
    if (i != kIndexRemoved && j != kIndexRemoved) pairsBefore.emplace_back(i, j);
  }
  std::vector<std::uint32_t> expectedNear;
  for (std::uint32_t i : nearBefore)
    if (oldToNew[i] != kIndexRemoved) expectedNear.push_back(oldToNew[i]);
  std::vector<Eigen::Vector3d> x;
  for (std::size_t i = 0; i < c.x.size(); ++i)
    if (oldToNew[i] != kIndexRemoved) x.push_back(c.x[i]);
  c.ex.remap(oldToNew, next);
  std::vector<std::uint32_t> pairMap;
  nl.remap(oldToNew, next, pairMap, c.ex.version());
  EXPECT_FALSE(nl.needsRebuild(x, PeriodicBox{}, c.ex));
  std::vector<std::uint32_t> nearAfter;
  nl.forEachParticleNear(lo, hi, [&](std::uint32_t i) { nearAfter.push_back(i); });
  EXPECT_EQ(nearAfter, expectedNear);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairsAfter;
  for (std::size_t k = 0; k < nl.pairCount(); ++k) pairsAfter.emplace_back(nl.pairFirst()[k], nl.partner()[k]);
  EXPECT_EQ(pairsAfter, pairsBefore);
}
