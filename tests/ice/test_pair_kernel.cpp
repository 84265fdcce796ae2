// The particle pair kernel (batched, structure-of-arrays, simd passes) against a direct evaluation:
// for random oblique contacts with spin, between spheres of different sizes and materials, every
// particle's force and torque must equal the sum over its contacts of the single-contact law
// (hertzMindlinContact) with the contact geometry written out here. Many pairs, so that batches
// fill, flush and end part-full; two steps, so that springs carried from the first count.
#include <gtest/gtest.h>

#include <random>

#ifdef ICEBOND_HAVE_OPENMP
#include <omp.h>
#endif

#include "ice/cpu_features.h"
#include "ice/pair_batch.h"
#include "ice/particle_system.h"
#include "tests/test_support.h"

using namespace icebond::ice;

namespace {

// Reference: forces and torques from scratch, pair by pair, with the single-contact law.
void referenceForces(const ParticleSystem& ps, std::vector<Eigen::Vector3d>& springs, double dt,
                     std::vector<Eigen::Vector3d>& force, std::vector<Eigen::Vector3d>& torque) {
  const ParticleStore& st = ps.store();
  const NeighborList& nl = ps.neighbors();
  force.assign(st.size(), Eigen::Vector3d::Zero());
  torque.assign(st.size(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < st.size(); ++i) force[i] = st.mass[i] * ps.config().gravity;
  for (std::size_t i = 0; i + 1 < nl.rowStart().size(); ++i)
    for (std::uint32_t k = nl.rowStart()[i]; k < nl.rowStart()[i + 1]; ++k) {
      const std::uint32_t j = nl.partner()[k];
      const Eigen::Vector3d d = ps.config().periodic.minimumImage(st.position[i] - st.position[j]);
      const double reach = st.radius[i] + st.radius[j];
      if (d.norm() >= reach) {
        springs[k].setZero();
        continue;
      }
      const Eigen::Vector3d n = d.normalized();
      const double overlap = reach - d.norm();
      const Eigen::Vector3d armI = -(st.radius[i] - 0.5 * overlap) * n;
      const Eigen::Vector3d armJ = (st.radius[j] - 0.5 * overlap) * n;
      const Eigen::Vector3d vRel = (st.velocity[i] + st.angularVelocity[i].cross(armI)) -
                                   (st.velocity[j] + st.angularVelocity[j].cross(armJ));
      const double effR = st.radius[i] * st.radius[j] / reach;
      const double effM = st.mass[i] * st.mass[j] / (st.mass[i] + st.mass[j]);
      const ContactOutput c = hertzMindlinContact(ps.pairMaterial(st.material[i], st.material[j]), effR, effM,
                                                  overlap, n, vRel, springs[k], dt);
      force[i] += c.force;
      force[j] -= c.force;
      torque[i] += armI.cross(c.force);
      torque[j] += armJ.cross(-c.force);
    }
}

// Runs the comparison on a side^3 lattice with the given thread count; periodic in x (the slowest
// lattice index) if asked, so that pairs across the seam join the first particles to the last.
void compareWithReference(int side, int threads, std::size_t minContacts, bool periodicX = false,
                          RestitutionModel model = RestitutionModel::ExactHertz) {
  icebond::testing::OneThread restore;  // restores the thread count at the end
#ifdef ICEBOND_HAVE_OPENMP
  omp_set_num_threads(threads);
#else
  (void)threads;
#endif
  ParticleSystemConfig config;
  config.restitutionModel = model;
  if (periodicX) {
    config.periodic.periodicX = true;
    config.periodic.lower = {-0.45, -1e3};
    config.periodic.upper = {-0.45 + 0.9 * side, 1e3};
  }
  ParticleSystem ps(config);
  Material soft = defaultIce();
  soft.youngsModulus = 1e9;
  soft.friction = 0.6;
  soft.restitution = 0.4;
  const std::uint16_t softIndex = ps.addMaterial(soft);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // a jittered cubic lattice, spacing a little under the mean diameter: ~3 contacts per sphere
  for (int a = 0; a < side; ++a)
    for (int b = 0; b < side; ++b)
      for (int c = 0; c < side; ++c) {
        const Eigen::Vector3d x = 0.9 * Eigen::Vector3d(a, b, c) + 0.03 * Eigen::Vector3d(u(rng), u(rng), u(rng));
        const std::size_t k = ps.addParticle(x, 0.47 + 0.03 * u(rng), (a + b + c) % 3 == 0 ? softIndex : 0);
        ps.store().velocity[k] = 0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng));
        ps.store().angularVelocity[k] = 2.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      }
  const double dt = 1e-5;
  ps.computeForces(dt);  // builds the list and the springs of step 1
  ASSERT_GT(ps.activeContactCount(), minContacts) << "the case must have many contacts";
  // step 2, from the same state, with the springs of step 1, in both implementations
  std::vector<Eigen::Vector3d> springs(ps.neighbors().pairCount(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> f, t;
  referenceForces(ps, springs, dt, f, t);  // replays step 1 on the reference springs
  ps.computeForces(dt);
  referenceForces(ps, springs, dt, f, t);
  double maxForce = 0.0, maxTorque = 0.0, errForce = 0.0, errTorque = 0.0;
  for (std::size_t i = 0; i < ps.store().size(); ++i) {
    maxForce = std::max(maxForce, f[i].norm());
    maxTorque = std::max(maxTorque, t[i].norm());
    errForce = std::max(errForce, (ps.store().force[i] - f[i]).norm());
    errTorque = std::max(errTorque, (ps.store().torque[i] - t[i]).norm());
  }
  // the same law in a different arithmetic order (one division for R* and m*, n x F for torques):
  // agreement to round-off, 1e-12 of the largest load
  EXPECT_LT(errForce, 1e-12 * maxForce);
  EXPECT_LT(errTorque, 1e-12 * maxTorque);
}

}  // namespace

TEST(PairKernel, MatchesSingleContactLawPairByPair) {
  compareWithReference(7, 1, 300);  // several batches of 16 and a part-full last one
}

TEST(PairKernel, LiggghtsLawMatchesSingleContactLawPairByPair) {
  // restitution-model = liggghts: the kernel's build of LIGGGHTS' tangential rule (and the unclipped
  // normal force) against hertzMindlinContact's, on 1 and 2 threads
  compareWithReference(7, 1, 300, false, RestitutionModel::LiggghtsUnclipped);
  compareWithReference(16, 2, 8000, false, RestitutionModel::LiggghtsUnclipped);
}

TEST(PairKernel, ThreadChunksMatchSingleContactLaw) {
  // over 8192 listed pairs: the rows are cut into per-thread chunks with partial-sum buffers
  compareWithReference(16, 2, 8000);
}

TEST(PairKernel, ThreadChunksAcrossAPeriodicSeamMatchSingleContactLaw) {
  // the first chunk's pairs across the seam reach the last particles: its buffer spans them all,
  // and only its touched blocks are zeroed and summed (ice/chunked_force_sum.h)
  compareWithReference(16, 2, 8000, true);
}

// The AVX-512, AVX2 and generic (SSE2) builds of the batch evaluation perform the same IEEE
// operations lane by lane, so they must agree bitwise: results do not depend on which one the CPU
// picks. Counts below, at and above each build's vector width, and a full batch.
TEST(PairKernel, WideAndGenericBatchesAgreeBitwise) {
  if (!cpuHasAvx2()) GTEST_SKIP() << "this CPU has no AVX2";
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (TangentialLaw law : {TangentialLaw::CapOfDampedForce, TangentialLaw::LiggghtsSpringCap})
  for (int count : {1, 3, 4, 7, 8, 9, 15, kPairBatchSize}) {
    SCOPED_TRACE(law == TangentialLaw::LiggghtsSpringCap ? "LIGGGHTS' tangential rule" : "default tangential rule");
    PairBatch a;
    a.count = count;
    a.tangentialLaw = law;
    for (int l = 0; l < count; ++l) {
      a.ri[l] = 0.6 + 0.1 * u(rng); a.rj[l] = 0.6 + 0.1 * u(rng);
      // a touching pair: separation 0.1 % to 0.9 % short of ri + rj, in a random direction
      const Eigen::Vector3d d = (a.ri[l] + a.rj[l]) * (0.995 + 0.004 * u(rng)) *
                                Eigen::Vector3d(u(rng), u(rng), u(rng) + 1.5).normalized();
      a.dx[l] = d.x(); a.dy[l] = d.y(); a.dz[l] = d.z();
      a.dist2[l] = d.squaredNorm();
      a.mi[l] = 800 + 100 * u(rng); a.mj[l] = 800 + 100 * u(rng);
      a.vix[l] = u(rng); a.viy[l] = u(rng); a.viz[l] = u(rng); a.wix[l] = u(rng); a.wiy[l] = u(rng); a.wiz[l] = u(rng);
      a.vjx[l] = u(rng); a.vjy[l] = u(rng); a.vjz[l] = u(rng); a.wjx[l] = u(rng); a.wjy[l] = u(rng); a.wjz[l] = u(rng);
      // (LIGGGHTS' rule slides on the spring alone: half its lanes get springs long enough to)
      const double s = law == TangentialLaw::LiggghtsSpringCap && l % 2 == 1 ? 1e-2 : 1e-4;
      a.sx[l] = s * u(rng); a.sy[l] = s * u(rng); a.sz[l] = (l % 3 == 0) ? 0.0 : s * u(rng);
      a.young[l] = 2.2e9; a.shear[l] = 0.85e9; a.beta[l] = -0.59; a.friction[l] = 0.3 + 0.2 * u(rng);
      a.shearRoot[l] = std::sqrt(4.0 * 0.85 / 2.2);
    }
    PairBatch b = a, c = a;
    evaluatePairBatchGeneric(a, 5e-5);
    evaluatePairBatchAvx2(b, 5e-5);
    const bool wide = cpuHasAvx512();
    if (wide) evaluatePairBatchAvx512(c, 5e-5);
    int sliding = 0, loaded = 0;
    for (int l = 0; l < count; ++l) {
      ASSERT_TRUE(std::isfinite(a.fx[l]) && std::isfinite(a.sx[l]));
      loaded += a.fx[l] != 0.0;  // (a lane that separates fast enough has no force)
      for (const PairBatch* other : {&b, &c}) {
        if (other == &c && !wide) continue;
        EXPECT_EQ(a.fx[l], other->fx[l]); EXPECT_EQ(a.fy[l], other->fy[l]); EXPECT_EQ(a.fz[l], other->fz[l]);
        EXPECT_EQ(a.tix[l], other->tix[l]); EXPECT_EQ(a.tiy[l], other->tiy[l]); EXPECT_EQ(a.tiz[l], other->tiz[l]);
        EXPECT_EQ(a.tjx[l], other->tjx[l]); EXPECT_EQ(a.tjy[l], other->tjy[l]); EXPECT_EQ(a.tjz[l], other->tjz[l]);
        EXPECT_EQ(a.sx[l], other->sx[l]); EXPECT_EQ(a.sy[l], other->sy[l]); EXPECT_EQ(a.sz[l], other->sz[l]);
      }
      // a lane slides when its tangential force sits on the Coulomb cone
      const double fn = a.fx[l] * a.nx[l] + a.fy[l] * a.ny[l] + a.fz[l] * a.nz[l];
      const Eigen::Vector3d ft = Eigen::Vector3d(a.fx[l], a.fy[l], a.fz[l]) - fn * Eigen::Vector3d(a.nx[l], a.ny[l], a.nz[l]);
      // (LIGGGHTS' rule: a sliding lane is the one whose spring sits on the cone)
      const double spring = std::sqrt(a.sx[l] * a.sx[l] + a.sy[l] * a.sy[l] + a.sz[l] * a.sz[l]) * a.kt[l];
      const double onCone = law == TangentialLaw::LiggghtsSpringCap ? spring : ft.norm();
      if (std::abs(onCone - a.friction[l] * std::abs(fn)) < 1e-9 * std::abs(fn)) ++sliding;
    }
    EXPECT_GT(loaded, count / 2);
    if (count == kPairBatchSize) {
      EXPECT_GT(sliding, 0) << "no lane on the Coulomb cap: the sliding branch is not compared";
      EXPECT_LT(sliding, count) << "every lane slides: the sticking branch is not compared";
    }
  }
}
