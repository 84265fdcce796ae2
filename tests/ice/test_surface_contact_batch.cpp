// The sphere-against-surface batch (ice/surface_contact_batch.h) against the single-contact law:
// each lane must give bitwise the force and spring of hertzMindlinContact with R* = the sphere's
// radius and m* = its mass (what IceWorld's body contacts used before the batch), in every build the
// CPU has, at counts around each vector width, with sticking and sliding lanes, and two materials in
// one batch, for each restitution model (its normal floor and its tangential rule: one model per
// world, so one per batch).
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <random>

#include "ice/cpu_features.h"
#include "ice/hertz_mindlin.h"
#include "ice/surface_contact_batch.h"

using namespace icebond::ice;

TEST(SurfaceContactBatch, EveryBuildMatchesTheSingleContactLawBitwise) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Material ice = defaultIce(), steel = defaultIce();
  steel.youngsModulus = 200e9;
  steel.poissonRatio = 0.3;
  steel.friction = 0.15;
  const double dt = 5e-5;
  for (RestitutionModel model : {RestitutionModel::ExactHertz, RestitutionModel::LinearSpringClosedForm,
                                 RestitutionModel::LiggghtsUnclipped}) {
  SCOPED_TRACE("restitution model " + std::to_string(int(model)));
  const HertzPairMaterial materials[2] = {combineMaterials(ice, steel, model, 0.1, 0.2),
                                          combineMaterials(ice, ice, model, 0.3, 0.3)};
  const bool liggghts = model == RestitutionModel::LiggghtsUnclipped;
  ASSERT_EQ(materials[1].normalForceFloor, liggghts ? -std::numeric_limits<double>::infinity() : 0.0);
  ASSERT_EQ(materials[1].tangentialLaw, liggghts ? TangentialLaw::LiggghtsSpringCap : TangentialLaw::CapOfDampedForce);
  int sliding = 0, sticking = 0, pulling = 0;
  for (int count : {1, 2, 3, 4, 5, 7, 8, 9, 15, kSurfaceContactBatchSize}) {
    SurfaceContactBatch batch;
    batch.count = count;
    batch.tangentialLaw = materials[0].tangentialLaw;
    ContactOutput expected[kSurfaceContactBatchSize];
    Eigen::Vector3d expectedSpring[kSurfaceContactBatchSize];
    for (int l = 0; l < count; ++l) {
      const HertzPairMaterial& pm = materials[l % 2];
      const Eigen::Vector3d normal = Eigen::Vector3d(u(rng), u(rng), u(rng) + 1.5).normalized();
      // fast lanes and slow ones; springs from a few steps of history, some long enough to slide
      const double speed = l % 3 == 0 ? 0.5 : 1e-3;
      const Eigen::Vector3d v(speed * u(rng), speed * u(rng), speed * u(rng));
      Eigen::Vector3d spring = (l % 4 == 0 ? 1e-3 : 1e-8) * Eigen::Vector3d(u(rng), u(rng), u(rng));
      spring -= spring.dot(normal) * normal;
      const double overlap = 1e-4 * (1.5 + u(rng)), radius = 0.38 + 0.05 * u(rng);
      batch.setLaw(l, overlap, radius, 900.0 * 4.0 / 3.0 * M_PI * std::pow(radius, 3), normal, v, spring, pm);
      expectedSpring[l] = spring;
      expected[l] = hertzMindlinContact(pm, batch.radius[l], batch.mass[l], batch.overlap[l], normal, v,
                                        expectedSpring[l], dt);
      sliding += expected[l].sliding;
      sticking += !expected[l].sliding;
      pulling += expected[l].normalForce < 0.0;
    }
    std::vector<void (*)(SurfaceContactBatch&, double)> builds = {evaluateSurfaceContactBatchGeneric,
                                                                 evaluateSurfaceContactBatch};
    if (cpuHasAvx2()) builds.push_back(evaluateSurfaceContactBatchAvx2);
    if (cpuHasAvx512()) builds.push_back(evaluateSurfaceContactBatchAvx512);
    for (auto* build : builds) {
      SurfaceContactBatch b = batch;
      build(b, dt);
      for (int l = 0; l < count; ++l) {
        EXPECT_EQ(b.fx[l], expected[l].force.x()) << "count " << count << " lane " << l;
        EXPECT_EQ(b.fy[l], expected[l].force.y());
        EXPECT_EQ(b.fz[l], expected[l].force.z());
        EXPECT_EQ(b.sx[l], expectedSpring[l].x());
        EXPECT_EQ(b.sy[l], expectedSpring[l].y());
        EXPECT_EQ(b.sz[l], expectedSpring[l].z());
      }
    }
  }
  // the cases compared: both branches of the Coulomb cap, and the law that may pull
  EXPECT_GT(sliding, 5);
  EXPECT_GT(sticking, 5);
  if (liggghts) {
    EXPECT_GT(pulling, 0);
  }
  }
}
