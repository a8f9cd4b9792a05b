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

// `genome` grown to `nodes` nodes (inputs and outputs counted) and `connections` enabled
// connections without changing what it computes: a random network's robots behave like no
// evolved forager (they jam against a wall), so a benchmark of the paper's network size with an
// evolved robot's behaviour needs this. New hidden nodes each feed an output; every new
// connection into a node the genome had weighs 0 (a sum plus 0 x a bounded value is the same
// sum), those into new nodes carry random weights. A step then costs what any network of that
// size costs. UserError if the genome is already larger or the sizes are impossible.
neat::Genome grow_genome(const neat::Genome& genome, int nodes, int connections, uint64_t seed);

}  // namespace forage
