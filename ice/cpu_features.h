#pragma once
// What the CPU can run, asked once: the batched kernels (pair_batch, bond_batch) pick their AVX2
// build where it exists and their baseline (SSE2) build otherwise.
namespace icebond::ice {

inline bool cpuHasAvx2() {
#if defined(__x86_64__) && !defined(__AVX2__)
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;  // not x86-64, or the whole build already targets AVX2 (one build only)
#endif
}

}  // namespace icebond::ice
