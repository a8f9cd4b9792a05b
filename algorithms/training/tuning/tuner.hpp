#pragma once
// The tuners of a parameter space: the GA of SPEC 3 and NLopt's global optimisers, over the
// same fitness (fitness.hpp). Both report their progress as they go, row by row, with the state
// a resumed run continues from; a resumed run gives the rows and the set an uninterrupted one
// gives, bit for bit.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "algorithms/training/parameter_space.hpp"
#include "algorithms/training/tuning/tuning_config.hpp"
#include "common/evaluation.hpp"

namespace forage {

// One row of generations.csv: a GA generation, or a block of NLopt evaluations.
struct TuningRow {
  int generation = 0;
  double best = 0.0;  // fitness: seeds delivered summed over the trials of one evaluation
  double mean = 0.0;
  double stddev = 0.0;
  long evaluations = 0;  // so far
  double wall_seconds = 0.0;
};

// The set the tuner would answer with now, and how it was measured.
struct TunedSet {
  Genes genes;
  double fitness = 0.0;
  std::string how;  // e.g. "best of generation 12 (fresh environments)"
};

// Everything a run has done so far: what a checkpoint holds.
struct TuningProgress {
  std::vector<TuningRow> rows;
  TunedSet best;
  long evaluations = 0;
  // The tuner's own state after the last row: the GA's next population, or the points NLopt
  // has evaluated (a resumed NLopt run replays them).
  nlohmann::json state;
};

class TuningObserver {
 public:
  virtual ~TuningObserver() = default;
  // After each row; `progress` is what a resumed run continues from.
  virtual void on_row(const TuningProgress& progress) = 0;
};

struct TuningResult {
  TuningProgress progress;
  std::string stop_reason;
  bool interrupted = false;  // a stop was requested (common/interrupt.hpp); resumable
};

// Runs the tuner that config.kind names, from the start or from `resume` (a checkpoint of the
// same configuration). `config` must come from parse_tuning_config (its text is the evaluation
// jobs' context).
TuningResult run_tuner(const ParameterSpace& space, const TuningConfig& config,
                       EvaluationBackend& backend, TuningObserver* observer = nullptr,
                       const TuningProgress* resume = nullptr);

TuningResult run_ga(const ParameterSpace& space, const TuningConfig& config,
                    EvaluationBackend& backend, TuningObserver* observer,
                    const TuningProgress* resume);
TuningResult run_nlopt(const ParameterSpace& space, const TuningConfig& config,
                       EvaluationBackend& backend, TuningObserver* observer,
                       const TuningProgress* resume);

}  // namespace forage
