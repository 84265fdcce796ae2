#pragma once
// Hertz–Mindlin contact with viscous damping and a Coulomb cap.
// Seed paper: Jang & Kim (2021) Eq. 4–5, as corrected in DESIGN.md section 4 (the form used by
// LIGGGHTS/EDEM: Tsuji-type damping gamma ~ sqrt(S m*), Mindlin no-slip tangential stiffness).
#include <Eigen/Core>
#include <cmath>

#include "ice/material.h"

namespace icebond::ice {

// Effective (pair) coefficients; computed once per material pair, the radius/mass part per contact.
struct HertzPairMaterial {
  double effectiveYoung = 0.0;  // Y* [Pa]
  double effectiveShear = 0.0;  // G* [Pa]
  double beta = 0.0;            // damping ratio ln(e)-type, <= 0 [-]
  double friction = 0.0;        // mu [-]
  double shearToNormalStiffnessRoot = 0.0;  // sqrt(St/Sn) = sqrt(4 G*/Y*) [-]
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
  return p;
}

// Result of one contact evaluation; force acts on body i (the one the normal points at).
struct ContactOutput {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // [N] on i (on j: minus this)
  double normalForce = 0.0;                         // [N] magnitude of the normal part, >= 0
  bool sliding = false;                             // the Coulomb cap was active
};

// Evaluates the contact and advances the tangential spring in place.
//   overlap            delta_n > 0 [m]
//   normal             unit vector from j towards i
//   relativeVelocity   velocity of i's contact point minus j's [m/s]
//   spring             accumulated tangential displacement [m] (in/out), kept in the tangent plane
//   effectiveRadius    R* [m], effectiveMass m* [kg], dt [s]
[[gnu::always_inline]] inline ContactOutput hertzMindlinContact(const HertzPairMaterial& pm, double effectiveRadius,
                                         double effectiveMass, double overlap, const Eigen::Vector3d& normal,
                                         const Eigen::Vector3d& relativeVelocity, Eigen::Vector3d& spring,
                                         double dt) {
  ContactOutput out;
  const double sqrtRd = std::sqrt(effectiveRadius * overlap);
  const double sn = 2.0 * pm.effectiveYoung * sqrtRd;  // Sn [N/m]
  const double st = 8.0 * pm.effectiveShear * sqrtRd;  // St [N/m]
  const double kn = (4.0 / 3.0) * pm.effectiveYoung * sqrtRd;
  const double kt = st;
  constexpr double kDampFactor = 1.8257418583505538;  // 2 sqrt(5/6)
  const double gammaN = -kDampFactor * pm.beta * std::sqrt(sn * effectiveMass);
  // sqrt(St m*) = sqrt(Sn m*) sqrt(St/Sn), and St/Sn = 4 G*/Y* is a constant of the pair
  const double gammaT = gammaN * pm.shearToNormalStiffnessRoot;

  // normal: Fn = kn delta + gamma_n d(delta)/dt, repulsive only
  const double vn = relativeVelocity.dot(normal);  // > 0 when separating
  const double overlapRate = -vn;
  double fn = kn * overlap + gammaN * overlapRate;
  if (fn < 0.0) fn = 0.0;
  out.normalForce = fn;

  // tangential: rotate the old spring into the current tangent plane, keeping its length
  const Eigen::Vector3d vt = relativeVelocity - vn * normal;
  const double oldLength2 = spring.squaredNorm();
  if (oldLength2 > 0.0) {
    const double along = spring.dot(normal);
    spring -= along * normal;
    const double newLength2 = oldLength2 - along * along;
    if (newLength2 > 0.0 && along != 0.0) spring *= std::sqrt(oldLength2 / newLength2);
  }
  spring += vt * dt;

  Eigen::Vector3d ft = -kt * spring - gammaT * vt;
  const double ftMax = pm.friction * fn;
  const double ftNorm2 = ft.squaredNorm();
  if (ftNorm2 > ftMax * ftMax) {
    out.sliding = true;
    ft *= (ftNorm2 > 0.0 ? ftMax / std::sqrt(ftNorm2) : 0.0);
    // put the spring back on the Coulomb cone: -kt s - gamma_t vt = ft
    spring = kt > 0.0 ? Eigen::Vector3d(-(ft + gammaT * vt) / kt) : Eigen::Vector3d::Zero();
  }
  out.force = fn * normal + ft;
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
