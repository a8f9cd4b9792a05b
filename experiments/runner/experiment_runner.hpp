#pragma once
// Runs an experiment: trains every controller it defines (NeatFA evolutions, CPFA tuning), then
// evaluates the controllers and the baselines on shared environments, and writes tidy results.
//
// Output folder:
//   controllers/<variant>/   one trained controller each (an evolution's or tuner's folder)
//   evaluations/*.csv        one file per (evaluation, variant, distribution, swarm size)
//   trials.csv               every trial, one row each
//   summary.csv              mean, standard deviation and count per group
//   manifest.json            git commit, experiment file, scale, budget, seeds, wall time
// Every stage that finished is skipped on --resume, so an interrupted run loses at most the
// generation in progress; a finished folder is never overwritten without --force. A resumed
// run must have the inputs of the run it continues (experiment_inputs.hpp).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/evaluation.hpp"
#include "experiments/runner/experiment_spec.hpp"

namespace forage {

struct ExperimentOptions {
  std::string scale = "paper";
  std::filesystem::path out;
  bool resume = false;
  bool force = false;
};

// complete: --resume found the run already finished (with the same inputs) and did nothing.
enum class ExperimentOutcome { finished, interrupted, complete };

// The fields of one row of the tidy CSVs (they hold no quoted fields).
std::vector<std::string> split_csv_row(const std::string& line);
// A field that is a finite number, whole (as the CSVs write them); nothing otherwise.
std::optional<double> finite_number(std::string_view field);

// Registers every job kind a forage process can be asked to evaluate (the algorithms' trainers
// and the experiment trials): what an MPI worker rank must know before it serves.
void register_job_kinds();

ExperimentOutcome run_experiment(const ExperimentSpec& spec, const ExperimentOptions& options,
                                 EvaluationBackend& backend);

}  // namespace forage
