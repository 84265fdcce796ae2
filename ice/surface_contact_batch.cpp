#include "ice/surface_contact_batch.h"

#include "ice/cpu_features.h"
#include "ice/hertz_mindlin.h"

namespace icebond::ice {
namespace {

template <TangentialLaw Law>
[[gnu::always_inline]] inline void evaluateWith(SurfaceContactBatch& b, double dt) {
  const int count = b.count;
  // one pass (hertzMindlinContact's two parts): at most 16 lanes, so the out-of-order core already
  // overlaps the lanes' chains of roots without passes over the batch in between
#pragma omp simd
  for (int l = 0; l < count; ++l) {
    const HertzCoefficients c = hertzCoefficients(b.young[l], b.shear[l], b.beta[l], b.shearRoot[l], b.radius[l], b.mass[l], b.overlap[l]);
    double fx, fy, fz, fn, sliding;
    hertzMindlinForces<Law>(c, b.friction[l], b.normalFloor[l], b.overlap[l], b.nx[l], b.ny[l], b.nz[l], b.vx[l], b.vy[l],
                       b.vz[l], b.sx[l], b.sy[l], b.sz[l], dt, fx, fy, fz, fn, sliding);
    b.fx[l] = fx;
    b.fy[l] = fy;
    b.fz[l] = fz;
  }
}

// the batch's rule, chosen once per batch, outside the simd loop
[[gnu::always_inline]] inline void evaluate(SurfaceContactBatch& b, double dt) {
  if (b.tangentialLaw == TangentialLaw::LiggghtsSpringCap)
    evaluateWith<TangentialLaw::LiggghtsSpringCap>(b, dt);
  else
    evaluateWith<TangentialLaw::CapOfDampedForce>(b, dt);
}

}  // namespace

void evaluateSurfaceContactBatchGeneric(SurfaceContactBatch& batch, double dt) { evaluate(batch, dt); }

ICEBOND_AVX2_TARGET void evaluateSurfaceContactBatchAvx2(SurfaceContactBatch& batch, double dt) { evaluate(batch, dt); }

ICEBOND_AVX512_TARGET void evaluateSurfaceContactBatchAvx512(SurfaceContactBatch& batch, double dt) {
  evaluate(batch, dt);
}

void evaluateSurfaceContactBatch(SurfaceContactBatch& batch, double dt) {
  callWidestBuild<SurfaceContactBatch&, double>(evaluateSurfaceContactBatchAvx512, evaluateSurfaceContactBatchAvx2,
                                                evaluateSurfaceContactBatchGeneric, batch, dt);
}

void SurfaceContactBatch::setLaw(int l, double sphereOverlap, double sphereRadius, double sphereMass,
                                 const Eigen::Vector3d& normal, const Eigen::Vector3d& relativeVelocity,
                                 const Eigen::Vector3d& spring, const HertzPairMaterial& pm) {
  overlap[l] = sphereOverlap;
  radius[l] = sphereRadius;
  mass[l] = sphereMass;
  nx[l] = normal.x(); ny[l] = normal.y(); nz[l] = normal.z();
  vx[l] = relativeVelocity.x(); vy[l] = relativeVelocity.y(); vz[l] = relativeVelocity.z();
  sx[l] = spring.x(); sy[l] = spring.y(); sz[l] = spring.z();
  young[l] = pm.effectiveYoung;
  shear[l] = pm.effectiveShear;
  beta[l] = pm.beta;
  friction[l] = pm.friction;
  shearRoot[l] = pm.shearToNormalStiffnessRoot;
  normalFloor[l] = pm.normalForceFloor;
}

}  // namespace icebond::ice
