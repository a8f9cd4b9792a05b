#pragma once
// The tuners of the seven CPFA parameters: the GA of SPEC 3 and NLopt's global optimisers, over
// the same fitness (fitness.hpp). Both report rows as they go, and return the best set found.
#include <string>
#include <vector>

#include "algorithms/cpfa/parameters.hpp"
#include "algorithms/cpfa/tuning_config.hpp"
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
  CpfaGenes genes{};
  double fitness = 0.0;
  std::string how;  // e.g. "best of generation 12 (fresh environments)"
};

class TuningObserver {
 public:
  virtual ~TuningObserver() = default;
  virtual void on_row(const TuningRow& row, const TunedSet& best) = 0;
};

struct TuningResult {
  TunedSet best;
  std::vector<TuningRow> rows;
  long evaluations = 0;
  std::string stop_reason;
};

// Runs the tuner that config.kind names. `config` must come from parse_tuning_config (its text
// is the evaluation jobs' context).
TuningResult run_cpfa_tuner(const TuningConfig& config, EvaluationBackend& backend,
                            TuningObserver* observer = nullptr);

TuningResult run_cpfa_ga(const TuningConfig& config, EvaluationBackend& backend,
                         TuningObserver* observer);
TuningResult run_cpfa_nlopt(const TuningConfig& config, EvaluationBackend& backend,
                            TuningObserver* observer);

}  // namespace forage
