#pragma once
// Fitness evaluation. An Evaluator receives a whole generation at once so that it can batch,
// thread or distribute the work (a later MPI backend sends genomes as JSON). It sees only
// genomes and seeds, never the population, and must make fitness[i] a function of
// (genomes[i], seeds[i]) alone: then results cannot depend on thread count or order.
#include <cstdint>
#include <functional>
#include <span>

#include "algorithms/neatfa/neat/genome.hpp"

namespace forage::neat {

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Writes fitness[i] (finite; higher is better) for every genome. All spans have one entry
  // per genome; seeds[i] is genome i's own random stream.
  virtual void evaluate(std::span<const Genome> genomes, std::span<const uint64_t> seeds,
                        std::span<double> fitness) = 0;
};

// Evaluates genomes one by one with a per-genome function on `threads` threads.
class ParallelEvaluator final : public Evaluator {
 public:
  using Function = std::function<double(const Genome&, uint64_t seed)>;
  ParallelEvaluator(Function fn, int threads) : fn_(std::move(fn)), threads_(threads) {}
  void evaluate(std::span<const Genome> genomes, std::span<const uint64_t> seeds,
                std::span<double> fitness) override;

 private:
  Function fn_;
  int threads_;
};

}  // namespace forage::neat
