#pragma once
// Random recurrent genomes of a given size, for benchmarks: the paper's general controller has
// 50 nodes and 251 connections, and `forage bench --algorithm neatfa` measures a network of
// that size without needing an evolved one.
#include <cstdint>

#include "algorithms/neatfa/neat/genome.hpp"

namespace forage {

// `nodes` counts inputs and outputs; connections join distinct (from, to) pairs, targets never
// inputs, recurrent links and self-loops included. UserError if the sizes are impossible.
neat::Genome synthetic_genome(int inputs, int outputs, int nodes, int connections, uint64_t seed);

}  // namespace forage
