// The same granular-bed run gives the same final-state hash twice with the same thread count.
// Across thread counts the contact sums are added in a different order (per-thread partial sums,
// ice/particle_system.cpp), so 1 and 2 threads agree to round-off, not bitwise.
#include <gtest/gtest.h>

#ifdef ICEBOND_HAVE_OPENMP
#include <omp.h>
#endif

#include <cmath>
#include <vector>

#include "scenes/granular_bed_scene.h"

using namespace icebond::scenes;

namespace {
struct BedRun {
  std::uint64_t hash = 0;
  std::vector<Eigen::Vector3d> position, velocity;
};

BedRun runBed(int threads) {
#ifdef ICEBOND_HAVE_OPENMP
  omp_set_num_threads(threads);
#else
  (void)threads;
#endif
  GranularBedSetup s;
  s.particles = 3 * 40 * 40;  // large enough that every OpenMP loop runs in parallel
  GranularBed bed = buildGranularBed(s);
  // disturb the lattice so contacts, rebuilds and friction all happen
  auto& st = bed.world->particles().store();
  for (std::size_t i = 0; i < st.size(); ++i) st.velocity[i] = {0.3 * std::sin(0.7 * i), 0.3 * std::cos(1.3 * i), -0.2};
  for (int k = 0; k < 300; ++k) bed.world->step();
  return {bed.world->particles().stateHash(), st.position, st.velocity};
}
}  // namespace

TEST(Determinism, SameHashTwiceWithSameThreadCount) {
  EXPECT_EQ(runBed(2).hash, runBed(2).hash);
  EXPECT_EQ(runBed(1).hash, runBed(1).hash);
}

TEST(Determinism, OneAndTwoThreadsAgreeToRoundOff) {
  const BedRun a = runBed(1), b = runBed(2);
  double dx = 0.0, dv = 0.0, vmax = 0.0;
  for (std::size_t i = 0; i < a.position.size(); ++i) {
    dx = std::max(dx, (a.position[i] - b.position[i]).norm());
    dv = std::max(dv, (a.velocity[i] - b.velocity[i]).norm());
    vmax = std::max(vmax, a.velocity[i].norm());
  }
  RecordProperty("max_position_difference_m", std::to_string(dx));
  RecordProperty("max_velocity_difference_m_per_s", std::to_string(dv));
  std::printf("1 vs 2 threads after 300 steps: max |dx| = %.3g m, max |dv| = %.3g m/s (max |v| %.3g m/s)\n", dx, dv,
              vmax);
  // round-off (1e-16 relative) grown over 300 steps of a dense, colliding bed (measured 5e-15 m,
  // 2e-11 of the largest speed): a different summation order must stay at that level, far below
  // the 1e-4 m scale of the contact overlaps
  EXPECT_LT(dx, 1e-10);
  EXPECT_LT(dv, 1e-8 * vmax);
}
