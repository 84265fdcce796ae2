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
