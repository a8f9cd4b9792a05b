#pragma once
// The SIMD level of every Highway kernel in the process (the network's, the arena's sensors):
// each is compiled for every x86 level (SSSE3, SSE4, AVX2, AVX-512 and plain C++) and runs the
// best one the CPU has. Every level gives the same bits (each lane does the same IEEE operations
// in the same order), so the level is a matter of speed alone; tests and FORAGE_SIMD pick one.
#include <string>
#include <vector>

namespace forage {

// The SIMD levels this CPU runs and this build has, best first (e.g. "avx3", "avx2", "sse4",
// "ssse3", "scalar"), and the one in use.
std::vector<std::string> simd_targets();
std::string simd_target();
// Runs every kernel at the named level from now on (for tests and `FORAGE_SIMD`); a UserError
// if the CPU or the build lacks it.
void use_simd_target(const std::string& name);
// Applies FORAGE_SIMD=<level> once, before a kernel's first call (each kernel's dispatch calls
// it; a bad level is a UserError).
void apply_simd_environment();

}  // namespace forage
