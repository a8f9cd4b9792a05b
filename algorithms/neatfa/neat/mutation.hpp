#pragma once
// Mutations of a genome, and the initial genomes. Structural mutations take their innovation
// numbers and node ids from the generation's InnovationTracker.
#include "algorithms/neatfa/neat/config.hpp"
#include "algorithms/neatfa/neat/genome.hpp"
#include "algorithms/neatfa/neat/innovation.hpp"
#include "common/rng.hpp"

namespace forage::neat {

// Number of input, bias and output nodes (ids 0..n-1).
int fixed_node_count(const Config& c);
// The tracker at the start of a run: node ids after the fixed nodes and, for the
// random-hidden start, after the initial hidden nodes' reserved ids.
InnovationTracker initial_tracker(const Config& c);
// One initial genome (id 0; the caller numbers it). The same structure gets the same
// innovation numbers in every initial genome.
Genome initial_genome(const Config& c, Rng& rng, InnovationTracker& tracker);

// The paper's scheme: add-node with its probability, else add-link, else weight mutation
// (and enable toggling).
void mutate(Genome& g, const Config& c, Rng& rng, InnovationTracker& tracker);

// Each weight perturbed by U(-power, power) or, with weight_replace_prob, replaced by one;
// then clamped to +-weight_limit.
void mutate_weights(Genome& g, const Config& c, Rng& rng);
// Splits a random enabled connection a -> b (never one from the bias node, as in the original
// NEAT code: the new node would see a constant; this matters on XOR) into a -> new (weight 1) and
// new -> b (the old weight); the old one is disabled. In genomes of fewer than 15 connection
// genes the older connections are preferred (as the original code: the k-th oldest candidate
// with probability 0.7 x 0.3^k), in larger ones the pick is uniform. False if there is no
// candidate, or if this genome already holds the node this generation's tracker gives for the
// split.
bool mutate_add_node(Genome& g, Rng& rng, InnovationTracker& tracker);
// Adds a connection between a random pair not yet connected, with a weight in
// (-weight_init_range, weight_init_range). Without allow_recurrent, a pair that would close a
// cycle (over all connections, enabled or not) is rejected; without allow_self_loops, from ==
// to is. False when add_link_attempts random pairs all failed.
bool mutate_add_link(Genome& g, const Config& c, Rng& rng, InnovationTracker& tracker);
// Flips the enabled bit of a random connection.
void mutate_toggle_enable(Genome& g, Rng& rng);

// Inserts keeping connections sorted by innovation.
void insert_connection(Genome& g, const ConnectionGene& c);

}  // namespace forage::neat
