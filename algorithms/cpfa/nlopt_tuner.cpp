// NLopt's global optimisers as tuners. NLopt assumes a deterministic objective, so every
// candidate is evaluated on the same fixed environments (common random numbers): the trial
// seeds, hence the layouts, the start poses and the robots' random streams, are one set for the
// whole run. NLopt's own random generator is seeded on this (the optimising) thread.
#include <exception>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "algorithms/cpfa/fitness.hpp"
#include "algorithms/cpfa/tuner.hpp"
#include "algorithms/cpfa/tuning_row.hpp"
#include "common/rng.hpp"

namespace forage {
namespace {

struct Objective {
  const TuningConfig* config;
  CpfaFitness fitness;
  std::vector<uint64_t> environments;
  TuningObserver* observer;
  std::chrono::steady_clock::time_point start;
  TuningResult result;
  std::vector<double> block;  // fitness values since the last row
  std::exception_ptr error;

  void flush_row() {
    if (block.empty()) return;
    result.rows.push_back(
        summarize_row(static_cast<int>(result.rows.size()), block, fitness.evaluations(), start));
    block.clear();
    if (observer) observer->on_row(result.rows.back(), result.best);
  }

  double evaluate(const CpfaGenes& genes) {
    const Candidate candidate{genes, environments};
    const double f = fitness.evaluate({&candidate, 1}).front();
    if (fitness.evaluations() == 1 || f > result.best.fitness) {
      result.best = {genes, f,
                     fmt::format("best of {} so far, on the {} common trials",
                                 config->nlopt.algorithm, environments.size())};
    }
    block.push_back(f);
    if (static_cast<int>(block.size()) == config->nlopt.evaluations_per_row) flush_row();
    return f;
  }
};

double objective(unsigned n, const double* x, double* /*gradient*/, void* data) {
  auto& o = *static_cast<Objective*>(data);
  CpfaGenes genes;
  std::copy(x, x + n, genes.begin());
  try {
    return o.evaluate(clamp_to_bounds(genes));
  } catch (...) {
    // NLopt would replace the exception by a generic failure: keep it, stop, rethrow it below.
    o.error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

}  // namespace

TuningResult run_cpfa_nlopt(const TuningConfig& config, EvaluationBackend& backend,
                            TuningObserver* observer) {
  const NloptSettings& s = config.nlopt;
  Objective o{
      &config,
      CpfaFitness(backend, config),
      environment_seeds(derive_seed(config.seed, {kTagEnvironment}), config.evaluation.trials),
      observer,
      std::chrono::steady_clock::now(),
      {},
      {},
      nullptr};

  nlopt::opt opt(static_cast<nlopt::algorithm>(nlopt_algorithm_from_string(s.algorithm.c_str())),
                 kCpfaParamCount);
  std::vector<double> lo, hi;
  for (const CpfaParamInfo& p : cpfa_param_table()) {
    lo.push_back(p.lo);
    hi.push_back(p.hi);
  }
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_max_objective(objective, &o);
  opt.set_maxeval(s.evaluations);
  if (s.population > 0) opt.set_population(s.population);
  nlopt::srand(derive_seed(config.seed, {kTagEvolution}));

  // The start point: the GA's first initial individual, so both tuners start from one draw.
  Rng start_rng(derive_seed(config.seed, {kTagGenome, 0}));
  const CpfaGenes x0 = draw_initial_genes(start_rng);
  std::vector<double> x(x0.begin(), x0.end());
  double best = 0.0;
  try {
    opt.optimize(x, best);
    o.result.stop_reason =
        nlopt_result_to_string(static_cast<nlopt_result>(opt.last_optimize_result()));
  } catch (const nlopt::forced_stop&) {
    if (o.error) std::rethrow_exception(o.error);
    throw;
  } catch (const nlopt::roundoff_limited&) {
    o.result.stop_reason = "ROUNDOFF_LIMITED";
  }
  o.flush_row();
  o.result.evaluations = o.fitness.evaluations();
  return std::move(o.result);
}

}  // namespace forage
