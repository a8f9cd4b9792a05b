#include "algorithms/neatfa/neat/tasks/benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <mutex>
#include <unordered_set>
#include <vector>

#include "algorithms/neatfa/neat/evolution.hpp"
#include "common/parallel.hpp"

namespace forage::neat::tasks {
namespace {

// Evaluates in population order on the calling thread, remembering which genomes solved.
class SolvingEvaluator final : public Evaluator {
 public:
  explicit SolvingEvaluator(const TaskFunction& task) : task_(task) {}
  void evaluate(std::span<const Genome> genomes, std::span<const uint64_t> seeds,
                std::span<double> fitness) override {
    first_solver_ = -1;
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      const Outcome o = task_(genomes[i], seeds[i]);
      fitness[i] = o.fitness;
      if (o.solved && first_solver_ < 0) first_solver_ = static_cast<int>(i);
    }
  }
  int first_solver() const { return first_solver_; }

 private:
  const TaskFunction& task_;
  int first_solver_ = -1;
};

}  // namespace

int ChampionPicker::pick(std::span<const Species> species, std::span<const double> fitness) {
  struct Choice {
    uint64_t species = 0;
    int member = -1;
    double fitness = -std::numeric_limits<double>::infinity();
  };
  std::unordered_set<uint64_t> still_checked;
  Choice best, best_unchecked;
  for (const Species& sp : species) {
    const int m = *std::max_element(sp.members.begin(), sp.members.end(),
                                    [&](int a, int b) { return fitness[a] < fitness[b]; });
    const Choice here{sp.id, m, fitness[m]};
    // A species whose best fitness rose in this generation is unchecked again.
    const bool checked = sp.stagnant_generations > 0 && checked_.contains(sp.id);
    if (checked) still_checked.insert(sp.id);
    if (here.fitness > best.fitness) best = here;
    if (!checked && here.fitness > best_unchecked.fitness) best_unchecked = here;
  }
  const Choice& chosen = best_unchecked.member >= 0 ? best_unchecked : best;
  still_checked.insert(chosen.species);
  checked_ = std::move(still_checked);
  return chosen.member;
}

RunResult run_until_solved(const Config& c, const Task& task, int max_generations, uint64_t seed) {
  Evolution evo(c, seed);
  SolvingEvaluator evaluator(task.evaluate);
  RunResult r;
  auto solved_by = [&r](const Genome& winner) {
    r.solved = true;
    r.hidden_nodes = winner.count(NodeType::kHidden);
    r.connections = winner.enabled_connections();
  };
  ChampionPicker picker;
  std::unordered_set<uint64_t> tested;  // genome ids: a genome's verdict never changes
  for (int g = 0; g < max_generations && !r.solved; ++g) {
    const GenerationStats& st = evo.advance(evaluator);
    r.generations = g + 1;
    r.evaluations = st.evaluations;
    if (task.champion_test) {
      const Genome& candidate = evo.genomes()[picker.pick(evo.species(), evo.fitness())];
      if (!tested.insert(candidate.id).second) continue;
      const ChampionVerdict v = task.champion_test(candidate);
      if (v.solved) {
        solved_by(candidate);
        r.generalisation = v.generalisation;
      }
    } else if (const int solver = evaluator.first_solver(); solver >= 0) {
      solved_by(evo.genomes()[solver]);
      r.evaluations = st.evaluations - static_cast<int64_t>(evo.genomes().size()) + solver + 1;
    }
  }
  return r;
}

BenchmarkSummary run_benchmark(const Config& c, const Task& task, int runs, int max_generations,
                               uint64_t seed, int threads,
                               const std::function<void(int)>& on_run_done) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<RunResult> results(runs);
  std::mutex mutex;
  int done = 0;
  parallel_for(runs, threads, [&](std::size_t i) {
    results[i] = run_until_solved(c, task, max_generations, derive_seed(seed, {kTagTrial, i}));
    std::lock_guard lock(mutex);
    ++done;
    if (on_run_done) on_run_done(done);
  });
  BenchmarkSummary s;
  s.runs = runs;
  s.population = c.population_size;
  int solved = 0;
  for (const RunResult& r : results) {
    s.worst_evaluations = std::max(s.worst_evaluations, r.evaluations);
    if (!r.solved) {
      ++s.failures;
      continue;
    }
    ++solved;
    s.mean_evaluations += static_cast<double>(r.evaluations);
    s.mean_hidden_nodes += r.hidden_nodes;
    s.mean_connections += r.connections;
    s.mean_generalisation += r.generalisation;
  }
  if (solved > 0) {
    s.mean_evaluations /= solved;
    s.mean_hidden_nodes /= solved;
    s.mean_connections /= solved;
    s.mean_generalisation /= solved;
  }
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace forage::neat::tasks
