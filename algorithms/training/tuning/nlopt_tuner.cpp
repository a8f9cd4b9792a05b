// NLopt's global optimisers as tuners. NLopt assumes a deterministic objective, so every
// candidate is evaluated on the same fixed environments (common random numbers): the trial
// seeds, hence the layouts, the start poses and the robots' random streams, are one set for the
// whole run. NLopt's own random generator is seeded on this (the optimising) thread.
//
// NLopt keeps its state to itself, so a resumed run replays: the checkpoint holds every point
// evaluated so far with its fitness, and the optimiser, seeded the same, asks for the same
// points again, answered from the checkpoint without a trial until it is past them.
#include <chrono>
#include <exception>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "algorithms/training/tuning/fitness.hpp"
#include "algorithms/training/tuning/tuner.hpp"
#include "algorithms/training/tuning/tuning_row.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "common/rng.hpp"

namespace forage {
namespace {

struct Objective {
  Objective(const ParameterSpace& s, const TuningConfig& c, EvaluationBackend& backend,
            TuningObserver* o)
      : space(&s),
        config(&c),
        fitness(backend, s, c),
        environments(
            environment_seeds(derive_seed(c.seed, {kTagEnvironment}), c.evaluation.trials)),
        observer(o) {}

  const ParameterSpace* space;
  const TuningConfig* config;
  ParameterFitness fitness;
  std::vector<uint64_t> environments;
  TuningObserver* observer;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double wall_before = 0.0;
  TuningResult result;
  std::vector<Genes> points;             // every point evaluated, in order
  std::vector<double> values;            // and its fitness
  std::vector<TuningRow> replayed_rows;  // a resumed run's rows, reported already
  std::vector<Genes> replayed_points;    // and the points it evaluated, with their fitness
  std::vector<double> replayed_values;
  std::size_t replay = 0;     // points answered from the checkpoint
  std::vector<double> block;  // fitness values since the last row
  std::exception_ptr error;

  long evaluations() const { return static_cast<long>(points.size()); }

  void flush_row() {
    if (block.empty()) return;
    TuningProgress& p = result.progress;
    const std::size_t r = p.rows.size();
    const double wall =
        wall_before +
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    p.rows.push_back(r < replayed_rows.size()
                         ? replayed_rows[r]
                         : summarize_row(static_cast<int>(r), block, evaluations(), wall));
    block.clear();
    p.evaluations = evaluations();
    p.state = {{"points", points}, {"fitness", values}};
    if (r >= replayed_rows.size() && observer) observer->on_row(p);
  }

  double evaluate(const Genes& genes) {
    double f = 0.0;
    if (replay < replayed_values.size()) {
      if (genes != replayed_points[replay]) {
        fail(
            "tuning checkpoint: NLopt asked for other points than the run it resumes (another "
            "NLopt version?); start the run again");
      }
      f = replayed_values[replay++];
    } else {
      const Candidate candidate{genes, environments};
      f = fitness.evaluate({&candidate, 1}).front();
    }
    points.push_back(genes);
    values.push_back(f);
    TunedSet& best = result.progress.best;
    if (evaluations() == 1 || f > best.fitness) {
      best = {genes, f,
              fmt::format("best of {} so far, on the {} common trials", config->nlopt.algorithm,
                          environments.size())};
    }
    block.push_back(f);
    if (static_cast<int>(block.size()) == config->nlopt.evaluations_per_row) {
      flush_row();
      // Stopped at a row: the checkpoint just written holds every point so far.
      if (stop_requested() && evaluations() < config->nlopt.evaluations) {
        result.interrupted = true;
        throw nlopt::forced_stop();
      }
    }
    return f;
  }
};

double objective(unsigned n, const double* x, double* /*gradient*/, void* data) {
  auto& o = *static_cast<Objective*>(data);
  // Some algorithms (CRS2) finish a step past maxeval, or past a forced stop: the budget and a
  // stop are hard limits here.
  if (o.evaluations() >= o.config->nlopt.evaluations || o.result.interrupted) {
    throw nlopt::forced_stop();
  }
  try {
    return o.evaluate(clamp_to_bounds(*o.space, Genes(x, x + n)));
  } catch (const nlopt::forced_stop&) {
    throw;
  } catch (...) {
    // NLopt would replace the exception by a generic failure: keep it, stop, rethrow it below.
    o.error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

}  // namespace

TuningResult run_nlopt(const ParameterSpace& space, const TuningConfig& config,
                       EvaluationBackend& backend, TuningObserver* observer,
                       const TuningProgress* resume) {
  const NloptSettings& s = config.nlopt;
  Objective o(space, config, backend, observer);
  if (resume) {
    o.replayed_rows = resume->rows;
    try {
      o.replayed_points = resume->state.at("points").get<std::vector<Genes>>();
      o.replayed_values = resume->state.at("fitness").get<std::vector<double>>();
    } catch (const nlohmann::json::exception&) {
      fail("tuning checkpoint: its state is not NLopt's (points, fitness)");
    }
    o.wall_before = resume->rows.empty() ? 0.0 : resume->rows.back().wall_seconds;
    if (o.replayed_points.size() != o.replayed_values.size() ||
        static_cast<long>(o.replayed_points.size()) != resume->evaluations) {
      fail("tuning checkpoint: its NLopt state does not match its {} evaluations",
           resume->evaluations);
    }
  }

  const std::size_t n = space.parameters.size();
  nlopt::opt opt(static_cast<nlopt::algorithm>(nlopt_algorithm_from_string(s.algorithm.c_str())),
                 static_cast<unsigned>(n));
  std::vector<double> lo, hi;
  for (const ParameterInfo& p : space.parameters) {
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
  std::vector<double> x = draw_initial_genes(space, start_rng);
  double best = 0.0;
  TuningResult& result = o.result;
  try {
    opt.optimize(x, best);
    result.stop_reason =
        nlopt_result_to_string(static_cast<nlopt_result>(opt.last_optimize_result()));
  } catch (const nlopt::forced_stop&) {
    if (o.error) std::rethrow_exception(o.error);
    if (result.interrupted) return std::move(result);
    result.stop_reason = "MAXEVAL_REACHED (stopped at the budget)";
  } catch (const nlopt::roundoff_limited&) {
    result.stop_reason = "ROUNDOFF_LIMITED";
  }
  o.flush_row();
  result.progress.evaluations = o.evaluations();
  return std::move(result);
}

}  // namespace forage
