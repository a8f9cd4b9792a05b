#pragma once
// XOR (Stanley & Miikkulainen 2002, section 4.1): two inputs and a bias node, one output.
// Fitness (4 - sum of |output - target|)^2; solved when every output lies on the right side
// of 0.5 (target 1: output >= 0.5; target 0: output < 0.5), the original code's criterion.
#include "algorithms/neatfa/neat/config.hpp"
#include "algorithms/neatfa/neat/tasks/task.hpp"

namespace forage::neat::tasks {

// The paper's settings for XOR, with weight perturbations of +-6 instead of +-2.5: the paper
// does not state the size, and on XOR (steep sigmoid, saturating weights) the larger jumps
// are what reach its figures (docs/neat.md has the measurements; the double pole wants 2.5).
Config xor_config();
// The four patterns run as four lanes of one feed-forward step.
Outcome evaluate_xor(const Genome& g, const Config& c);
// evaluate_xor as a benchmark task.
Task xor_task(const Config& c);

}  // namespace forage::neat::tasks
