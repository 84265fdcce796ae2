#pragma once
// The parallel bond of Potyondy & Cundall (2004), "A bonded-particle model for rock",
// Int. J. Rock Mech. Min. Sci. 41, 1329-1364, section 2.2 (their Eq. 7-12), as used by the seed
// paper (Jang & Kim 2021, Eq. 6-7) and corrected in DESIGN.md section 4:
//
//   bond radius         R = lambda min(Ri, Rj)
//   section             A = pi R^2,  I = pi R^4 / 4,  J = pi R^4 / 2
//   stiffness per area  kn = E / (Ri + Rj),  ks = G / (Ri + Rj),  G = E / (2 (1 + nu))
//   increments          dFs = -ks A dUs,  dMt = -ks J dThn,  dMb = -kn I dThs
//   normal force        Fn  =  kn A (L0 - L)           (compression positive)
//
// The stored shear force Fs and bending moment Mb are rotated with the bond: first by the mean spin
// of the two particles over the step, then by the smallest rotation that takes the rotated old normal
// onto the new one (exact for a rigid motion; PFC's two-step update is its first-order form).
//
// The normal force is written in total form, kn A (L0 - L), rather than as PFC's increment
// dFn = kn A dUn. The two agree to first order in dt (dUn = -dL), but the total form does not drift
// from the geometry over 1e5-1e6 steps and is exactly zero under any rigid motion (DESIGN.md allows
// this; see docs/bonds.md).
//
// Sign conventions: n points from particle i (first) to j (second); Fs, Mt n and Mb are the loads the
// bond puts on j (i gets minus them, plus the moment of the force about its own centre); dUs is j's
// tangential displacement relative to i at the bond centre over the step and dTh = (wj - wi) dt.
// Pure functions: kinematics in, new bond state and particle loads out. Eigen only.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <algorithm>
#include <cmath>

namespace icebond::ice {

// Cross-section of a parallel bond.
struct BondSection {
  double radius = 0.0;        // R [m]
  double area = 0.0;          // A = pi R^2 [m^2]
  double inertia = 0.0;       // I = pi R^4 / 4 [m^4]
  double polarInertia = 0.0;  // J = pi R^4 / 2 [m^4]
};

inline BondSection bondSection(double radiusI, double radiusJ, double radiusMultiplier) {
  BondSection s;
  s.radius = radiusMultiplier * std::min(radiusI, radiusJ);
  const double r2 = s.radius * s.radius;
  s.area = M_PI * r2;
  s.inertia = 0.25 * M_PI * r2 * r2;
  s.polarInertia = 0.5 * M_PI * r2 * r2;
  return s;
}

// Stiffness of a whole bond: kn A, ks A, ks J, kn I.
struct BondStiffness {
  double normal = 0.0;  // kn A [N/m]
  double shear = 0.0;   // ks A [N/m]
  double twist = 0.0;   // ks J [N m/rad]
  double bend = 0.0;    // kn I [N m/rad]
};

inline BondStiffness bondStiffness(const BondSection& s, double youngsModulus, double poissonRatio, double radiusI,
                                   double radiusJ) {
  const double kn = youngsModulus / (radiusI + radiusJ);                              // [Pa/m]
  const double ks = youngsModulus / (2.0 * (1.0 + poissonRatio)) / (radiusI + radiusJ);  // [Pa/m]
  return {kn * s.area, ks * s.area, ks * s.polarInertia, kn * s.inertia};
}

// Viscous bond damping (optional; zero in Potyondy & Cundall): c = 2 zeta sqrt(k m*) per mode, with
// m* the reduced mass (translation) or reduced moment of inertia (rotation) of the pair.
struct BondDamping {
  double normal = 0.0;  // [N s/m]
  double shear = 0.0;   // [N s/m]
  double twist = 0.0;   // [N m s/rad]
  double bend = 0.0;    // [N m s/rad]
};

inline BondDamping bondDamping(const BondStiffness& k, double dampingRatio, double reducedMass,
                               double reducedInertia) {
  if (dampingRatio <= 0.0) return {};
  const double z2 = 2.0 * dampingRatio;
  return {z2 * std::sqrt(k.normal * reducedMass), z2 * std::sqrt(k.shear * reducedMass),
          z2 * std::sqrt(k.twist * reducedInertia), z2 * std::sqrt(k.bend * reducedInertia)};
}

// What the bond carries between steps.
struct BondState {
  double restLength = 0.0;                                // L0 [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();      // unit i -> j at the last update [-]
  double normalForce = 0.0;                               // Fn, compression positive [N]
  Eigen::Vector3d shearForce = Eigen::Vector3d::Zero();   // Fs on j, in the bond plane [N]
  double twistMoment = 0.0;                               // Mt, on j about n [N m]
  Eigen::Vector3d bendMoment = Eigen::Vector3d::Zero();   // Mb on j, in the bond plane [N m]
};

// Relative kinematics of the two particles now (after the step's integration).
struct BondKinematics {
  Eigen::Vector3d separation = Eigen::Vector3d::UnitX();  // xj - xi (minimum image) [m]
  double radiusI = 0.0, radiusJ = 0.0;                    // [m]
  Eigen::Vector3d velocityI = Eigen::Vector3d::Zero(), velocityJ = Eigen::Vector3d::Zero();  // [m/s]
  Eigen::Vector3d angularVelocityI = Eigen::Vector3d::Zero(), angularVelocityJ = Eigen::Vector3d::Zero();  // [rad/s]
};

// Loads on the two particles (about their own centres).
struct BondLoads {
  Eigen::Vector3d forceOnJ = Eigen::Vector3d::Zero();   // on j; i gets -forceOnJ [N]
  Eigen::Vector3d torqueOnI = Eigen::Vector3d::Zero();  // [N m]
  Eigen::Vector3d torqueOnJ = Eigen::Vector3d::Zero();  // [N m]
};

// Rodrigues' formula for the rotation by the rotation vector phi (angle a = |phi| about phi / a):
//   R v = c v + s (phi x v) + t phi (phi . v),  c = cos a,  s = sin(a) / a,  t = (1 - cos a) / a^2.
// Bonds turn by |w| dt ~ 1e-4 rad a step: below a = 1e-3 the series of c, s and t to a^6 are exact
// to 1e-22 and need neither sqrt nor sine and cosine.
struct RotationCoefficients {
  double c = 1.0, s = 1.0, t = 0.5;
};
constexpr double kRotationSeriesLimit2 = 1e-6;  // a^2 below which the series holds (a < 1e-3 rad)
// The series alone (for a^2 < kRotationSeriesLimit2), also used lane by lane (ice/bond_batch.cpp).
[[gnu::always_inline]] inline RotationCoefficients rotationSeriesCoefficients(double angle2) {
  RotationCoefficients r;
  const double half = 1.0 - angle2 / 12.0 * (1.0 - angle2 / 30.0);  // 2 (1 - cos a) / a^2
  r.c = 1.0 - 0.5 * angle2 * half;
  r.s = 1.0 - angle2 / 6.0 * (1.0 - angle2 / 20.0 * (1.0 - angle2 / 42.0));
  r.t = 0.5 * half;
  return r;
}
inline RotationCoefficients rotationCoefficients(double angle2) {
  RotationCoefficients r;
  if (angle2 < kRotationSeriesLimit2) {
    r = rotationSeriesCoefficients(angle2);
  } else {
    const double a = std::sqrt(angle2);
    r.c = std::cos(a);
    r.s = std::sin(a) / a;
    r.t = (1.0 - r.c) / angle2;
  }
  return r;
}
inline Eigen::Vector3d rotate(const Eigen::Vector3d& v, const Eigen::Vector3d& phi, const RotationCoefficients& r) {
  return r.c * v + r.s * phi.cross(v) + (r.t * phi.dot(v)) * phi;
}
inline Eigen::Vector3d rotateByVector(const Eigen::Vector3d& v, const Eigen::Vector3d& phi) {
  return rotate(v, phi, rotationCoefficients(phi.squaredNorm()));
}

// The smallest rotation taking unit a onto unit b (a . b > -1): v + k x v + k x (k x v) / (1 + a.b)
// with k = a x b; prepared once for several vectors.
struct RotationOnto {
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // a x b = sin(theta) k
  double inverseOnePlusCos = 1.0;                  // 1 / (1 + cos theta)
  bool degenerate = false;                         // a = -b: no unique rotation; vectors are kept
};
constexpr double kFlipCosine = -1.0 + 1e-12;  // a . b at or below it: a flip within one step (never in practice)
inline RotationOnto rotationOnto(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  RotationOnto r;
  r.axis = a.cross(b);
  const double c = a.dot(b);
  r.degenerate = c <= kFlipCosine;
  r.inverseOnePlusCos = r.degenerate ? 0.0 : 1.0 / (1.0 + c);
  return r;
}
inline Eigen::Vector3d rotate(const Eigen::Vector3d& v, const RotationOnto& r) {
  if (r.degenerate) return v;
  const Eigen::Vector3d kv = r.axis.cross(v);
  return v + kv + r.axis.cross(kv) * r.inverseOnePlusCos;
}
inline Eigen::Vector3d rotateOnto(const Eigen::Vector3d& v, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return rotate(v, rotationOnto(a, b));
}

// Advances the bond over one step dt: rotates the stored shear force and bending moment with the bond,
// adds the elastic increments, and returns the new state. Also gives the bond-centre relative
// velocity (j relative to i) and the relative angular velocity, for damping.
struct BondUpdate {
  BondState state;
  Eigen::Vector3d armI = Eigen::Vector3d::Zero();  // bond centre - xi [m]
  Eigen::Vector3d armJ = Eigen::Vector3d::Zero();  // bond centre - xj [m]
  Eigen::Vector3d relativeVelocity = Eigen::Vector3d::Zero();         // at the bond centre, j - i [m/s]
  Eigen::Vector3d relativeAngularVelocity = Eigen::Vector3d::Zero();  // wj - wi [rad/s]
};

[[gnu::always_inline]] inline BondUpdate advanceParallelBond(const BondState& old, const BondKinematics& k, const BondStiffness& stiff,
                                      double dt) {
  BondUpdate u;
  BondState& s = u.state;
  s.restLength = old.restLength;
  const double length = k.separation.norm();
  const Eigen::Vector3d n = k.separation / length;

  // rotate stored vectors with the bond: mean spin (one sincos for all three), then the residual
  // tilt onto the new normal
  const Eigen::Vector3d spin = 0.5 * (k.angularVelocityI + k.angularVelocityJ) * dt;
  const RotationCoefficients bySpin = rotationCoefficients(spin.squaredNorm());
  const Eigen::Vector3d oldNormal = rotate(old.normal, spin, bySpin);
  const RotationOnto tilt = rotationOnto(oldNormal, n);
  Eigen::Vector3d fs = rotate(rotate(old.shearForce, spin, bySpin), tilt);
  Eigen::Vector3d mb = rotate(rotate(old.bendMoment, spin, bySpin), tilt);
  fs -= fs.dot(n) * n;  // remove round-off out of the plane
  mb -= mb.dot(n) * n;

  // relative kinematics at the bond centre (divides the centre line in the ratio of the radii)
  u.armI = length * k.radiusI / (k.radiusI + k.radiusJ) * n;
  u.armJ = u.armI - k.separation;
  u.relativeVelocity =
      (k.velocityJ + k.angularVelocityJ.cross(u.armJ)) - (k.velocityI + k.angularVelocityI.cross(u.armI));
  u.relativeAngularVelocity = k.angularVelocityJ - k.angularVelocityI;
  const Eigen::Vector3d vs = u.relativeVelocity - u.relativeVelocity.dot(n) * n;
  const double wn = u.relativeAngularVelocity.dot(n);
  const Eigen::Vector3d ws = u.relativeAngularVelocity - wn * n;

  // elastic update (Potyondy & Cundall 2004, Eq. 11-12)
  s.normal = n;
  s.normalForce = stiff.normal * (old.restLength - length);
  s.shearForce = fs - stiff.shear * dt * vs;
  s.twistMoment = old.twistMoment - stiff.twist * dt * wn;
  s.bendMoment = mb - stiff.bend * dt * ws;
  return u;
}

// Loads on the particles from the bond state plus viscous damping on the current rates.
[[gnu::always_inline]] inline BondLoads parallelBondLoads(const BondUpdate& u, const BondDamping& c) {
  const BondState& s = u.state;
  const Eigen::Vector3d& n = s.normal;
  const double vn = u.relativeVelocity.dot(n);
  const Eigen::Vector3d vs = u.relativeVelocity - vn * n;
  const double wn = u.relativeAngularVelocity.dot(n);
  const Eigen::Vector3d ws = u.relativeAngularVelocity - wn * n;
  BondLoads out;
  out.forceOnJ = s.normalForce * n + s.shearForce - c.normal * vn * n - c.shear * vs;
  const Eigen::Vector3d momentOnJ = s.twistMoment * n + s.bendMoment - c.twist * wn * n - c.bend * ws;
  out.torqueOnJ = momentOnJ + u.armJ.cross(out.forceOnJ);
  out.torqueOnI = -momentOnJ + u.armI.cross(-out.forceOnJ);
  return out;
}

}  // namespace icebond::ice
