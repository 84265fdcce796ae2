#pragma once
// Hertz–Mindlin contact with viscous damping and a Coulomb cap.
// Seed paper: Jang & Kim (2021) Eq. 4–5, as corrected in DESIGN.md section 4 (the form used by
// LIGGGHTS/EDEM: Tsuji-type damping gamma ~ sqrt(S m*), Mindlin no-slip tangential stiffness).
#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "ice/material.h"

namespace icebond::ice {

// How the tangential force meets the Coulomb cap (docs/contact.md).
enum class TangentialLaw : int {
  // IceBond's default (and LAMMPS' gran/hertz/history): the damped force -kt s - gamma_t vt is capped
  // at mu |Fn|, and on the cap the spring is put back so that -kt s - gamma_t vt equals the capped force.
  CapOfDampedForce = 0,
  // LIGGGHTS' `tangential history`: the contact slides when the spring force kt |s| exceeds mu |Fn|;
  // then the spring is scaled back onto the cone and Ft = -kt s, with no damping; while it sticks,
  // Ft = -kt s - gamma_t vt, not capped.
  LiggghtsSpringCap = 1,
};
inline TangentialLaw tangentialLawOf(RestitutionModel model) {
  return model == RestitutionModel::LiggghtsUnclipped ? TangentialLaw::LiggghtsSpringCap : TangentialLaw::CapOfDampedForce;
}

// Effective (pair) coefficients; computed once per material pair, the radius/mass part per contact.
struct HertzPairMaterial {
  double effectiveYoung = 0.0;  // Y* [Pa]
  double effectiveShear = 0.0;  // G* [Pa]
  double beta = 0.0;            // damping ratio ln(e)-type, <= 0 [-]
  double friction = 0.0;        // mu [-]
  double shearToNormalStiffnessRoot = 0.0;  // sqrt(St/Sn) = sqrt(4 G*/Y*) [-]
  // lowest normal force [N]: 0 (repulsive only, the default), or -infinity (RestitutionModel::
  // LiggghtsUnclipped: the damped force may pull)
  double normalForceFloor = 0.0;
  // the tangential rule (TangentialLaw below): LIGGGHTS' with RestitutionModel::LiggghtsUnclipped
  TangentialLaw tangentialLaw = TangentialLaw::CapOfDampedForce;
};

// Combines two materials; e and mu are those of the pair (here: the mean of the two, which
// for like materials is the material's own value).
inline HertzPairMaterial combineMaterials(const Material& a, const Material& b, RestitutionModel model,
                                          double pairRestitution, double pairFriction) {
  HertzPairMaterial p;
  p.effectiveYoung = 1.0 / ((1 - a.poissonRatio * a.poissonRatio) / a.youngsModulus +
                            (1 - b.poissonRatio * b.poissonRatio) / b.youngsModulus);
  p.effectiveShear = 1.0 / (2 * (2 - a.poissonRatio) * (1 + a.poissonRatio) / a.youngsModulus +
                            2 * (2 - b.poissonRatio) * (1 + b.poissonRatio) / b.youngsModulus);
  p.beta = dampingRatioFromRestitution(pairRestitution, model);
  p.friction = pairFriction;
  p.shearToNormalStiffnessRoot = std::sqrt(4.0 * p.effectiveShear / p.effectiveYoung);
  p.normalForceFloor = model == RestitutionModel::LiggghtsUnclipped ? -std::numeric_limits<double>::infinity() : 0.0;
  p.tangentialLaw = tangentialLawOf(model);
  return p;
}

// Result of one contact evaluation; force acts on body i (the one the normal points at).
struct ContactOutput {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // [N] on i (on j: minus this)
  double normalForce = 0.0;                         // [N] the normal part (>= 0 unless the law may pull)
  bool sliding = false;                             // the Coulomb cap was active
};

// The law on plain doubles and without branches, in two parts, so that the same code serves one
// contact (hertzMindlinContact below) and `#pragma omp simd` loops over a batch of contacts (the
// particle pair kernel, which runs each part over the whole batch: the square roots of one part
// then overlap across contacts instead of waiting on each other).
//
// Part 1: the overlap-dependent coefficients.
struct HertzCoefficients {
  double kn = 0.0, kt = 0.0;          // [N/m]
  double gammaN = 0.0, gammaT = 0.0;  // [N s/m], >= 0 for e <= 1
};
// (the pair material's four fields as plain doubles: the batched kernels keep them lane by lane)
[[gnu::always_inline]] inline HertzCoefficients hertzCoefficients(double effectiveYoung, double effectiveShear, double beta,
                                                                 double shearToNormalStiffnessRoot,
                                                                 double effectiveRadius, double effectiveMass,
                                                                 double overlap) {
  HertzCoefficients c;
  const double sqrtRd = std::sqrt(effectiveRadius * overlap);
  const double sn = 2.0 * effectiveYoung * sqrtRd;  // Sn [N/m]
  c.kn = (4.0 / 3.0) * effectiveYoung * sqrtRd;
  c.kt = 8.0 * effectiveShear * sqrtRd;  // kt = St [N/m]
  constexpr double kDampFactor = 1.8257418583505538;  // 2 sqrt(5/6)
  c.gammaN = -kDampFactor * beta * std::sqrt(sn * effectiveMass);
  // sqrt(St m*) = sqrt(Sn m*) sqrt(St/Sn), and St/Sn = 4 G*/Y* is a constant of the pair
  c.gammaT = c.gammaN * shearToNormalStiffnessRoot;
  return c;
}
[[gnu::always_inline]] inline HertzCoefficients hertzCoefficients(const HertzPairMaterial& pm, double effectiveRadius,
                                                                 double effectiveMass, double overlap) {
  return hertzCoefficients(pm.effectiveYoung, pm.effectiveShear, pm.beta, pm.shearToNormalStiffnessRoot,
                           effectiveRadius, effectiveMass, overlap);
}

// Part 2: forces from the coefficients, the geometry and the relative velocity of the contact
// points; the spring (sx, sy, sz) is updated in place; sliding is 1 when the Coulomb cap was
// active, else 0. normalFloor: HertzPairMaterial::normalForceFloor. The tangential rule is a template
// argument (HertzPairMaterial::tangentialLaw): the batched kernels pick one build per batch, so each
// rule's loop stays free of the other's operations and the default's is what it was.
template <TangentialLaw Law = TangentialLaw::CapOfDampedForce>
[[gnu::always_inline]] inline void hertzMindlinForces(const HertzCoefficients& c, double friction, double normalFloor,
                                                      double overlap,
                                                      double nx, double ny, double nz, double vx, double vy,
                                                      double vz, double& sx, double& sy, double& sz, double dt,
                                                      double& fx, double& fy, double& fz, double& normalForce,
                                                      double& sliding) {
  // normal: Fn = kn delta + gamma_n d(delta)/dt with d(delta)/dt = -vn, repulsive only unless the
  // floor is -infinity (LIGGGHTS' default law)
  const double vn = vx * nx + vy * ny + vz * nz;  // > 0 when separating
  const double fnRaw = c.kn * overlap - c.gammaN * vn;
  const double fn = fnRaw > normalFloor ? fnRaw : normalFloor;

  // tangential: rotate the old spring into the current tangent plane, keeping its length
  // (selects of operands, never of a sqrt or division itself, so a simd loop needs no branch)
  const double tx = vx - vn * nx, ty = vy - vn * ny, tz = vz - vn * nz;
  const double oldLength2 = sx * sx + sy * sy + sz * sz;
  const double along = sx * nx + sy * ny + sz * nz;
  const double newLength2 = oldLength2 - along * along;
  const bool rescale = (oldLength2 > 0.0) & (newLength2 > 0.0);
  const double keep = std::sqrt((rescale ? oldLength2 : 1.0) / (rescale ? newLength2 : 1.0));  // 1 if not
  sx = (sx - along * nx) * keep + tx * dt;
  sy = (sy - along * ny) * keep + ty * dt;
  sz = (sz - along * nz) * keep + tz * dt;

  const double ftMax = friction * std::abs(fn);  // |Fn|: = Fn for the repulsive-only law
  double gx, gy, gz;
  bool slides;
  if constexpr (Law == TangentialLaw::CapOfDampedForce) {
    // Ft = -kt s - gamma_t vt, capped at mu Fn; on the cap the spring is put back on the cone
    // (-kt s - gamma_t vt = Ft): one division gives both ftMax/|Ft| and 1/kt
    gx = -c.kt * sx - c.gammaT * tx, gy = -c.kt * sy - c.gammaT * ty, gz = -c.kt * sz - c.gammaT * tz;
    const double ft2 = gx * gx + gy * gy + gz * gz;
    slides = ft2 > ftMax * ftMax;
    const double ftNorm = std::sqrt(ft2);
    const double inverse = 1.0 / (slides ? ftNorm * c.kt : 1.0);
    const double capScale = ftMax * c.kt * inverse;  // ftMax / |Ft|
    const double inverseKt = ftNorm * inverse;       // 1 / kt
    gx = slides ? gx * capScale : gx;
    gy = slides ? gy * capScale : gy;
    gz = slides ? gz * capScale : gz;
    sx = slides ? -(gx + c.gammaT * tx) * inverseKt : sx;
    sy = slides ? -(gy + c.gammaT * ty) * inverseKt : sy;
    sz = slides ? -(gz + c.gammaT * tz) * inverseKt : sz;
  } else {
    // LIGGGHTS: the spring force -kt s alone meets the cap; sliding, the spring is scaled onto the
    // cone (s ftMax/(kt |s|)) and the force is the scaled spring's, undamped; sticking, it is damped
    const double sx0 = -c.kt * sx, sy0 = -c.kt * sy, sz0 = -c.kt * sz;
    const double fs2 = sx0 * sx0 + sy0 * sy0 + sz0 * sz0;
    slides = fs2 > ftMax * ftMax;
    const double ratio = ftMax / (slides ? std::sqrt(fs2) : 1.0);  // ftMax / (kt |s|) when sliding
    gx = slides ? sx0 * ratio : sx0 - c.gammaT * tx;
    gy = slides ? sy0 * ratio : sy0 - c.gammaT * ty;
    gz = slides ? sz0 * ratio : sz0 - c.gammaT * tz;
    sx = slides ? sx * ratio : sx;
    sy = slides ? sy * ratio : sy;
    sz = slides ? sz * ratio : sz;
  }
  fx = fn * nx + gx;
  fy = fn * ny + gy;
  fz = fn * nz + gz;
  normalForce = fn;
  sliding = slides ? 1.0 : 0.0;
}

// Evaluates the contact and advances the tangential spring in place.
//   overlap            delta_n > 0 [m]
//   normal             unit vector from j towards i
//   relativeVelocity   velocity of i's contact point minus j's [m/s]
//   spring             accumulated tangential displacement [m] (in/out), kept in the tangent plane
//   effectiveRadius    R* [m], effectiveMass m* [kg], dt [s]
inline ContactOutput hertzMindlinContact(const HertzPairMaterial& pm, double effectiveRadius, double effectiveMass,
                                         double overlap, const Eigen::Vector3d& normal,
                                         const Eigen::Vector3d& relativeVelocity, Eigen::Vector3d& spring,
                                         double dt) {
  ContactOutput out;
  double sliding = 0.0;
  const HertzCoefficients c = hertzCoefficients(pm, effectiveRadius, effectiveMass, overlap);
  if (pm.tangentialLaw == TangentialLaw::LiggghtsSpringCap)
    hertzMindlinForces<TangentialLaw::LiggghtsSpringCap>(
        c, pm.friction, pm.normalForceFloor, overlap, normal.x(), normal.y(), normal.z(), relativeVelocity.x(),
        relativeVelocity.y(), relativeVelocity.z(), spring.x(), spring.y(), spring.z(), dt, out.force.x(),
        out.force.y(), out.force.z(), out.normalForce, sliding);
  else
    hertzMindlinForces(c, pm.friction, pm.normalForceFloor, overlap, normal.x(), normal.y(), normal.z(), relativeVelocity.x(),
                       relativeVelocity.y(), relativeVelocity.z(), spring.x(), spring.y(), spring.z(), dt,
                       out.force.x(), out.force.y(), out.force.z(), out.normalForce, sliding);
  out.sliding = sliding != 0.0;
  return out;
}

// Theoretical Hertz contact duration for an elastic impact at approach speed v0 [s]:
// t_c = 2.87 (m*^2 / (R* Y*^2 v0))^(1/5) (Johnson 1985, Eq. 11.24).
inline double hertzContactDuration(double effectiveMass, double effectiveRadius, double effectiveYoung,
                                   double approachSpeed) {
  return 2.868 * std::pow(effectiveMass * effectiveMass /
                              (effectiveRadius * effectiveYoung * effectiveYoung * approachSpeed),
                          0.2);
}

// Elastic energy stored in a Hertz contact at overlap delta [J]: (8/15) Y* sqrt(R*) delta^(5/2).
inline double hertzElasticEnergy(double effectiveYoung, double effectiveRadius, double overlap) {
  return (8.0 / 15.0) * effectiveYoung * std::sqrt(effectiveRadius) * std::pow(overlap, 2.5);
}

}  // namespace icebond::ice
