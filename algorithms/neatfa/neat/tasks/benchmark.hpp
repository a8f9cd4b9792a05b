#pragma once
// Repeated runs of NEAT on a task until solved, summarised as the paper reports them.
#include <cstdint>
#include <functional>
#include <span>
#include <unordered_set>

#include "algorithms/neatfa/neat/config.hpp"
#include "algorithms/neatfa/neat/speciation.hpp"
#include "algorithms/neatfa/neat/tasks/task.hpp"

namespace forage::neat::tasks {

struct RunResult {
  bool solved = false;
  // Genomes evaluated up to and including the first solver (in population order) of the
  // solving generation, as the original code counts; with a champion test, the whole solving
  // generation (its champion is known only then); the whole budget when unsolved.
  int64_t evaluations = 0;
  int generations = 0;     // evaluated
  int hidden_nodes = 0;    // of the solver
  int connections = 0;     // enabled, of the solver
  int generalisation = 0;  // of the solver (tasks with a champion test)
};

struct BenchmarkSummary {
  int runs = 0;
  int population = 0;
  double mean_evaluations = 0;    // over solved runs
  int64_t worst_evaluations = 0;  // an unsolved run counts its whole budget
  int failures = 0;
  double mean_hidden_nodes = 0;  // of the solutions
  double mean_connections = 0;
  double mean_generalisation = 0;  // of the solutions (tasks with a champion test)
  double wall_seconds = 0;
};

// Which genome of a generation a champion test judges, as the original NEAT code's double-pole
// experiment picks it: the best member of the fittest species not picked since its best
// fitness last rose, else of the fittest species (the first on ties). Testing the
// population's champion every time would judge one lineage again and again while the
// champions of other species, which may balance far longer, are never tried.
class ChampionPicker {
 public:
  // Index into the generation of the genome to test; `species` and `fitness` are the evaluated
  // generation's (every species non-empty).
  int pick(std::span<const Species> species, std::span<const double> fitness);

 private:
  std::unordered_set<uint64_t> checked_;  // ids of species picked since their best last rose
};

// One run: generations until a genome solves the task, at most max_generations. With a
// champion test, each generation tests the genome a ChampionPicker picks, unless that genome
// was tested before (a copied champion keeps its id; its verdict cannot change).
RunResult run_until_solved(const Config& c, const Task& task, int max_generations, uint64_t seed);

// `runs` runs with seeds derived from `seed`, spread over `threads` threads (one run per
// thread at a time, so results do not depend on the thread count). `on_run_done(done)` is
// called (serialised) after each run.
BenchmarkSummary run_benchmark(const Config& c, const Task& task, int runs, int max_generations,
                               uint64_t seed, int threads,
                               const std::function<void(int)>& on_run_done = {});

}  // namespace forage::neat::tasks
