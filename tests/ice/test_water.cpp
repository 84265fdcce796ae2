// A floating ice sphere settles at the draft where the submerged cap displaces its own weight.
#include <gtest/gtest.h>

#include <cmath>

#include "ice/particle_system.h"

using namespace icebond::ice;

namespace {
// Draft h of a sphere of density rho in water rho_w: pi h^2 (3R - h) / 3 = (rho/rho_w) 4/3 pi R^3.
double analyticDraft(double radius, double ratio) {
  double lo = 0, hi = 2 * radius;
  for (int k = 0; k < 200; ++k) {
    const double h = 0.5 * (lo + hi);
    const double v = M_PI * h * h * (3 * radius - h) / 3.0;
    (v < ratio * 4.0 / 3.0 * M_PI * radius * radius * radius ? lo : hi) = h;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

TEST(Water, FloatingSphereDraftMatchesCapVolume) {
  ParticleSystemConfig c;
  c.water.enabled = true;
  c.water.density = 1025.0;
  c.water.dragCoefficient = 1.0;
  ParticleSystem ps(c);
  const double radius = 0.38;
  ps.addParticle({0, 0, 0.3}, radius);  // released 0.3 m above its float line
  const double dt = 1e-3;
  double meanZ = 0;
  int samples = 0;
  for (int k = 0; k < 120000; ++k) {
    ps.computeForces(dt);
    ps.integrate(dt);
    if (k >= 100000) {  // average the small residual oscillation over the last 20 s
      meanZ += ps.store().position[0].z();
      ++samples;
    }
  }
  meanZ /= samples;
  const double draft = radius - meanZ;  // depth of the lowest point below z = 0
  const double expected = analyticDraft(radius, 900.0 / 1025.0);
  EXPECT_NEAR(draft, expected, 0.005 * expected) << "draft " << draft << " m vs cap-volume " << expected << " m";
}

TEST(Water, DragPullsParticleToCurrent) {
  // a fully submerged neutrally buoyant sphere reaches the current speed (terminal state of quadratic drag)
  ParticleSystemConfig c;
  c.water.enabled = true;
  c.water.density = 900.0;  // equal to ice: neutral
  c.water.current = {0.5, 0, 0};
  c.gravity = {0, 0, -9.80665};
  ParticleSystem ps(c);
  ps.addParticle({0, 0, -5}, 0.38);
  for (int k = 0; k < 200000; ++k) {
    ps.computeForces(1e-3);
    ps.integrate(1e-3);
  }
  EXPECT_NEAR(ps.store().velocity[0].x(), 0.5, 0.01);
  EXPECT_NEAR(ps.store().velocity[0].z(), 0.0, 1e-9);
}

TEST(Water, BadConfigurationIsAnError) {
  ParticleSystemConfig c;
  c.water.enabled = true;
  c.water.density = -1;
  EXPECT_THROW(ParticleSystem ps(c), std::invalid_argument);
}
