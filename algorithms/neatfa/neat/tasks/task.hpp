#pragma once
// A benchmark task scores one genome: its fitness and whether it solves the task.
#include <cstdint>
#include <functional>

#include "algorithms/neatfa/neat/genome.hpp"

namespace forage::neat::tasks {

struct Outcome {
  double fitness;
  bool solved;
};

using TaskFunction = std::function<Outcome(const Genome&, uint64_t seed)>;

}  // namespace forage::neat::tasks
