#pragma once
// A batch of parallel bonds for the bond loop (BondSystem::evaluateBonds): the law of
// ice/parallel_bond.h (advanceParallelBond + parallelBondLoads) written lane by lane over a
// structure of arrays, so that `omp simd` runs it on several bonds per instruction (AVX2 where
// the CPU has it, as for contacts: ice/pair_batch.h). The same operations as the scalar law, in
// an order that differs only in how Eigen groups sums, so the two agree to round-off (tested).
#include <cstdint>

namespace icebond::ice {

constexpr int kBondBatchSize = 16;
struct alignas(64) BondBatch {
  int count = 0;
  std::uint32_t bond[kBondBatchSize], first[kBondBatchSize], second[kBondBatchSize];
  // in: separation x_j - x_i (minimum image), radii, velocities, angular velocities
  double sx[kBondBatchSize], sy[kBondBatchSize], sz[kBondBatchSize];
  double ri[kBondBatchSize], rj[kBondBatchSize];
  double vix[kBondBatchSize], viy[kBondBatchSize], viz[kBondBatchSize];
  double vjx[kBondBatchSize], vjy[kBondBatchSize], vjz[kBondBatchSize];
  double wix[kBondBatchSize], wiy[kBondBatchSize], wiz[kBondBatchSize];
  double wjx[kBondBatchSize], wjy[kBondBatchSize], wjz[kBondBatchSize];
  // in/out: state (rest length in only)
  double restLength[kBondBatchSize];
  double nx[kBondBatchSize], ny[kBondBatchSize], nz[kBondBatchSize];
  double fsx[kBondBatchSize], fsy[kBondBatchSize], fsz[kBondBatchSize];
  double mbx[kBondBatchSize], mby[kBondBatchSize], mbz[kBondBatchSize];
  double twist[kBondBatchSize];
  // in: stiffness (kn A, ks A, ks J, kn I) and damping (normal, shear, twist, bend)
  double kNormal[kBondBatchSize], kShear[kBondBatchSize], kTwist[kBondBatchSize], kBend[kBondBatchSize];
  double cNormal[kBondBatchSize], cShear[kBondBatchSize], cTwist[kBondBatchSize], cBend[kBondBatchSize];
  // out: normal force, |Fs|, |Mb|, loads on j (force, torque) and on i (torque; force is -forceOnJ)
  double normalForce[kBondBatchSize], shearMagnitude[kBondBatchSize], bendMagnitude[kBondBatchSize];
  double fjx[kBondBatchSize], fjy[kBondBatchSize], fjz[kBondBatchSize];
  double tix[kBondBatchSize], tiy[kBondBatchSize], tiz[kBondBatchSize];
  double tjx[kBondBatchSize], tjy[kBondBatchSize], tjz[kBondBatchSize];
  // out: 1 where the bond turned by 1e-3 rad or more in the step, beyond the series the lanes use
  // for the rotation: the caller evaluates that bond with the scalar law instead
  double needsScalar[kBondBatchSize];
};

// Evaluates lanes [0, count).
void evaluateBondBatch(BondBatch& batch, double dt);
// The two builds, for tests (the AVX2 one only where cpuHasAvx2(), ice/cpu_features.h).
void evaluateBondBatchGeneric(BondBatch& batch, double dt);
void evaluateBondBatchAvx2(BondBatch& batch, double dt);

}  // namespace icebond::ice
