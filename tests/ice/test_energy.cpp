// With e = 1 and no friction the contact law is conservative: the total energy of a dense bed
// (kinetic + Hertz elastic + gravitational) must not drift. The bed: 4 free hcp layers of ice
// spheres, touching, with random velocities, on a floor of fixed spheres, periodic in x and y.
#include <gtest/gtest.h>

#include <random>

#include "ice/particle_system.h"

using namespace icebond::ice;

TEST(Energy, ElasticFrictionlessDenseBedConservesEnergy) {
  ParticleSystemConfig c;
  const double d = 0.76, r = 0.38;
  const int perRow = 10, rows = 10, layers = 5;  // layer 0 is the fixed floor
  const double rowSpacing = d * std::sqrt(3.0) / 2.0;
  c.periodic.periodicX = c.periodic.periodicY = true;
  c.periodic.lower = {0, 0};
  c.periodic.upper = {perRow * d, rows * rowSpacing};
  c.skin = 0.05;
  ParticleSystem ps(c);
  Material ice = defaultIce();
  ice.restitution = 1.0;
  ice.friction = 0.0;
  ps.setMaterial(0, ice);
  std::mt19937 rng(3);
  std::normal_distribution<double> nv(0.0, 0.05);
  for (int l = 0; l < layers; ++l)
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < perRow; ++i) {
        Eigen::Vector3d x((i + 0.25 + (j % 2) * 0.5 + (l % 2) * 0.5) * d,
                          (j + 0.25 + (l % 2) / 3.0) * rowSpacing, r + l * d * std::sqrt(2.0 / 3.0));
        c.periodic.wrap(x);
        const std::size_t k = ps.addParticle(x, r);
        if (l == 0) ps.store().flags[k] |= kParticleFixed;
        else ps.store().velocity[k] = {nv(rng), nv(rng), nv(rng)};
      }
  const double dt = 2e-5;  // ~1/150 of the Hertz contact duration at 0.1 m/s
  auto total = [&] {
    double pe = 0;
    for (std::size_t i = 0; i < ps.store().size(); ++i)
      if (!(ps.store().flags[i] & kParticleFixed)) pe -= ps.store().mass[i] * c.gravity.dot(ps.store().position[i]);
    return ps.synchronizedKineticEnergy(dt) + ps.contactElasticEnergy() + pe;
  };
  ps.computeForces(dt);
  const double e0 = total();
  const double scale = ps.synchronizedKineticEnergy(dt);  // the energy in play: the initial kinetic energy
  double maxDev = 0;
  std::size_t minContacts = ~std::size_t(0);
  for (int n = 0; n < 10000; ++n) {
    ps.integrate(dt);
    ps.computeForces(dt);
    maxDev = std::max(maxDev, std::abs(total() - e0) / scale);
    minContacts = std::min(minContacts, ps.activeContactCount());
  }
  EXPECT_GT(minContacts, 200u) << "the bed must stay dense";
  EXPECT_LT(maxDev, 1e-3) << "max energy deviation over 1e4 steps, relative to the initial kinetic energy";
  RecordProperty("max_relative_energy_deviation", std::to_string(maxDev));
}
