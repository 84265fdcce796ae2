// Bonded clusters (ice/bond_system.h): stiffness through the particle system, objectivity under
// rigid motion, the hand-over of a broken pair to Hertz–Mindlin contact, determinism across thread
// counts, and a bonded cantilever against Euler–Bernoulli.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <set>

#include "tests/test_support.h"
#include "ice/bond_system.h"
#include "ice/hertz_mindlin.h"
#include "ice/ice_sheet.h"
#include "ice/particle_system.h"

using namespace icebond::ice;
using icebond::StateReader;
using icebond::StateWriter;

// These systems have at most a few hundred particles: one thread inside each test.
using icebond::testing::OneThread;

namespace {

ParticleSystemConfig dry() {
  ParticleSystemConfig c;
  c.gravity = Eigen::Vector3d::Zero();
  return c;
}

double maxNorm(const std::vector<Eigen::Vector3d>& v) {
  double m = 0;
  for (const auto& x : v) m = std::max(m, x.norm());
  return m;
}

// Sets a rigid motion: positions x0 about c0, moved by V t and rotated by w t.
void setRigid(ParticleStore& st, const std::vector<Eigen::Vector3d>& x0, const Eigen::Vector3d& c0,
              const Eigen::Vector3d& v, const Eigen::Vector3d& w, double t) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(w.norm() * t, w.normalized()).toRotationMatrix();
  const Eigen::Vector3d c = c0 + v * t;
  for (std::size_t p = 0; p < x0.size(); ++p) {
    st.position[p] = c + r * (x0[p] - c0);
    st.velocity[p] = v + w.cross(st.position[p] - c);
    st.angularVelocity[p] = w;
  }
}

// Two touching spheres of radius r at the origin and at (2r, 0, 0), bonded with the default type.
std::shared_ptr<BondSystem> bondedPair(ParticleSystem& ps, double r) {
  auto bonds = std::make_shared<BondSystem>();
  ps.addParticle({0, 0, 0}, r);
  ps.addParticle({2 * r, 0, 0}, r);
  bonds->addBond(ps, 0, 1, bonds->addType(BondType{}));
  ps.addInteraction(bonds);
  return bonds;
}

// A floating sheet of weak, damped bonds (sigma_c = 0.05 MPa) with every kickEvery-th particle given
// `kick`: bonds break under the kicks.
std::shared_ptr<BondSystem> weakKickedSheet(ParticleSystem& ps, int perRow, int rows, std::size_t kickEvery,
                                            const Eigen::Vector3d& kick) {
  auto bonds = std::make_shared<BondSystem>();
  IceSheetSpec spec;
  spec.perRow = perRow;
  spec.rows = rows;
  spec.bond.tensileStrength = 0.05e6;
  spec.bond.dampingRatio = 0.1;
  buildIceSheet(ps, *bonds, spec);
  ps.addInteraction(bonds);
  for (std::size_t i = 0; i < ps.store().size(); i += kickEvery) ps.store().velocity[i] = kick;
  return bonds;
}

}  // namespace

TEST(BondSystem, StiffnessThroughTheParticleSystemEqualsKnA) {
  const OneThread oneThread;
  ParticleSystem ps(dry());
  const double r = 0.38;
  const auto bonds = bondedPair(ps, r);
  const double delta = 2e-6;
  ps.store().position[1].x() += delta;  // stretch
  ps.computeForces(1e-5);
  const BondType t;
  const double knA = t.youngsModulus / (2 * r) * M_PI * r * r;
  EXPECT_NEAR(-ps.store().force[1].x() / delta, knA, 1e-8 * knA);  // pulls j back
  EXPECT_NEAR(ps.store().force[0].x() / delta, knA, 1e-8 * knA);
  EXPECT_EQ(ps.activeContactCount(), 0u);  // bonded pair: no contact force
}

TEST(BondSystem, RigidMotionKeepsEveryBondAndZeroForce) {
  const OneThread oneThread;
  ParticleSystem ps(dry());
  auto bonds = std::make_shared<BondSystem>();
  IceSheetSpec spec;
  spec.thickness = 2.0;
  spec.layers = 3;
  spec.perRow = 3;
  spec.rows = 3;
  spec.floating = false;
  const IceSheetInfo info = buildIceSheet(ps, *bonds, spec);
  ps.addInteraction(bonds);
  ASSERT_GT(info.bondCount, 40u);
  auto& st = ps.store();
  for (auto& f : st.flags) f = kParticleFixed;
  const std::vector<Eigen::Vector3d> x0 = st.position;
  Eigen::Vector3d c0 = Eigen::Vector3d::Zero();
  for (const auto& x : x0) c0 += x / double(x0.size());
  const Eigen::Vector3d v(1.0, -2.0, 0.5), w = Eigen::Vector3d(0.3, 0.5, -0.8).normalized() * 1.0;  // [m/s], [rad/s]
  const double dt = 1e-3;
  const long steps = 2500;  // 2.5 rad: well past a quarter turn
  const BondType t;
  const double breakForce = t.tensileStrength * M_PI * 0.38 * 0.38;  // ~2e5 N
  double worstF = 0, worstT = 0;
  for (long s = 1; s <= steps; ++s) {
    setRigid(st, x0, c0, v, w, s * dt);
    ps.computeForces(dt);
    ps.commit(s * dt);
    worstF = std::max(worstF, maxNorm(st.force));
    worstT = std::max(worstT, maxNorm(st.torque));
  }
  std::printf("rigid motion: %zu bonds, max |F| %.3e N, max |T| %.3e N m (break force %.3e N)\n", info.bondCount,
              worstF, worstT, breakForce);
  EXPECT_EQ(bonds->intactCount(), info.bondCount);
  EXPECT_EQ(bonds->brokenCount(), 0u);
  // round-off of |x| ~ 5 m times kn A ~ 2.5e9 N/m is ~1e-5 N; the bar is 1e-9 of the break force
  EXPECT_LT(worstF, 1e-9 * breakForce) << "max |F| " << worstF << " N";
  EXPECT_LT(worstT, 1e-9 * breakForce * 0.38) << "max |T| " << worstT << " N m";
}

TEST(BondSystem, StoredShearAndBendingRotateWithARigidBody) {
  const OneThread oneThread;
  ParticleSystem ps(dry());
  const double r = 0.38;
  const auto bonds = bondedPair(ps, r);
  auto& st = ps.store();
  for (auto& f : st.flags) f = kParticleFixed;
  BondStore& b = bonds->bonds();
  const Eigen::Vector3d fs0(0, 2e4, -1e4), mb0(0, 3e3, 4e3);
  b.shearForce.set(0, fs0);
  b.bendMoment.set(0, mb0);
  b.twistMoment[0] = 1.5e3;
  const std::vector<Eigen::Vector3d> x0 = st.position;
  const Eigen::Vector3d c0(r, 0, 0), w = Eigen::Vector3d(0.2, -0.7, 0.4).normalized() * 2.0;
  const double dt = 1e-3;
  const long steps = 1000;  // 2 rad
  for (long s = 1; s <= steps; ++s) {
    setRigid(st, x0, c0, Eigen::Vector3d(0.3, 0, 0), w, s * dt);
    ps.computeForces(dt);
  }
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(w.norm() * steps * dt, w.normalized()).toRotationMatrix();
  EXPECT_LT((b.shearForce[0] - rot * fs0).norm(), 1e-9 * fs0.norm());
  EXPECT_LT((b.bendMoment[0] - rot * mb0).norm(), 1e-9 * mb0.norm());
  EXPECT_NEAR(b.twistMoment[0], 1.5e3, 1e-9 * 1.5e3);
  EXPECT_LT(std::abs(b.normalForce[0]), 1e-3);
}

TEST(BondSystem, BrokenPairIsAHertzMindlinContactWithoutAttraction) {
  const OneThread oneThread;
  ParticleSystemConfig cfg = dry();
  ParticleSystem ps(cfg);
  auto bonds = std::make_shared<BondSystem>();
  const double r = 0.38;
  ps.addParticle({0, 0, 0}, r);
  ps.addParticle({2 * r, 0, 0}, r);
  BondType t;
  t.tensileStrength = 0.3e6;
  bonds->addBond(ps, 0, 1, bonds->addType(t));
  ps.addInteraction(bonds);
  auto& st = ps.store();
  for (auto& f : st.flags) f = kParticleFixed;
  // pull apart until the bond breaks
  const double dt = 1e-5;
  double time = 0;
  for (int s = 0; s < 100000 && bonds->brokenCount() == 0; ++s) {
    st.position[1].x() += 1e-7;
    ps.computeForces(dt);
    time += dt;
    ps.commit(time);
  }
  ASSERT_EQ(bonds->brokenCount(), 1u);
  EXPECT_FALSE(ps.exclusions().contains(0, 1));
  // apart (still stretched, then far): no force at all
  for (double gap : {1e-6, 1e-4, 1e-2, 0.1}) {
    st.position[1] = Eigen::Vector3d(2 * r + gap, 0, 0);
    st.velocity[1] = Eigen::Vector3d(-0.01, 0, 0);  // approaching: a bond would not matter, a contact is absent
    ps.computeForces(dt);
    EXPECT_EQ(st.force[1].norm(), 0.0) << "gap " << gap;
    EXPECT_EQ(st.force[0].norm(), 0.0) << "gap " << gap;
  }
  // pressed together at rest: the Hertz force (4/3) Y* sqrt(R*) delta^1.5, repulsive
  const Material ice = defaultIce();
  const double effY = ice.youngsModulus / (2 * (1 - ice.poissonRatio * ice.poissonRatio));
  for (double overlap : {1e-5, 1e-4, 1e-3}) {
    st.position[1] = Eigen::Vector3d(2 * r - overlap, 0, 0);
    st.velocity[1].setZero();
    ps.requestNeighborRebuild();  // fresh tangential history
    ps.computeForces(dt);
    const double hertz = 4.0 / 3.0 * effY * std::sqrt(0.5 * r) * std::pow(overlap, 1.5);
    EXPECT_NEAR(st.force[1].x(), hertz, 1e-10 * hertz) << "overlap " << overlap;
    EXPECT_NEAR(st.force[0].x(), -hertz, 1e-10 * hertz);
    EXPECT_EQ(ps.activeContactCount(), 1u);
  }
  // separating after the break: damping must not pull (clamped at zero)
  st.position[1] = Eigen::Vector3d(2 * r - 1e-6, 0, 0);
  st.velocity[1] = Eigen::Vector3d(5.0, 0, 0);
  ps.computeForces(dt);
  EXPECT_GE(st.force[1].x(), 0.0);
}

// Over 4096 bonds the bond loop runs on every thread, with per-thread partial sums
// (ChunkedForceSum): two runs with 2 threads are bitwise equal, and 1 and 2 threads agree to
// round-off, with the same bonds broken.
TEST(BondSystem, RepeatableForAThreadCountAndRoundOffAcrossThreadCounts) {
#ifdef ICEBOND_HAVE_OPENMP
  struct Result {
    std::uint64_t hash;
    std::size_t broken, bonds;
    std::vector<Eigen::Vector3d> position;
  };
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    ParticleSystemConfig cfg;
    cfg.water.enabled = true;
    ParticleSystem ps(cfg);
    const auto bonds = weakKickedSheet(ps, 40, 24, 97, Eigen::Vector3d(0, 0, -2.0));
    const std::size_t made = bonds->intactCount();
    for (int s = 0; s < 150; ++s) {
      ps.computeForces(5e-5);
      ps.integrate(5e-5);
      ps.commit((s + 1) * 5e-5);
    }
    return Result{ps.stateHash(), bonds->brokenCount(), made, ps.store().position};
  };
  const Result one = run(1), two = run(2), twoAgain = run(2);
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_GT(one.bonds, 4096u) << "the sheet must be large enough for the parallel bond loop";
  EXPECT_GT(one.broken, 0u) << "the case must break bonds";
  EXPECT_EQ(two.hash, twoAgain.hash);
  EXPECT_EQ(one.broken, two.broken);
  double dx = 0.0;
  for (std::size_t i = 0; i < one.position.size(); ++i) dx = std::max(dx, (one.position[i] - two.position[i]).norm());
  EXPECT_LT(dx, 1e-10) << "1 and 2 threads differ only by the summation order";
  RecordProperty("max_position_difference_m", std::to_string(dx));
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

// Piece ids (connected components over intact bonds, for colouring floes): on a sheet cut into pieces
// by breaking random bonds, the number of distinct ids equals the number of components found by an
// independent breadth-first search, and every intact bond joins two particles of one id.
TEST(BondSystem, PieceIdsAreTheConnectedComponentsOfTheIntactBonds) {
  using namespace icebond::ice;
  ParticleSystem ps;
  auto bonds = std::make_shared<BondSystem>();
  IceSheetSpec spec;
  spec.thickness = 1.0;
  spec.lengthX = 8.0;
  spec.widthY = 4.0;
  spec.floating = false;
  const IceSheetInfo info = buildIceSheet(ps, *bonds, spec);
  ps.addInteraction(bonds);
  const std::size_t n = info.particleCount;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t k = 0; k < bonds->bonds().size(); ++k)
    if (u(rng) < 0.8) bonds->breakBond(ps, k, 0.0);  // a lattice stays mostly connected below ~75 %
  std::vector<double> piece;
  bonds->pieceIds(ps.store().id, piece);
  ASSERT_EQ(piece.size(), n);
  // breadth-first search over the intact bonds
  std::vector<std::vector<std::uint32_t>> adjacent(n);
  const BondStore& b = bonds->bonds();
  for (std::size_t k = 0; k < b.size(); ++k)
    if (b.status[k] != BondStatus::Broken) {
      adjacent[b.first[k]].push_back(b.second[k]);
      adjacent[b.second[k]].push_back(b.first[k]);
      EXPECT_EQ(piece[b.first[k]], piece[b.second[k]]);
    }
  std::vector<int> seen(n, 0);
  int components = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (seen[s]) continue;
    ++components;
    std::vector<std::uint32_t> queue{std::uint32_t(s)};
    seen[s] = 1;
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (std::uint32_t j : adjacent[queue[q]])
        if (!seen[j]) {
          seen[j] = 1;
          queue.push_back(j);
        }
  }
  const std::set<double> distinct(piece.begin(), piece.end());
  EXPECT_EQ(int(distinct.size()), components);
  EXPECT_GT(components, 10) << "the cuts made several pieces";
  EXPECT_LT(components, int(n)) << "and some bonds are left";
}

// Breaks and removals keep the neighbour list (ParticleSystem::releasePair, NeighborList::remap):
// a breaking, shrinking sheet gives bit for bit the state of the same run with a rebuild before
// every step, with far fewer builds. The Verlet argument: a kept list holds every pair that can
// touch, a broken bond's pair is added at once, and a row's pairs stay in ascending order, so the
// touching pairs are summed in the order a rebuild gives.
TEST(BondSystem, BreaksAndRemovalsNeedNoNeighbourRebuildAndChangeNoBit) {
  const OneThread oneThread;
  struct Result {
    std::uint64_t hash;
    std::size_t broken, builds, particles, contacts;
  };
  auto run = [](bool rebuildEveryStep) {
    ParticleSystemConfig cfg;
    cfg.water.enabled = true;
    ParticleSystem ps(cfg);
    const auto bonds = weakKickedSheet(ps, 16, 10, 13, Eigen::Vector3d(0.3, 0, -2.0));
    std::size_t maxContacts = 0;
    for (int s = 0; s < 400; ++s) {
      if (rebuildEveryStep) ps.requestNeighborRebuild();
      ps.computeForces(5e-5);
      maxContacts = std::max(maxContacts, ps.activeContactCount());
      ps.integrate(5e-5);
      ps.commit((s + 1) * 5e-5);
      if (s % 100 == 50) {  // remove a scatter of particles, as the feed's removal line does
        std::vector<std::uint8_t> remove(ps.store().size(), 0);
        for (std::size_t i = std::size_t(s) % 11; i < remove.size(); i += 29) remove[i] = 1;
        ps.removeParticles(remove);
      }
    }
    return Result{ps.stateHash(), bonds->brokenCount(), std::size_t(ps.neighbors().buildCount()), ps.store().size(),
                  maxContacts};
  };
  const Result kept = run(false), rebuilt = run(true);
  std::printf("%zu bonds broke, %zu particles left, up to %zu contacts; neighbour builds %zu (kept) vs %zu\n",
              kept.broken, kept.particles, kept.contacts, kept.builds, rebuilt.builds);
  ASSERT_GT(kept.broken, 20u) << "the case must break bonds";
  ASSERT_GT(kept.contacts, 0u) << "broken pairs must come into contact";
  EXPECT_EQ(kept.hash, rebuilt.hash);
  EXPECT_EQ(kept.broken, rebuilt.broken);
  EXPECT_EQ(kept.particles, rebuilt.particles);
  EXPECT_EQ(rebuilt.builds, 400u);
  EXPECT_LT(kept.builds, kept.broken / 4) << "a break must not cost a rebuild";
}

// Bonds with equal constants share one row (BondStore::constants), and they still do after the store
// is written and read back (a resumed run) and after a compaction: a fed sheet of equal spheres keeps
// one row, so the batched law keeps its uniform constants, and a resumed run writes the same bytes as
// the uninterrupted one.
TEST(BondStore, EqualBondsShareOneConstantsRowAcrossACheckpointAndACompaction) {
  BondType weak;
  BondType strong = weak;
  strong.tensileStrength *= 2.0;  // the same constants, another type: a row of its own
  auto fresh = [&] {
    BondStore s;
    s.addType(weak);
    s.addType(strong);
    return s;
  };
  const Eigen::Vector3d n = Eigen::Vector3d::UnitX();
  auto addEqual = [&](BondStore& s, std::uint32_t i, std::uint16_t type = 0) {
    return s.add(i, i + 1, 1.0, n, type, 0.5, 0.5, 2.0, 2.0, 0.2, 0.2);
  };
  BondStore whole = fresh();
  for (std::uint32_t i = 0; i < 4; ++i) addEqual(whole, i);
  whole.add(10, 11, 1.0, n, 0, 0.25, 0.5, 1.0, 2.0, 0.1, 0.2);  // another radius: a second row
  ASSERT_EQ(whole.constants.size(), 2u);
  ASSERT_EQ(whole.constantsIndex, (std::vector<std::uint32_t>{0, 0, 0, 0, 1}));

  // written and read back, then a bond with the first constants: it takes row 0, as without the split
  StateWriter written;
  whole.saveState(written);
  BondStore resumed = fresh();
  StateReader reader(written.bytes());
  resumed.loadState(reader);
  const std::uint64_t versionAfterLoad = resumed.constantsVersion();
  addEqual(whole, 20);
  addEqual(resumed, 20);
  EXPECT_EQ(resumed.constants.size(), 2u);
  EXPECT_EQ(resumed.constantsIndex.back(), 0u);
  EXPECT_EQ(resumed.constantsVersion(), versionAfterLoad) << "no row was added";
  StateWriter a, b;
  whole.saveState(a);
  resumed.saveState(b);
  EXPECT_EQ(a.bytes(), b.bytes());

  // the other type gets its own row although its constants are equal
  addEqual(resumed, 30, 1);
  EXPECT_EQ(resumed.constants.size(), 3u);
  EXPECT_EQ(resumed.constantsIndex.back(), 2u);

  // a compaction that drops every bond of row 1 drops the row; the rows after it move up
  std::vector<std::uint32_t> keep{0, 1, 2, 3, kIndexRemoved, 4, 5};
  resumed.compact(keep, 6);
  EXPECT_EQ(resumed.constants.size(), 2u);
  EXPECT_EQ(resumed.constantsIndex, (std::vector<std::uint32_t>{0, 0, 0, 0, 0, 1}));
  EXPECT_EQ(resumed.types[resumed.type[5]].tensileStrength, strong.tensileStrength);
  // and the index after the compaction still finds both rows
  addEqual(resumed, 40);
  addEqual(resumed, 50, 1);
  EXPECT_EQ(resumed.constants.size(), 2u);
  EXPECT_EQ(resumed.constantsIndex, (std::vector<std::uint32_t>{0, 0, 0, 0, 0, 1, 0, 1}));
}
