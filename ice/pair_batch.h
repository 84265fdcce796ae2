#pragma once
// A batch of touching particle pairs for the contact kernel (ParticleSystem::contactRows).
#include <cstddef>
#include <cstdint>

#include "ice/hertz_mindlin.h"

namespace icebond::ice {

// Touching pairs are collected into a batch and evaluated together, lane by lane (structure of
// arrays), in three `omp simd` passes over the batch: geometry, Hertz coefficients, forces. Each
// pass has one or two square roots or divisions per pair on its critical path; running a pass
// over the whole batch lets those of different pairs overlap (one pair at a time waits ~100
// cycles on its own chain of roots). Sums then go to the particles one lane at a time, in pair order.
constexpr int kPairBatchSize = 16;
struct alignas(64) PairBatch {
  std::uint32_t pair[kPairBatchSize], first[kPairBatchSize], second[kPairBatchSize];
  // in: separation x_i - x_j, radii, masses, velocities, spring, pair material. Every lane array
  // starts on a 64-byte boundary, so that no pass peels lanes into narrower code to reach alignment
  // (docs/performance.md, 2026-12-22).
  alignas(64) double dx[kPairBatchSize], dy[kPairBatchSize], dz[kPairBatchSize], dist2[kPairBatchSize];
  double ri[kPairBatchSize], rj[kPairBatchSize], mi[kPairBatchSize], mj[kPairBatchSize];
  double vix[kPairBatchSize], viy[kPairBatchSize], viz[kPairBatchSize], wix[kPairBatchSize], wiy[kPairBatchSize], wiz[kPairBatchSize];
  double vjx[kPairBatchSize], vjy[kPairBatchSize], vjz[kPairBatchSize], wjx[kPairBatchSize], wjy[kPairBatchSize], wjz[kPairBatchSize];
  double sx[kPairBatchSize], sy[kPairBatchSize], sz[kPairBatchSize];
  double young[kPairBatchSize], shear[kPairBatchSize], beta[kPairBatchSize], friction[kPairBatchSize], shearRoot[kPairBatchSize];
  // between passes
  double nx[kPairBatchSize], ny[kPairBatchSize], nz[kPairBatchSize], overlap[kPairBatchSize], armI[kPairBatchSize], armJ[kPairBatchSize];
  double effR[kPairBatchSize], effM[kPairBatchSize];
  double kn[kPairBatchSize], kt[kPairBatchSize], gammaN[kPairBatchSize], gammaT[kPairBatchSize];
  // out: force on i, torques on i and j
  double fx[kPairBatchSize], fy[kPairBatchSize], fz[kPairBatchSize];
  double tix[kPairBatchSize], tiy[kPairBatchSize], tiz[kPairBatchSize], tjx[kPairBatchSize], tjy[kPairBatchSize], tjz[kPairBatchSize];
  double normalForceFloor = 0.0;  // the system's (one restitution model per system): HertzPairMaterial
  // the system's tangential rule (HertzPairMaterial::tangentialLaw): each build has a loop per rule
  // and runs the batch's, so the loops stay free of branches and the default's is unchanged
  TangentialLaw tangentialLaw = TangentialLaw::CapOfDampedForce;
  int count = 0;
};
static_assert(offsetof(PairBatch, dx) % 64 == 0 && sizeof(double) * kPairBatchSize % 64 == 0,
              "the lane arrays must start on 64-byte boundaries (whole vectors, no peeled lanes)");

// Evaluates lanes [0, count): forces, torques and updated springs. Uses AVX-512 (8 lanes per
// instruction) where the CPU has it, else AVX2 (4 lanes), else SSE2 (2 lanes); all perform the
// same IEEE operations in the same order (no FMA contraction), so the results are bitwise the same.
// AVX-512 comes first because, with the lanes aligned, it measured fastest (docs/performance.md, 2026-12-22).
void evaluatePairBatch(PairBatch& batch, double dt);
// The three builds, for tests; the AVX2 one may only be called when cpuHasAvx2(), the AVX-512 one
// only when cpuHasAvx512() (ice/cpu_features.h).
void evaluatePairBatchGeneric(PairBatch& batch, double dt);
void evaluatePairBatchAvx2(PairBatch& batch, double dt);
void evaluatePairBatchAvx512(PairBatch& batch, double dt);

}  // namespace icebond::ice
