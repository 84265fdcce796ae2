// Geometry of the axisymmetric hull profile and exact (nonlinear) buoyancy against closed forms:
// frustum volumes for heave offsets that move the waterline along a cone, and the wall-sided
// formula for a tilted cylinder (Rawson & Tupper, "Basic Ship Theory", 5th ed., sec. 4.4).
#include <gtest/gtest.h>

#include <cmath>

#include "hydro/hull_profile.h"
#include "hydro/hydrostatics.h"
#include "common/validation.h"

using namespace icebond::hydro;

namespace {

// pi h/3 (r0^2 + r0 r1 + r1^2)
double frustum(double h, double r0, double r1) { return M_PI * h / 3.0 * (r0 * r0 + r0 * r1 + r1 * r1); }

// A spar-like profile: cylinder R = 18 m from the keel at -204 m to -3 m, cone at 40 deg to +4 m,
// upper cylinder to +15 m.
HullProfile sparProfile() {
  const double k = 1.0 / std::tan(40.0 * M_PI / 180.0);
  const double rTop = 18.0 + 7.0 * k;
  return HullProfile({{-204.0, 18.0}, {-3.0, 18.0}, {4.0, rTop}, {15.0, rTop}});
}

Eigen::Isometry3d heave(double z) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(0, 0, z);
  return p;
}

}  // namespace

TEST(HullProfile, RejectsBadStations) {
  EXPECT_THROW(HullProfile({{0, 1}}), icebond::ParameterError);
  EXPECT_THROW(HullProfile({{0, 1}, {0, 1}}), icebond::ParameterError);
  EXPECT_THROW(HullProfile({{0, 1}, {1, -1}}), icebond::ParameterError);
  try {
    HullProfile({{0, 1}, {1, -2}});
  } catch (const icebond::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("station 1 radius"), std::string::npos) << e.what();
  }
}

TEST(HullProfile, UprightIntegralsMatchClosedForms) {
  const HullProfile p = sparProfile();
  const double k = 1.0 / std::tan(40.0 * M_PI / 180.0);
  const double rw = 18.0 + 3.0 * k;
  const UprightDisplacement d = p.uprightBelow(0.0);
  const double vCyl = M_PI * 18.0 * 18.0 * 201.0, vCone = frustum(3.0, 18.0, rw);
  EXPECT_NEAR(d.volume, vCyl + vCone, 1e-9 * d.volume);
  EXPECT_NEAR(d.waterplaneArea, M_PI * rw * rw, 1e-9);
  EXPECT_NEAR(d.waterplaneInertia, M_PI * std::pow(rw, 4) / 4, 1e-6);
  // centroid of the cylinder at -103.5 m; cone part by its own closed form
  const double r0 = 18.0, r1 = rw, h = 3.0;
  const double coneCentroidFromBase =
      h * (r0 * r0 + 2 * r0 * r1 + 3 * r1 * r1) / (4 * (r0 * r0 + r0 * r1 + r1 * r1));
  const double zB = (vCyl * -103.5 + vCone * (-3.0 + coneCentroidFromBase)) / (vCyl + vCone);
  EXPECT_NEAR(d.centroidZ, zB, 1e-9 * std::abs(zB));
}

// Nonlinear buoyancy = rho g V_sub for heave offsets that move the waterline along the cone and
// past its top into the upper cylinder; tolerance 1e-9 relative (exact quadrature of polynomials).
TEST(HullBuoyancy, HeaveOffsetsAlongTheCone) {
  const HullProfile p = sparProfile();
  const double k = 1.0 / std::tan(40.0 * M_PI / 180.0);
  const double rTop = 18.0 + 7.0 * k;
  const WaterProperties water;
  NonlinearBuoyancy buoyancy(p, water);
  // the hull moves up by dz: the waterline sits at body level -dz
  for (double dz : {-8.0, -5.0, -2.0, 0.0, 1.0, 2.0, 2.9, 3.5, 5.0, 10.0}) {
    const double zw = -dz;  // body level of the water
    double v;
    if (zw <= -3.0) {
      v = M_PI * 18.0 * 18.0 * (zw + 204.0);
    } else if (zw <= 4.0) {
      v = M_PI * 18.0 * 18.0 * 201.0 + frustum(zw + 3.0, 18.0, 18.0 + (zw + 3.0) * k);
    } else {
      v = M_PI * 18.0 * 18.0 * 201.0 + frustum(7.0, 18.0, rTop) + M_PI * rTop * rTop * (zw - 4.0);
    }
    HullState s;
    s.pose = heave(dz);
    s.position(2) = dz;
    const Vector6d w = buoyancy.wrench(s);
    EXPECT_NEAR(w(2), water.density * water.gravity * v, 1e-9 * w(2)) << "heave offset " << dz << " m";
    EXPECT_NEAR(w(0), 0.0, 1e-6);
    EXPECT_NEAR(w(4), 0.0, 1e-3);
  }
}

// Wall-sided formula, exact while the waterline stays on the cylinder wall: volume unchanged, centre
// of buoyancy abscissa x_B = sin(t) (z_B + BM (1 + tan^2(t)/2)), BM = I_wp / V, for a rotation t about
// the waterplane centre. Tolerance 1e-7 relative.
TEST(HullBuoyancy, TiltedCylinderWallSidedFormula) {
  const double r = 5.0, draft = 20.0;
  const HullProfile p({{-draft, r}, {10.0, r}});
  const WaterProperties water;
  NonlinearBuoyancy buoyancy(p, water);
  const double v = M_PI * r * r * draft, zB = -draft / 2, bm = M_PI * std::pow(r, 4) / 4 / v;
  for (double deg : {0.5, 5.0, 15.0, 25.0}) {
    const double t = deg * M_PI / 180.0;
    HullState s;
    s.pose = Eigen::Isometry3d::Identity();
    s.pose.linear() = Eigen::AngleAxisd(t, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const SubmergedVolume sub = p.submerged(s.pose);
    EXPECT_NEAR(sub.volume, v, 1e-7 * v) << deg << " deg";
    const double xB = std::sin(t) * (zB + bm * (1 + 0.5 * std::tan(t) * std::tan(t)));
    EXPECT_NEAR(sub.centroid.x(), xB, 1e-7 * std::abs(zB)) << deg << " deg";
    const Vector6d w = buoyancy.wrench(s);
    EXPECT_NEAR(w(4), -water.density * water.gravity * v * xB, 1e-7 * std::abs(w(4))) << deg << " deg";
    // rolled the other way about x: the same magnitude, the sign mirrored
    s.pose.linear() = Eigen::AngleAxisd(t, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Vector6d wr = buoyancy.wrench(s);
    EXPECT_NEAR(wr(3), w(4), 1e-7 * std::abs(w(4)));
  }
}

// The nonlinear moment of a tilted cone-waterline hull tends to the linear one, -rho g (I_wp + V z_B) t,
// with an O(t^2) relative difference: within 1e-4 at 0.2 deg.
TEST(HullBuoyancy, SmallTiltMatchesLinearStiffness) {
  const HullProfile p = sparProfile();
  const WaterProperties water;
  NonlinearBuoyancy buoyancy(p, water);
  const Matrix6d c = buoyancyStiffness(p, water);
  const double t = 0.2 * M_PI / 180.0;
  HullState s;
  s.pose = Eigen::Isometry3d::Identity();
  s.pose.linear() = Eigen::AngleAxisd(t, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Vector6d w = buoyancy.wrench(s);
  EXPECT_NEAR(w(4), -c(4, 4) * t, 1e-4 * std::abs(c(4, 4) * t));
  EXPECT_NEAR(w(2), water.density * water.gravity * p.uprightBelow().volume, 1e-5 * w(2));
}

TEST(HullProfile, StripsCoverTheWettedHull) {
  const HullProfile p = sparProfile();
  const auto strips = p.strips(2.0, 0.0);
  double v = 0.0;
  for (const auto& s : strips) {
    EXPECT_LE(s.zHigh - s.zLow, 2.0 + 1e-9);
    v += M_PI * s.diameter * s.diameter / 4 * (s.zHigh - s.zLow);
  }
  EXPECT_NEAR(strips.front().zLow, -204.0, 1e-12);
  EXPECT_NEAR(strips.back().zHigh, 0.0, 1e-12);
  EXPECT_NEAR(v, p.uprightBelow().volume, 1e-4 * v);  // midpoint rule on the cone
}
