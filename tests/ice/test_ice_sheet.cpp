// Level-ice sheet generator (ice/ice_sheet.h): particle diameter of the seed paper's Eq. 8, sheet
// thickness, bonds between all touching neighbours (against a brute-force search), hcp coordination,
// polygon extent, and the floating equilibrium.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tests/test_support.h"
#include "ice/bond_system.h"
#include "ice/ice_sheet.h"
#include "ice/particle_system.h"
#include "common/validation.h"

using namespace icebond::ice;

// These systems have at most a few hundred particles: one thread inside each test.
using icebond::testing::OneThread;

namespace {

std::size_t bruteForceTouching(const ParticleStore& st, double tol) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < st.size(); ++i)
    for (std::size_t j = i + 1; j < st.size(); ++j)
      if ((st.position[i] - st.position[j]).norm() <= (st.radius[i] + st.radius[j]) * (1 + tol)) ++n;
  return n;
}

}  // namespace

TEST(IceSheet, ParticleDiameterFollowsEq8) {
  const OneThread oneThread;
  // seed paper section 4.3: 0.759, 0.949, 1.139 m; DESIGN.md: 0.7596, 0.9495, 1.1394 m
  EXPECT_NEAR(sheetParticleDiameter(2.0, 3), 0.7596, 1e-4);
  EXPECT_NEAR(sheetParticleDiameter(2.5, 3), 0.9495, 1e-4);
  EXPECT_NEAR(sheetParticleDiameter(3.0, 3), 1.1394, 1e-4);
  EXPECT_DOUBLE_EQ(sheetParticleDiameter(1.0, 1), 1.0);
}

TEST(IceSheet, BondsAllTouchingNeighboursAndHasHcpCoordination) {
  const OneThread oneThread;
  ParticleSystemConfig cfg;
  cfg.gravity = Eigen::Vector3d::Zero();
  ParticleSystem ps(cfg);
  BondSystem bonds;
  IceSheetSpec spec;
  spec.thickness = 2.5;
  spec.layers = 3;
  spec.lengthX = 8.0;
  spec.widthY = 6.0;
  spec.floating = false;
  spec.bottomZ = -1.0;
  const IceSheetInfo info = buildIceSheet(ps, bonds, spec);
  const double d = info.diameter;
  EXPECT_EQ(info.particleCount, std::size_t(info.perRow) * info.rows * 3);
  EXPECT_EQ(info.perRow, int(std::floor((8.0 - 0.5 * d) / d)));
  EXPECT_NEAR(info.topZ - info.bottomZ, 2.5, 1e-12);
  EXPECT_NEAR(info.bottomZ, -1.0, 1e-12);
  EXPECT_EQ(info.bondCount, bruteForceTouching(ps.store(), 1e-6));
  EXPECT_EQ(info.bondCount, bonds.intactCount());
  // every bond is at contact distance and excluded from contact
  for (std::size_t b = 0; b < bonds.bonds().size(); ++b) {
    EXPECT_NEAR(bonds.bonds().restLength[b], d, 1e-12);
    EXPECT_TRUE(ps.exclusions().contains(bonds.bonds().first[b], bonds.bonds().second[b]));
  }
  // coordination: interior particles have 12 (middle layer) and 9 (top and bottom) bonds
  std::vector<double> count;
  bonds.intactBondsPerParticle(ps.store().size(), count);
  int middle12 = 0, outer9 = 0, interior = 0;
  for (std::size_t p = 0; p < ps.store().size(); ++p) {
    const Eigen::Vector3d& x = ps.store().position[p];
    const bool inside = x.x() > info.lower.x() + 1.6 * d && x.x() < info.upper.x() - 1.6 * d &&
                        x.y() > info.lower.y() + 1.6 * d && x.y() < info.upper.y() - 1.6 * d;
    if (!inside) continue;
    ++interior;
    const bool middleLayer = std::abs(x.z() - (info.bottomZ + 0.5 * d + d * std::sqrt(2.0 / 3.0))) < 1e-9;
    if (middleLayer && count[p] == 12) ++middle12;
    if (!middleLayer && count[p] == 9) ++outer9;
  }
  ASSERT_GT(interior, 5);
  EXPECT_EQ(middle12 + outer9, interior);
  std::printf("sheet h = 2.5 m: %zu particles, %zu bonds (%d per row, %d rows), D = %.4f m\n", info.particleCount,
              info.bondCount, info.perRow, info.rows, d);
}

TEST(IceSheet, PolygonKeepsParticlesInside) {
  const OneThread oneThread;
  ParticleSystemConfig cfg;
  cfg.gravity = Eigen::Vector3d::Zero();
  ParticleSystem ps(cfg);
  BondSystem bonds;
  IceSheetSpec spec;
  spec.floating = false;
  spec.polygon = {{0, 0}, {12, 0}, {0, 9}};  // right triangle
  const IceSheetInfo info = buildIceSheet(ps, bonds, spec);
  ASSERT_GT(info.particleCount, 50u);
  for (const auto& x : ps.store().position) {
    EXPECT_GE(x.x(), 0.0);
    EXPECT_GE(x.y(), 0.0);
    EXPECT_LE(x.x() / 12.0 + x.y() / 9.0, 1.0 + 1e-12);
  }
  EXPECT_EQ(info.bondCount, bruteForceTouching(ps.store(), 1e-6));
}

// The box cut of a specimen (four-point beam): exactly the spheres of the uncut lattice whose outline
// lies inside the box, layer by layer; at b = D (1 + 3 sqrt(3)/2) the two unshifted layers hold 4 rows
// and the shifted middle layer (D sqrt(3)/6 further in y) only 3.
TEST(IceSheet, BoxCutKeepsExactlyTheSpheresInsideTheBox) {
  const OneThread oneThread;
  ParticleSystemConfig cfg;
  cfg.gravity = Eigen::Vector3d::Zero();
  const double h = 2.0, d = sheetParticleDiameter(h, 3);
  const double length = 7.3, width = d * (1.0 + 1.5 * std::sqrt(3.0));
  IceSheetSpec spec;
  spec.thickness = h;
  spec.floating = false;
  spec.origin = Eigen::Vector2d(1.0, -2.0);
  spec.lengthX = length;
  spec.widthY = width;
  spec.cutToBox = true;
  ParticleSystem cutPs(cfg);
  BondSystem cutBonds;
  const IceSheetInfo cut = buildIceSheet(cutPs, cutBonds, spec);
  // the same lattice, uncut and larger, filtered by hand
  IceSheetSpec big = spec;
  big.cutToBox = false;
  big.perRow = 20;
  big.rows = 10;
  ParticleSystem bigPs(cfg);
  BondSystem bigBonds;
  buildIceSheet(bigPs, bigBonds, big);
  std::size_t inside = 0;
  const double tol = 1e-6 * d, r = 0.5 * d;
  for (const auto& x : bigPs.store().position)
    if (x.x() - r >= 1.0 - tol && x.x() + r <= 1.0 + length + tol && x.y() - r >= -2.0 - tol &&
        x.y() + r <= -2.0 + width + tol)
      ++inside;
  EXPECT_EQ(cut.particleCount, inside);
  for (const auto& x : cutPs.store().position) {
    EXPECT_GE(x.y() - r, -2.0 - tol);
    EXPECT_LE(x.y() + r, -2.0 + width + tol);
    EXPECT_GE(x.x() - r, 1.0 - tol);
    EXPECT_LE(x.x() + r, 1.0 + length + tol);
  }
  ASSERT_EQ(cut.rowsPerLayer.size(), 3u);
  EXPECT_EQ(cut.rowsPerLayer[0], 4);
  EXPECT_EQ(cut.rowsPerLayer[1], 3);
  EXPECT_EQ(cut.rowsPerLayer[2], 4);
  EXPECT_NEAR(cut.upper.y() - cut.lower.y(), width, 1e-9);
  EXPECT_EQ(cut.bondCount, bruteForceTouching(cutPs.store(), 1e-6));
}

TEST(IceSheet, FloatsAtItsOwnEquilibrium) {
  const OneThread oneThread;
  ParticleSystemConfig cfg;
  cfg.water.enabled = true;
  cfg.water.density = 1025.0;
  ParticleSystem ps(cfg);
  auto bonds = std::make_shared<BondSystem>();
  IceSheetSpec spec;
  spec.thickness = 2.0;
  spec.perRow = 6;
  spec.rows = 4;
  spec.bond.dampingRatio = 0.2;
  const IceSheetInfo info = buildIceSheet(ps, *bonds, spec);
  ps.addInteraction(bonds);
  // net vertical force of the whole sheet is zero at the start (bond forces cancel in pairs)
  ps.computeForces(5e-5);
  double fz = 0;
  for (const auto& f : ps.store().force) fz += f.z();
  const double weight = info.mass * 9.80665;
  EXPECT_LT(std::abs(fz), 1e-9 * weight);
  // freeboard: for this 3-layer sheet about 10-15 % of h stands above water (ice 900 / water 1025)
  EXPECT_GT(info.freeboard, 0.05 * 2.0);
  EXPECT_LT(info.freeboard, 0.25 * 2.0);
  // it stays there: mean height changes by less than 1 mm over 0.2 s
  double z0 = 0;
  for (const auto& x : ps.store().position) z0 += x.z() / double(ps.store().size());
  for (int s = 0; s < 4000; ++s) {
    ps.computeForces(5e-5);
    ps.integrate(5e-5);
    ps.commit((s + 1) * 5e-5);
  }
  double z1 = 0;
  for (const auto& x : ps.store().position) z1 += x.z() / double(ps.store().size());
  EXPECT_LT(std::abs(z1 - z0), 1e-3);
  EXPECT_EQ(bonds->brokenCount(), 0u);
}

TEST(IceSheet, BadInputNamesTheParameter) {
  const OneThread oneThread;
  ParticleSystem ps;
  BondSystem bonds;
  IceSheetSpec spec;
  spec.layers = 0;
  try {
    buildIceSheet(ps, bonds, spec);
    FAIL() << "no error";
  } catch (const icebond::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("layers"), std::string::npos) << e.what();
  }
  spec.layers = 3;
  spec.thickness = -2;
  EXPECT_THROW(buildIceSheet(ps, bonds, spec), icebond::ParameterError);
}
