#include "ice/pair_batch.h"

#include <cmath>

#include "ice/cpu_features.h"
#include "ice/hertz_mindlin.h"

namespace icebond::ice {
namespace {

template <TangentialLaw Law>
[[gnu::always_inline]] inline void evaluateWith(PairBatch& b, double dt) {
  const int count = b.count;
  // pass 1: normal, overlap, contact arms, R* and m*
#pragma omp simd
  for (int l = 0; l < count; ++l) {
    const double dist = std::sqrt(b.dist2[l]);
    const double inverseDist = 1.0 / dist;
    b.nx[l] = b.dx[l] * inverseDist;  // j -> i
    b.ny[l] = b.dy[l] * inverseDist;
    b.nz[l] = b.dz[l] * inverseDist;
    const double reach = b.ri[l] + b.rj[l];
    const double overlap = reach - dist;
    b.overlap[l] = overlap;
    // contact point halfway into the overlap; arms from the centres along -n (i) and +n (j)
    b.armI[l] = b.ri[l] - 0.5 * overlap;
    b.armJ[l] = b.rj[l] - 0.5 * overlap;
    // R* = ri rj / (ri + rj), m* = mi mj / (mi + mj), with one division
    const double massSum = b.mi[l] + b.mj[l];
    const double inverse = 1.0 / (reach * massSum);
    b.effR[l] = b.ri[l] * b.rj[l] * massSum * inverse;
    b.effM[l] = b.mi[l] * b.mj[l] * reach * inverse;
  }
  // pass 2: Hertz stiffness and damping
#pragma omp simd
  for (int l = 0; l < count; ++l) {
    const HertzCoefficients c = hertzCoefficients(b.young[l], b.shear[l], b.beta[l], b.shearRoot[l], b.effR[l], b.effM[l], b.overlap[l]);
    b.kn[l] = c.kn;
    b.kt[l] = c.kt;
    b.gammaN[l] = c.gammaN;
    b.gammaT[l] = c.gammaT;
  }
  // pass 3: relative velocity of the contact points, forces, torques
#pragma omp simd
  for (int l = 0; l < count; ++l) {
    const double nx = b.nx[l], ny = b.ny[l], nz = b.nz[l], armI = b.armI[l], armJ = b.armJ[l];
    const double vx = (b.vix[l] - armI * (b.wiy[l] * nz - b.wiz[l] * ny)) - (b.vjx[l] + armJ * (b.wjy[l] * nz - b.wjz[l] * ny));
    const double vy = (b.viy[l] - armI * (b.wiz[l] * nx - b.wix[l] * nz)) - (b.vjy[l] + armJ * (b.wjz[l] * nx - b.wjx[l] * nz));
    const double vz = (b.viz[l] - armI * (b.wix[l] * ny - b.wiy[l] * nx)) - (b.vjz[l] + armJ * (b.wjx[l] * ny - b.wjy[l] * nx));
    HertzCoefficients c;
    c.kn = b.kn[l];
    c.kt = b.kt[l];
    c.gammaN = b.gammaN[l];
    c.gammaT = b.gammaT[l];
    double fx, fy, fz, fn, sliding;
    hertzMindlinForces<Law>(c, b.friction[l], b.normalForceFloor, b.overlap[l], nx, ny, nz, vx, vy, vz, b.sx[l], b.sy[l], b.sz[l], dt, fx, fy,
                       fz, fn, sliding);
    b.fx[l] = fx;
    b.fy[l] = fy;
    b.fz[l] = fz;
    // torques: arm_i x F = -armI n x F on i, arm_j x (-F) = -armJ n x F on j
    const double cx = ny * fz - nz * fy, cy = nz * fx - nx * fz, cz = nx * fy - ny * fx;
    b.tix[l] = -armI * cx; b.tiy[l] = -armI * cy; b.tiz[l] = -armI * cz;
    b.tjx[l] = -armJ * cx; b.tjy[l] = -armJ * cy; b.tjz[l] = -armJ * cz;
  }
}

// the batch's rule, chosen once per batch, outside the simd loops
[[gnu::always_inline]] inline void evaluate(PairBatch& b, double dt) {
  if (b.tangentialLaw == TangentialLaw::LiggghtsSpringCap)
    evaluateWith<TangentialLaw::LiggghtsSpringCap>(b, dt);
  else
    evaluateWith<TangentialLaw::CapOfDampedForce>(b, dt);
}

}  // namespace

void evaluatePairBatchGeneric(PairBatch& batch, double dt) { evaluate(batch, dt); }

ICEBOND_AVX2_TARGET void evaluatePairBatchAvx2(PairBatch& batch, double dt) { evaluate(batch, dt); }

ICEBOND_AVX512_TARGET void evaluatePairBatchAvx512(PairBatch& batch, double dt) { evaluate(batch, dt); }

void evaluatePairBatch(PairBatch& batch, double dt) {
  callWidestBuild<PairBatch&, double>(evaluatePairBatchAvx512, evaluatePairBatchAvx2, evaluatePairBatchGeneric, batch, dt);
}

}  // namespace icebond::ice
