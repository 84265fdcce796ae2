// Google Benchmark programs for the particle hot paths: the pure Hertz–Mindlin law, and one full
// IceWorld step of the granular-bed case (items/s = particle-steps per second).
//   build/bench/bench_particles [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#ifdef ICEBOND_HAVE_OPENMP
#include <omp.h>
#endif

#include "ice/hertz_mindlin.h"
#include "scenes/granular_bed_scene.h"

using namespace icebond;

static void BM_HertzMindlinContact(benchmark::State& state) {
  const ice::Material m = ice::defaultIce();
  const ice::HertzPairMaterial pm =
      ice::combineMaterials(m, m, ice::RestitutionModel::ExactHertz, m.restitution, m.friction);
  Eigen::Vector3d spring(1e-6, 2e-6, 0.0);
  const Eigen::Vector3d n = Eigen::Vector3d(0.1, 0.2, 1.0).normalized();
  const Eigen::Vector3d v(0.01, -0.02, -0.1);
  double sink = 0;
  for (auto _ : state) {
    const ice::ContactOutput c = ice::hertzMindlinContact(pm, 0.19, 100.0, 1e-4, n, v, spring, 5e-5);
    sink += c.normalForce;
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HertzMindlinContact);

static void BM_GranularBedStep(benchmark::State& state) {
#ifdef ICEBOND_HAVE_OPENMP
  omp_set_num_threads(int(state.range(1)));
#endif
  scenes::GranularBedSetup s;
  s.particles = state.range(0);
  scenes::GranularBed bed = scenes::buildGranularBed(s);
  bed.world->step();  // builds the neighbour list
  const std::size_t n = bed.world->particles().store().size();
  for (auto _ : state) bed.world->step();
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
  state.SetLabel("particle-steps");
}
BENCHMARK(BM_GranularBedStep)->Args({3000, 1})->Args({30000, 1})->Args({30000, 2})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
