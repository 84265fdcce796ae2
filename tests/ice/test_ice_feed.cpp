// The ice feed (ice/ice_feed.h) on a floating sheet without a hull: new columns enter at the drift
// speed bonded like the sheet, particles leave downstream, the count stays bounded, nothing breaks at
// the seam, and the periodic y seam is bonded like the interior.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <vector>

#include "ice/bond_system.h"
#include "ice/ice_feed.h"
#include "ice/ice_sheet.h"
#include "ice/particle_system.h"
#include "../test_support.h"

using namespace icebond::ice;

namespace {

constexpr double kSpeed = 10.0;   // [m/s] fast drift: many transits in few steps (the sheet moves with the water)
constexpr double kDt = 2e-5;      // [s]
constexpr int kRows = 6;          // lattice rows across the periodic width
constexpr double kLength = 6.0;   // initial sheet length [m]

struct FedSheet {
  std::unique_ptr<ParticleSystem> system;
  std::shared_ptr<BondSystem> bonds;
  std::shared_ptr<IceFeed> feed;
  IceSheetInfo sheet;
  double time = 0.0;

  explicit FedSheet(double removalX, const std::function<void(IceFeedConfig&)>& tweak = {}) {
    const double d = sheetParticleDiameter(2.0, 3), r = 0.5 * d, rowPitch = d * std::sqrt(3.0) / 2.0;
    const double width = kRows * rowPitch;
    ParticleSystemConfig c;
    c.water.enabled = true;
    c.water.current = {kSpeed, 0, 0};
    c.periodic.periodicY = true;
    c.periodic.lower = {-1e6, -0.5 * width};
    c.periodic.upper = {1e6, 0.5 * width};
    system = std::make_unique<ParticleSystem>(c);
    bonds = std::make_shared<BondSystem>();
    IceSheetSpec spec;
    spec.thickness = 2.0;
    spec.layers = 3;
    spec.lengthX = kLength;
    spec.rows = kRows;
    spec.origin = {0.0, -0.5 * width - r + rowPitch / 3.0};
    sheet = buildIceSheet(*system, *bonds, spec);
    system->addInteraction(bonds);
    for (auto& v : system->store().velocity) v = {kSpeed, 0, 0};
    IceFeedConfig fc;
    fc.speed = kSpeed;
    fc.drivenColumns = 2;
    fc.removeBeyondX = removalX;
    if (tweak) tweak(fc);
    feed = std::make_shared<IceFeed>(fc, bonds);
    feed->attachSheet(*system, sheet);
    system->addInteraction(feed);
  }
  void step() {
    system->computeForces(kDt);
    system->integrate(kDt);
    time += kDt;
    system->commit(time);
  }
};

// The largest index distance |i - j| over the bonds: the sheet and the feed keep particles in lattice
// column order (ice/ice_sheet.cpp), so a bond reaches at most into the next column
std::uint32_t largestBondReach(const BondSystem& b) {
  std::uint32_t reach = 0;
  const BondStore& B = b.bonds();
  for (std::size_t k = 0; k < B.size(); ++k)
    if (B.status[k] == BondStatus::Intact)
      reach = std::max(reach, B.second[k] > B.first[k] ? B.second[k] - B.first[k] : B.first[k] - B.second[k]);
  return reach;
}

// intact bonds of each particle
std::vector<int> bondsPerParticle(const ParticleSystem& s, const BondSystem& b) {
  std::vector<double> count;
  b.intactBondsPerParticle(s.store().size(), count);
  return std::vector<int>(count.begin(), count.end());
}

}  // namespace

TEST(IceFeed, CountStaysBoundedOverManyTransitsAndEveryParticleIsAccountedFor) {
  icebond::testing::OneThread one;
  FedSheet f(kLength + 4.0);  // removal 4 m past the initial downstream edge
  const double transit = (kLength + 4.0) / kSpeed;  // a particle's time from the feed to removal [s]
  const std::size_t initial = f.system->store().size();
  std::vector<double> counts;
  const long steps = std::lround(6.0 * transit / kDt);
  // the index order: a bond reaches at most two lattice columns (rows x layers particles each) in
  // index, in the initial sheet and while fed columns replace it (laid out layer by layer, the sheet's
  // bonds reached a whole layer, 1 / 3 of it; with the columns in the other direction the seam between
  // fed and initial columns reached the whole sheet)
  const std::uint32_t column = std::uint32_t(kRows * 3);
  std::uint32_t reach = largestBondReach(*f.bonds);
  for (long s = 1; s <= steps; ++s) {
    f.step();
    if (s % 500 == 0) reach = std::max(reach, largestBondReach(*f.bonds));
    // after the first transit (start-up: the sheet has not reached the removal line before it)
    if (f.time > 1.5 * transit && s % 100 == 0) counts.push_back(double(f.system->store().size()));
  }
  ASSERT_GT(f.feed->fedColumns(), 40u) << "the feed must have inserted many columns";
  std::printf("[ice feed] largest bond reach in index over the run: %u (a column holds %u particles; %zu at start)\n",
              reach, column, initial);
  EXPECT_LE(reach, 2 * column);
  ASSERT_GT(f.feed->removedParticles(), 0u);
  // every particle: initial + fed = active + removed
  EXPECT_EQ(initial + f.feed->fedParticles(), f.system->store().size() + f.feed->removedParticles());
  const double mean = std::accumulate(counts.begin(), counts.end(), 0.0) / double(counts.size());
  const auto [lo, hi] = std::minmax_element(counts.begin(), counts.end());
  std::printf("[ice feed] %zu particles at start, post-start-up mean %.1f, min %.0f, max %.0f; %llu columns fed, "
              "%llu particles removed (%.3g kg)\n",
              initial, mean, *lo, *hi, (unsigned long long)f.feed->fedColumns(),
              (unsigned long long)f.feed->removedParticles(), f.feed->removedMass());
  EXPECT_LE(*hi, 1.10 * mean);
  EXPECT_GE(*lo, 0.90 * mean);
  // the removed mass is the removed particles' mass (all particles have the same mass here)
  EXPECT_NEAR(f.feed->removedMass(), double(f.feed->removedParticles()) * f.system->store().mass[0],
              1e-9 * f.feed->removedMass());
  // the sheet never runs out and never breaks: no hull, so no bond may break at the seam or anywhere
  EXPECT_EQ(f.bonds->brokenCount(), 0u);
  double maxSigma = 0.0;
  for (std::size_t b = 0; b < f.bonds->bonds().size(); ++b)
    maxSigma = std::max(maxSigma, f.bonds->assessment(b).sigma);
  std::printf("[ice feed] largest bond stress after %.2f s: %.3g Pa (sigma_c %.3g Pa)\n", f.time, maxSigma,
              f.bonds->bonds().types[0].tensileStrength);
  EXPECT_LT(maxSigma, 0.1 * f.bonds->bonds().types[0].tensileStrength);
}

// Removal beyond free lateral edges never takes a particle of the driven columns, whatever the push:
// the rigid one prescribes their motion, the beyond sheet (feed-push = sheet) only loads them, and both
// mark them as the feed's edge. A |y| limit inside the sheet removes its outer rows at the first commit
// except the driven columns' particles there.
TEST(IceFeed, RemovalBeyondTheLateralEdgesSparesTheDrivenColumnsWhateverThePush) {
  icebond::testing::OneThread one;
  const double rowPitch = sheetParticleDiameter(2.0, 3) * std::sqrt(3.0) / 2.0;
  const double limitY = 0.25 * kRows * rowPitch;
  for (bool beyondSheet : {false, true}) {
    SCOPED_TRACE(beyondSheet ? "feed-push = sheet" : "feed-push = rigid");
    FedSheet f(1e6, [&](IceFeedConfig& c) {
      c.removeBeyondAbsY = limitY;
      if (beyondSheet) c.beyond = {1025.0 * 9.81, 20.0, rowPitch};
    });
    const std::size_t column = f.feed->columnSize();
    ASSERT_EQ(column, std::size_t(kRows * 3));
    const auto& st = f.system->store();
    std::size_t outsideBefore = 0, drivenOutside = 0;
    for (std::size_t p = 0; p < st.size(); ++p)
      if (std::abs(st.position[p].y()) > limitY) {
        ++outsideBefore;
        drivenOutside += (st.flags[p] & kParticleFeedEdge) ? 1 : 0;
      }
    ASSERT_GT(drivenOutside, 0u);
    ASSERT_GT(outsideBefore, 2 * drivenOutside);
    f.step();
    EXPECT_EQ(f.feed->removedParticles(), outsideBefore - drivenOutside);
    EXPECT_EQ(f.feed->columnSize(), column) << "the edge column keeps every particle";
    std::size_t edge = 0;
    for (std::size_t p = 0; p < st.size(); ++p) {
      edge += (st.flags[p] & kParticleFeedEdge) ? 1 : 0;
      if (std::abs(st.position[p].y()) > limitY) EXPECT_TRUE(st.flags[p] & kParticleFeedEdge) << "particle " << p;
    }
    EXPECT_EQ(edge, 2 * column) << "both driven columns";
  }
}

TEST(IceFeed, FedColumnsAndThePeriodicSeamAreBondedLikeTheInterior) {
  icebond::testing::OneThread one;
  FedSheet f(1e6);  // no removal
  const auto initialBonds = bondsPerParticle(*f.system, *f.bonds);
  // the sheet's interior column (away from the x edges): bond counts by layer height
  std::map<long, int> interior;  // z [mm] -> bonds of interior particles
  const auto& st = f.system->store();
  int minColumn = 1 << 30, maxColumn = -(1 << 30);
  for (int c : f.sheet.column) minColumn = std::min(minColumn, c), maxColumn = std::max(maxColumn, c);
  ASSERT_GE(maxColumn - minColumn, 4);
  for (std::size_t q = 0; q < f.sheet.particleCount; ++q) {
    if (f.sheet.column[q] <= minColumn + 1 || f.sheet.column[q] >= maxColumn - 1) continue;
    const long z = std::lround(st.position[q].z() * 1000);
    // every row, the seam rows included, has the interior count: the periodic seam is not a crack
    if (interior.count(z)) EXPECT_EQ(initialBonds[q], interior[z]) << "particle " << q << " y " << st.position[q].y();
    else interior[z] = initialBonds[q];
  }
  ASSERT_EQ(interior.size(), 3u);
  EXPECT_EQ(interior.begin()->second, 9);             // bottom layer: 6 in-plane + 3 above
  EXPECT_EQ(std::next(interior.begin())->second, 12);  // middle layer: 6 + 3 + 3
  // feed four columns: a column fed two columns ago is interior now and must match
  while (f.feed->fedColumns() < 4) f.step();
  const auto now = bondsPerParticle(*f.system, *f.bonds);
  const std::size_t first = f.sheet.particleCount, column = f.feed->columnSize();
  int checked = 0;
  for (std::size_t p = first + column; p < first + 2 * column; ++p) {  // the second fed column
    const long z = std::lround(st.position[p].z() * 1000);
    ASSERT_TRUE(interior.count(z)) << "fed particle at an unexpected height " << st.position[p].z();
    EXPECT_EQ(now[p], interior[z]) << "fed particle " << p;
    ++checked;
  }
  EXPECT_EQ(checked, int(column));
  // the seam bonds are at rest length: a fed sheet carries no load at the seam
  for (std::size_t b = 0; b < f.bonds->bonds().size(); ++b)
    EXPECT_NEAR(f.bonds->bonds().restLength[b], f.sheet.diameter, 1e-9 * f.sheet.diameter);
}

// The drift-speed ramp: speed x s^2 (3 - 2 s), s = t / T. Driven at the mid-step speed, the feed
// boundary's columns advance by the ramp's integral, v T / 2 (the midpoint rule's error is O(dt^2),
// here below 1e-9 m). (A ramp to 10 m/s in 0.02 s is no gentle start: the sheet's bonds may break.)
TEST(IceFeed, TheSpeedRampMovesTheDrivenColumnsByItsIntegral) {
  icebond::testing::OneThread one;
  FedSheet f(1e6);
  IceFeedConfig c = f.feed->config();
  EXPECT_EQ(f.feed->speedAt(0.3), kSpeed) << "no ramp by default";
  const double ramp = 0.02;  // [s] 1,000 steps
  c.rampTime = ramp;
  IceFeed probe(c, f.bonds);
  EXPECT_EQ(probe.speedAt(0.0), 0.0);
  EXPECT_NEAR(probe.speedAt(0.5 * ramp), 0.5 * kSpeed, 1e-12 * kSpeed);
  EXPECT_NEAR(probe.speedAt(0.25 * ramp), kSpeed * 0.0625 * 2.5, 1e-12 * kSpeed);
  EXPECT_EQ(probe.speedAt(ramp), kSpeed);
  EXPECT_EQ(probe.speedAt(2.0 * ramp), kSpeed);
  // the same sheet, at rest, driven through the ramp (the water's current follows it, as spar-ice does)
  auto& st = f.system->store();
  for (auto& v : st.velocity) v.setZero();
  std::size_t edge = 0;  // the upstream-most particle: in a driven column
  for (std::size_t i = 0; i < st.size(); ++i)
    if (st.position[i].x() < st.position[edge].x()) edge = i;
  ASSERT_TRUE(st.flags[edge] & kParticlePrescribed);
  const double x0 = st.position[edge].x();
  const long steps = std::lround(ramp / kDt);
  for (long s = 0; s < steps; ++s) {
    const double u = probe.speedAt(f.time + 0.5 * kDt);
    f.feed->drive(*f.system, u);
    f.system->mutableConfig().water.current.x() = u;
    f.step();
  }
  EXPECT_NEAR(st.position[edge].x() - x0, 0.5 * kSpeed * ramp, 1e-9);
}

namespace {

// A floating strip (periodic along y), held at its -x end by the feed at rest (speed 0), with a
// downward line load on its +x edge column, relaxed (relaxLoadedStrip below): the sheet's make, and the
// means over the last quarter of the relaxation of the edge column's heave and of the first beyond-sheet
// section's end heave and rotation
struct LoadedStrip {
  double thickness = 0.5, bondModulus = 1.4e7;  // [m], [Pa]: l about 2 m, 10 pitches
  int rows = 4;  // (the periodic width must hold 3 neighbour cells)
  double edgeHeave = 0.0, boundaryHeave = 0.0, boundaryRotation = 0.0;  // [m], [m], [rad]
};

class EdgeLineLoad final : public ParticleInteraction {
 public:
  EdgeLineLoad(std::vector<std::uint32_t> edge, double total) : m_edge(std::move(edge)), m_total(total) {}
  void addForces(ParticleSystem& s, double) override {
    for (std::uint32_t p : m_edge) s.store().force[p].z() -= m_total / double(m_edge.size());
  }

 private:
  std::vector<std::uint32_t> m_edge;
  double m_total;
};

// -c m v on every particle: relaxes the strip's heave and pitch on the water (period about 1.3 s,
// otherwise damped only by the quadratic drag) without changing the static state
class ViscousDamping final : public ParticleInteraction {
 public:
  explicit ViscousDamping(double rate) : m_rate(rate) {}
  void addForces(ParticleSystem& s, double) override {
    auto& st = s.store();
    for (std::size_t p = 0; p < st.size(); ++p) st.force[p] -= m_rate * st.mass[p] * st.velocity[p];
  }

 private:
  double m_rate;
};

LoadedStrip relaxLoadedStrip(double length, double load, IceFeedConfig::BeyondSheet beyond, double seconds) {
  LoadedStrip out;
  const double d = sheetParticleDiameter(out.thickness, 3), r = 0.5 * d, rowPitch = d * std::sqrt(3.0) / 2.0;
  const double width = out.rows * rowPitch;
  ParticleSystemConfig c;
  c.water.enabled = true;
  c.periodic.periodicY = true;
  c.periodic.lower = {-1e6, -0.5 * width};
  c.periodic.upper = {1e6, 0.5 * width};
  ParticleSystem system(c);
  BondSystemConfig bc;
  bc.breakable = false;
  auto bonds = std::make_shared<BondSystem>(bc);
  IceSheetSpec spec;
  spec.thickness = out.thickness;
  spec.layers = 3;
  spec.lengthX = length;
  spec.rows = out.rows;
  spec.origin = {0.0, -0.5 * width - r + rowPitch / 3.0};
  spec.bond.youngsModulus = out.bondModulus;
  spec.bond.dampingRatio = 0.3;
  const IceSheetInfo sheet = buildIceSheet(system, *bonds, spec);
  system.addInteraction(bonds);
  IceFeedConfig fc;
  fc.speed = 0.0;
  fc.insert = false;
  if (beyond.foundationModulus > 0) beyond.rowWidth = rowPitch;
  fc.beyond = beyond;
  auto feed = std::make_shared<IceFeed>(fc, bonds);
  feed->attachSheet(system, sheet);
  system.addInteraction(feed);
  const int lastColumn = *std::max_element(sheet.column.begin(), sheet.column.end());
  std::vector<std::uint32_t> edge;
  for (std::size_t q = 0; q < sheet.particleCount; ++q)
    if (sheet.column[q] == lastColumn) edge.push_back(std::uint32_t(sheet.firstParticle + q));
  auto& st = system.store();
  auto meanZ = [&](const std::vector<std::uint32_t>& ps) {
    double z = 0;
    for (std::uint32_t p : ps) z += st.position[p].z();
    return z / double(ps.size());
  };
  const double edgeRest = meanZ(edge);
  system.addInteraction(std::make_shared<EdgeLineLoad>(edge, load * width));
  // about critical for the heave mode, omega = sqrt(rho_w g / (rho_i h)) = 4.7 rad/s
  system.addInteraction(std::make_shared<ViscousDamping>(10.0));
  const double dt = 0.1 * d / std::sqrt(out.bondModulus / 900.0);
  const long steps = std::lround(seconds / dt);
  double sum = 0, sumB = 0, sumR = 0;
  long n = 0;
  for (long s = 0; s < steps; ++s) {
    system.computeForces(dt);
    system.integrate(dt);
    system.commit((s + 1) * dt);
    if (s >= 3 * steps / 4) {
      sum += meanZ(edge) - edgeRest;
      if (!feed->sectionEnds().empty()) {
        sumB += feed->sectionEnds()[0].heave;
        sumR += feed->sectionEnds()[0].rotation;
      }
      ++n;
    }
  }
  out.edgeHeave = sum / double(n);
  out.boundaryHeave = sumB / double(n);
  out.boundaryRotation = sumR / double(n);
  return out;
}

}  // namespace

// A semi-infinite floating sheet under a line load P at its edge heaves w0 = 2 P beta / k there (Hetenyi
// 1946). The reference is IceBond's own lattice: a strip 6 l long (beta L = 4.2; the far end's effect
// e^(-4.2) = 1.5 %), whose edge heave gives the lattice's beta. A strip only l or 2 l long, ended by the
// beyond sheet with that beta, must heave as the long one; clamped (the rigid push) it heaves far less.
TEST(IceFeed, TheBeyondSheetGivesAShortSheetTheEdgeHeaveOfASemiInfiniteOne) {
  icebond::testing::OneThread one;
  const double k = 1025.0 * 9.81, load = 100.0, relax = 5.0;  // [N/m^3], [N/m], [s]
  LoadedStrip probe;
  // l from the plate formula with the lattice's four-point-beam modulus (docs/calibration.md: 3.985 GPa
  // for bonds of 3.4188 GPa): only the strips' lengths are set by it
  const double sheetModulus = probe.bondModulus * 3.98534e9 / 3.4188e9;
  const double l = std::pow(sheetModulus * std::pow(probe.thickness, 3) / (12.0 * (1 - 0.3 * 0.3) * k), 0.25);
  const LoadedStrip longStrip = relaxLoadedStrip(6.0 * l, load, {}, relax);
  const double beta = k * -longStrip.edgeHeave / (2.0 * load), lattice = 1.0 / (std::sqrt(2.0) * beta);
  // (the edge heave is 7.4 % below the formula's: the lattice is not exactly the Winkler plate; docs/ice_feed.md)
  std::printf("l: formula %.4f m, the long strip's %.4f m (edge heave %.6f m, formula %.6f m)\n", l, lattice,
              longStrip.edgeHeave, -2.0 * load / (k * std::sqrt(2.0) * l));
  const LoadedStrip clamped = relaxLoadedStrip(l, load, {}, relax);
  EXPECT_GT(clamped.edgeHeave, 0.2 * longStrip.edgeHeave) << "the clamp at l holds the edge up";
  for (double length : {1.0, 2.0}) {
    const LoadedStrip s = relaxLoadedStrip(length * l, load, {k, lattice, 0.0}, relax);
    std::printf("L = %.0f l: edge heave %.6f m (long strip %.6f), at the boundary heave %.6f m, rotation %.6f rad\n",
                length, s.edgeHeave, longStrip.edgeHeave, s.boundaryHeave, s.boundaryRotation);
    EXPECT_NEAR(s.edgeHeave, longStrip.edgeHeave, 0.03 * -longStrip.edgeHeave) << "L = " << length << " l";
  }
  const LoadedStrip nominal = relaxLoadedStrip(l, load, {k, l, 0.0}, relax);
  std::printf("L = l, the beyond sheet with the formula's l: edge heave %.6f m\n", nominal.edgeHeave);
}
