#include "ice/bond_batch.h"

#include <cmath>

#include "ice/cpu_features.h"
#include "ice/parallel_bond.h"

namespace icebond::ice {
namespace {

// Three-vector helpers on plain doubles (the simd loop needs scalars, not Eigen objects).
struct V3 {
  double x, y, z;
};
[[gnu::always_inline]] inline V3 add(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
[[gnu::always_inline]] inline V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
[[gnu::always_inline]] inline V3 mul(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
[[gnu::always_inline]] inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
[[gnu::always_inline]] inline V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Rodrigues with precomputed coefficients: c v + s (phi x v) + t (phi . v) phi.
[[gnu::always_inline]] inline V3 spinVector(V3 v, V3 phi, double c, double s, double t) {
  return add(add(mul(c, v), mul(s, cross(phi, v))), mul(t * dot(phi, v), phi));
}
// Smallest rotation onto the new normal: v + k x v + k x (k x v) / (1 + cos), or v if degenerate.
[[gnu::always_inline]] inline V3 tiltVector(V3 v, V3 axis, double inverseOnePlusCos, bool degenerate) {
  const V3 kv = cross(axis, v);
  const V3 turned = add(add(v, kv), mul(inverseOnePlusCos, cross(axis, kv)));
  return V3{degenerate ? v.x : turned.x, degenerate ? v.y : turned.y, degenerate ? v.z : turned.z};
}

// Uniform: every lane has b.uniform's constants (read once, not per lane). AbsoluteNormal: sigma
// counts |Fn| (a template argument: a select on a run-time flag stops GCC 12 vectorising the loop).
template <bool Uniform, bool AbsoluteNormal>
[[gnu::always_inline]] inline void evaluate(BondBatch& b, const BondStateLanes& state, double dt) {
  const int count = b.count;
  const BondLaneConstants& u = b.uniform;
  // the old state's rows (the batch's own lanes, or the store's rows: no restrict, since the new
  // state may overwrite the old in place; ivdep below: lane l reads and writes only lane l)
  const double* restLength = state.restLength;
  const double *nx = state.nx, *ny = state.ny, *nz = state.nz;
  const double *fsx = state.fsx, *fsy = state.fsy, *fsz = state.fsz;
  const double *mbx = state.mbx, *mby = state.mby, *mbz = state.mbz;
  const double* twist = state.twist;
  // (no `omp simd` here: GCC 12 then keeps the V3 temporaries in memory; the loop vectoriser does it)
#pragma GCC ivdep
  for (int l = 0; l < count; ++l) {
    const V3 sep{b.sx[l], b.sy[l], b.sz[l]};
    const double length = std::sqrt(dot(sep, sep));
    const V3 n = mul(1.0 / length, sep);

    // turn the stored vectors with the bond: mean spin (series of Rodrigues' coefficients; lanes
    // beyond it go to the scalar law), then the smallest rotation onto the new normal
    const V3 wi{b.wix[l], b.wiy[l], b.wiz[l]}, wj{b.wjx[l], b.wjy[l], b.wjz[l]};
    const V3 phi = mul(dt, mul(0.5, add(wi, wj)));
    const double a2 = dot(phi, phi);
    b.needsScalar[l] = a2 < kRotationSeriesLimit2 ? 0.0 : 1.0;
    const RotationCoefficients bySpin = rotationSeriesCoefficients(a2);
    const double c = bySpin.c, s = bySpin.s, t = bySpin.t;
    const V3 storedNormal{nx[l], ny[l], nz[l]};
    const V3 oldNormal = spinVector(storedNormal, phi, c, s, t);
    const V3 axis = cross(oldNormal, n);
    const double cosTilt = dot(oldNormal, n);
    const bool degenerate = cosTilt <= kFlipCosine;
    const double inverseOnePlusCos = 1.0 / (degenerate ? 1.0 : 1.0 + cosTilt);
    const V3 storedShear{fsx[l], fsy[l], fsz[l]}, storedBend{mbx[l], mby[l], mbz[l]};
    const double storedTwist = twist[l];
    V3 fs = tiltVector(spinVector(storedShear, phi, c, s, t), axis, inverseOnePlusCos, degenerate);
    V3 mb = tiltVector(spinVector(storedBend, phi, c, s, t), axis, inverseOnePlusCos, degenerate);
    fs = sub(fs, mul(dot(fs, n), n));
    mb = sub(mb, mul(dot(mb, n), n));

    // relative kinematics at the bond centre
    const V3 armI = mul(length * b.ri[l] / (b.ri[l] + b.rj[l]), n);
    const V3 armJ = sub(armI, sep);
    const V3 vi{b.vix[l], b.viy[l], b.viz[l]}, vj{b.vjx[l], b.vjy[l], b.vjz[l]};
    const V3 relV = sub(add(vj, cross(wj, armJ)), add(vi, cross(wi, armI)));
    const V3 relW = sub(wj, wi);
    const double vn = dot(relV, n);
    const V3 vs = sub(relV, mul(vn, n));
    const double wn = dot(relW, n);
    const V3 ws = sub(relW, mul(wn, n));

    // elastic update (Potyondy & Cundall 2004, Eq. 11-12)
    const double fn = (Uniform ? u.kNormal : b.kNormal[l]) * (restLength[l] - length);
    fs = sub(fs, mul((Uniform ? u.kShear : b.kShear[l]) * dt, vs));
    const double mt = storedTwist - (Uniform ? u.kTwist : b.kTwist[l]) * dt * wn;
    mb = sub(mb, mul((Uniform ? u.kBend : b.kBend[l]) * dt, ws));

    // loads with viscous damping
    const double cNormal = Uniform ? u.cNormal : b.cNormal[l], cShear = Uniform ? u.cShear : b.cShear[l];
    const double cTwist = Uniform ? u.cTwist : b.cTwist[l], cBend = Uniform ? u.cBend : b.cBend[l];
    const V3 forceOnJ = sub(sub(add(mul(fn, n), fs), mul(cNormal * vn, n)), mul(cShear, vs));
    const V3 momentOnJ = sub(sub(add(mul(mt, n), mb), mul(cTwist * wn, n)), mul(cBend, ws));
    const V3 torqueOnJ = add(momentOnJ, cross(armJ, forceOnJ));
    const V3 torqueOnI = add(mul(-1.0, momentOnJ), cross(armI, mul(-1.0, forceOnJ)));

    b.nx[l] = n.x; b.ny[l] = n.y; b.nz[l] = n.z;
    b.fsx[l] = fs.x; b.fsy[l] = fs.y; b.fsz[l] = fs.z;
    b.mbx[l] = mb.x; b.mby[l] = mb.y; b.mbz[l] = mb.z;
    b.twist[l] = mt;
    b.normalForce[l] = fn;
    const double shearMagnitude = std::sqrt(dot(fs, fs)), bendMagnitude = std::sqrt(dot(mb, mb));
    b.shearMagnitude[l] = shearMagnitude;
    b.bendMagnitude[l] = bendMagnitude;
    // beam stress test on the elastic loads: beamTheoryAssessment's operations, in its order
    const double area = Uniform ? u.area : b.area[l], radius = Uniform ? u.radius : b.sectionRadius[l];
    const double axial = AbsoluteNormal ? std::abs(fn) : -fn;
    const double sigma = axial / area + bendMagnitude * radius / (Uniform ? u.inertia : b.inertia[l]);
    const double tau = shearMagnitude / area + std::abs(mt) * radius / (Uniform ? u.polarInertia : b.polarInertia[l]);
    const double rs = sigma / (Uniform ? u.tensileStrength : b.tensileStrength[l]);
    const double rt = tau / (Uniform ? u.shearStrength : b.shearStrength[l]);
    b.sigma[l] = sigma;
    b.tau[l] = tau;
    const double failedMode = rs >= rt ? 1.0 : 2.0;
    b.mode[l] = ((rs >= 1.0) | (rt >= 1.0)) ? failedMode : 0.0;
    b.fjx[l] = forceOnJ.x; b.fjy[l] = forceOnJ.y; b.fjz[l] = forceOnJ.z;
    b.tix[l] = torqueOnI.x; b.tiy[l] = torqueOnI.y; b.tiz[l] = torqueOnI.z;
    b.tjx[l] = torqueOnJ.x; b.tjy[l] = torqueOnJ.y; b.tjz[l] = torqueOnJ.z;
  }
}

}  // namespace

BondStateLanes ownStateLanes(const BondBatch& b) {
  return {b.restLength, b.nx, b.ny, b.nz, b.fsx, b.fsy, b.fsz, b.mbx, b.mby, b.mbz, b.twist};
}

void setLaneConstants(BondBatch& b, int l, const BondLaneConstants& c) {
  b.kNormal[l] = c.kNormal; b.kShear[l] = c.kShear; b.kTwist[l] = c.kTwist; b.kBend[l] = c.kBend;
  b.cNormal[l] = c.cNormal; b.cShear[l] = c.cShear; b.cTwist[l] = c.cTwist; b.cBend[l] = c.cBend;
  b.area[l] = c.area; b.sectionRadius[l] = c.radius; b.inertia[l] = c.inertia; b.polarInertia[l] = c.polarInertia;
  b.tensileStrength[l] = c.tensileStrength; b.shearStrength[l] = c.shearStrength;
}

namespace {
[[gnu::always_inline]] inline void dispatch(BondBatch& batch, const BondStateLanes& state, double dt) {
  if (batch.uniformConstants) {
    if (batch.absoluteNormalStress) evaluate<true, true>(batch, state, dt);
    else evaluate<true, false>(batch, state, dt);
  } else {
    if (batch.absoluteNormalStress) evaluate<false, true>(batch, state, dt);
    else evaluate<false, false>(batch, state, dt);
  }
}

}  // namespace

void evaluateBondBatchGeneric(BondBatch& batch, const BondStateLanes& state, double dt) { dispatch(batch, state, dt); }

ICEBOND_AVX2_TARGET void evaluateBondBatchAvx2(BondBatch& batch, const BondStateLanes& state, double dt) {
  dispatch(batch, state, dt);
}
ICEBOND_AVX512_TARGET void evaluateBondBatchAvx512(BondBatch& batch, const BondStateLanes& state, double dt) {
  dispatch(batch, state, dt);
}

void evaluateBondBatch(BondBatch& batch, const BondStateLanes& state, double dt) {
  callWidestBuild<BondBatch&, const BondStateLanes&, double>(evaluateBondBatchAvx512, evaluateBondBatchAvx2,
                                                             evaluateBondBatchGeneric, batch, state, dt);
}
void evaluateBondBatch(BondBatch& batch, double dt) { evaluateBondBatch(batch, ownStateLanes(batch), dt); }

}  // namespace icebond::ice
