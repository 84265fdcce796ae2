#include "ice/surface_contact_batch.h"

#include "ice/cpu_features.h"
#include "ice/hertz_mindlin.h"

namespace icebond::ice {
namespace {

[[gnu::always_inline]] inline void evaluate(SurfaceContactBatch& b, double dt) {
  const int count = b.count;
  // one pass (hertzMindlinContact's two parts): at most 16 lanes, so the out-of-order core already
  // overlaps the lanes' chains of roots without passes over the batch in between
#pragma omp simd
  for (int l = 0; l < count; ++l) {
    HertzPairMaterial pm;
    pm.effectiveYoung = b.young[l];
    pm.effectiveShear = b.shear[l];
    pm.beta = b.beta[l];
    pm.shearToNormalStiffnessRoot = b.shearRoot[l];
    const HertzCoefficients c = hertzCoefficients(pm, b.radius[l], b.mass[l], b.overlap[l]);
    double fx, fy, fz, fn, sliding;
    hertzMindlinForces(c, b.friction[l], b.normalFloor[l], b.overlap[l], b.nx[l], b.ny[l], b.nz[l], b.vx[l], b.vy[l],
                       b.vz[l], b.sx[l], b.sy[l], b.sz[l], dt, fx, fy, fz, fn, sliding);
    b.fx[l] = fx;
    b.fy[l] = fy;
    b.fz[l] = fz;
  }
}

}  // namespace

void evaluateSurfaceContactBatchGeneric(SurfaceContactBatch& batch, double dt) { evaluate(batch, dt); }

ICEBOND_AVX2_TARGET void evaluateSurfaceContactBatchAvx2(SurfaceContactBatch& batch, double dt) { evaluate(batch, dt); }

ICEBOND_AVX512_TARGET void evaluateSurfaceContactBatchAvx512(SurfaceContactBatch& batch, double dt) {
  evaluate(batch, dt);
}

void evaluateSurfaceContactBatch(SurfaceContactBatch& batch, double dt) {
  if (cpuHasAvx512()) evaluateSurfaceContactBatchAvx512(batch, dt);
  else if (cpuHasAvx2()) evaluateSurfaceContactBatchAvx2(batch, dt);
  else evaluateSurfaceContactBatchGeneric(batch, dt);
}

}  // namespace icebond::ice
