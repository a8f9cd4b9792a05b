#pragma once
// The network's hot loop, compiled for every x86 SIMD level (Google Highway; common/simd.hpp)
// and dispatched at run time to the best one the CPU has. Every level gives the same bits: each
// lane does the same IEEE operations in the same order (no fused multiply-add, a sum per lane in
// connection order, the activation's exp from +, -, x, / and a round-to-nearest), so a vector
// is only several lanes side by side.
#include "algorithms/neatfa/neat/activation.hpp"

namespace forage::neat {

// One step of the computed nodes over `stride` lanes (a multiple of 16). values: stride x
// columns, column-major; out: the values' array (feed-forward) or the recurrent step's new
// values (stride x computed nodes).
struct NetworkKernelArgs {
  const int* begin;   // computed node k's connections: [begin[k], begin[k + 1])
  const int* source;  // their source columns
  const float* weight;
  const int* column;  // computed node k's column
  int computed;
  int stride;
  bool recurrent;
  Activation activation;
  const float* values;
  float* out;
};
void run_network_kernel(const NetworkKernelArgs& args);

// The activation function over n floats in place, as the kernel computes it (for tests).
void activate_floats(Activation a, float* x, int n);

}  // namespace forage::neat
