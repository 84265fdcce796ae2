// The same granular-bed run gives the same final-state hash twice with the same thread count,
// and (by construction: per-pair forces, fixed-order gathers) with 1 and 2 threads.
#include <gtest/gtest.h>

#ifdef ICEBOND_HAVE_OPENMP
#include <omp.h>
#endif

#include "scenes/granular_bed_scene.h"

using namespace icebond::scenes;

namespace {
std::uint64_t runBed(int threads) {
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
  return bed.world->particles().stateHash();
}
}  // namespace

TEST(Determinism, SameHashTwiceWithSameThreadCount) {
  const std::uint64_t a = runBed(2), b = runBed(2);
  EXPECT_EQ(a, b);
}

TEST(Determinism, SameHashWithOneAndTwoThreads) { EXPECT_EQ(runBed(1), runBed(2)); }
