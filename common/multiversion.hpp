#pragma once
// FORAGE_MULTIVERSION before a hot function's definition compiles it three times, for plain
// x86-64 (SSE2), x86-64-v3 (AVX2) and x86-64-v4 (AVX-512), and the loader picks the best the
// CPU has (GCC's target_clones): the default build runs its loops at full width on a new CPU
// and still runs on any x86-64. Each version computes the same bits: the vectoriser only puts
// independent IEEE operations side by side (-ffp-contract=off: no fused multiply-add; no
// -ffast-math: no reassociation), and the functions call no libm (common/portable_math.hpp).
// scripts/cross-cpu-check runs the plain version under an emulated SSE2-only CPU and compares.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define FORAGE_MULTIVERSION \
  __attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
#else
#define FORAGE_MULTIVERSION
#endif
