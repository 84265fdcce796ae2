#pragma once
// A batch of sphere-against-surface contacts (a particle on a Bullet body's leaf: floors, sea beds,
// hulls) for the Hertz–Mindlin law of ice/hertz_mindlin.h, evaluated lane by lane like the particle
// pairs (ice/pair_batch.h). The caller finds the contacts (overlap, normal, relative velocity of
// the contact points, the previous spring) and sums the loads; the batch runs the law, whose square
// roots and divisions then overlap across contacts instead of waiting on each other.
//
// Each lane performs exactly the operations of hertzMindlinContact with R* = the sphere's radius and
// m* = its mass (a body is infinitely stiff and heavy against a particle), so a lane's force and
// spring are bitwise those of the scalar law (tested).
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

#include "ice/hertz_mindlin.h"

namespace icebond::ice {

constexpr int kSurfaceContactBatchSize = 16;
struct alignas(64) SurfaceContactBatch {
  // the caller's: which contact a lane is, and what it needs to sum the loads
  std::uint32_t particle[kSurfaceContactBatchSize], leaf[kSurfaceContactBatchSize];
  // in: overlap, sphere radius and mass, unit normal (surface -> centre), relative velocity of the
  // contact points, spring (in/out), pair material
  alignas(64) double overlap[kSurfaceContactBatchSize], radius[kSurfaceContactBatchSize], mass[kSurfaceContactBatchSize];
  double nx[kSurfaceContactBatchSize], ny[kSurfaceContactBatchSize], nz[kSurfaceContactBatchSize];
  double vx[kSurfaceContactBatchSize], vy[kSurfaceContactBatchSize], vz[kSurfaceContactBatchSize];
  double sx[kSurfaceContactBatchSize], sy[kSurfaceContactBatchSize], sz[kSurfaceContactBatchSize];
  double young[kSurfaceContactBatchSize], shear[kSurfaceContactBatchSize], beta[kSurfaceContactBatchSize];
  double friction[kSurfaceContactBatchSize], shearRoot[kSurfaceContactBatchSize], normalFloor[kSurfaceContactBatchSize];
  // the caller's: centre -> contact point, and body centre of mass -> contact point
  double armx[kSurfaceContactBatchSize], army[kSurfaceContactBatchSize], armz[kSurfaceContactBatchSize];
  double leverx[kSurfaceContactBatchSize], levery[kSurfaceContactBatchSize], leverz[kSurfaceContactBatchSize];
  // out: force on the sphere
  double fx[kSurfaceContactBatchSize], fy[kSurfaceContactBatchSize], fz[kSurfaceContactBatchSize];
  // the tangential rule of every lane (HertzPairMaterial::tangentialLaw; one restitution model per
  // world, so one rule per batch): each build has a loop per rule and runs this one
  TangentialLaw tangentialLaw = TangentialLaw::CapOfDampedForce;
  int count = 0;

  // Lane l's inputs of the law (hertzMindlinContact's arguments with R* = radius, m* = mass).
  void setLaw(int l, double sphereOverlap, double sphereRadius, double sphereMass, const Eigen::Vector3d& normal,
              const Eigen::Vector3d& relativeVelocity, const Eigen::Vector3d& spring, const HertzPairMaterial& pm);
};
static_assert(offsetof(SurfaceContactBatch, overlap) % 64 == 0 && sizeof(double) * kSurfaceContactBatchSize % 64 == 0,
              "the lane arrays must start on 64-byte boundaries (whole vectors, no peeled lanes)");

// Evaluates lanes [0, count): forces and updated springs; AVX-512, AVX2 or SSE2 as the CPU allows,
// the same IEEE operations in each (ice/cpu_features.h).
void evaluateSurfaceContactBatch(SurfaceContactBatch& batch, double dt);
// The three builds, for tests (AVX2 only where cpuHasAvx2(), AVX-512 only where cpuHasAvx512()).
void evaluateSurfaceContactBatchGeneric(SurfaceContactBatch& batch, double dt);
void evaluateSurfaceContactBatchAvx2(SurfaceContactBatch& batch, double dt);
void evaluateSurfaceContactBatchAvx512(SurfaceContactBatch& batch, double dt);

}  // namespace icebond::ice
