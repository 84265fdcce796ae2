#pragma once
// What the CPU can run, asked once: the batched kernels pick their widest build: the bond batch its
// AVX-512 build (8 lanes per instruction) where the CPU has AVX-512 F, DQ and VL, else both kernels
// (pair_batch, bond_batch) their AVX2 build (4 lanes), else their baseline (SSE2) build. All builds
// perform the same IEEE operations (no FMA contraction: -ffp-contract=off), so the results do not
// depend on the CPU.
//
// The target attributes of those builds (GCC and Clang; other compilers get one build):
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ICEBOND_AVX2_TARGET [[gnu::target("avx2")]]
#define ICEBOND_AVX512_TARGET [[gnu::target("avx512f,avx512dq,avx512vl,prefer-vector-width=512")]]
#else
#define ICEBOND_AVX2_TARGET
#define ICEBOND_AVX512_TARGET
#endif
namespace icebond::ice {

inline bool cpuHasAvx2() {
#if defined(__x86_64__) && !defined(__AVX2__)
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;  // not x86-64, or the whole build already targets AVX2 (one build only)
#endif
}

inline bool cpuHasAvx512() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                          __builtin_cpu_supports("avx512vl");
  return has;
#else
  return false;
#endif
}

// Calls the widest of a kernel's three builds this CPU runs (the batched kernels' dispatch).
template <class... Args>
inline void callWidestBuild(void (*avx512)(Args...), void (*avx2)(Args...), void (*generic)(Args...),
                            Args... args) {
  if (cpuHasAvx512()) avx512(args...);
  else if (cpuHasAvx2()) avx2(args...);
  else generic(args...);
}

}  // namespace icebond::ice
