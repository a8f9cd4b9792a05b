#include "algorithms/neatfa/neat/evaluator.hpp"

#include "common/parallel.hpp"

namespace forage::neat {

void ParallelEvaluator::evaluate(std::span<const Genome> genomes, std::span<const uint64_t> seeds,
                                 std::span<double> fitness) {
  parallel_for(genomes.size(), threads_,
               [&](std::size_t i) { fitness[i] = fn_(genomes[i], seeds[i]); });
}

}  // namespace forage::neat
