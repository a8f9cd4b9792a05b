#pragma once
// The SIMD levels every Highway file of the project compiles, included before hwy/highway.h in
// each (the kernels and common/simd.cpp, whose list of levels must be the kernels' own):
// plain C++ ("scalar") too, for the tests' comparison; and AVX-512 with the Ice Lake / Zen 4
// extensions as a level of its own (Highway 1.0 also needs it to build with -march=native on
// such a CPU).
#define HWY_COMPILE_ALL_ATTAINABLE
#define HWY_WANT_AVX3_DL
