#pragma once
// The fitness a parameter tuner maximises (SPEC 3): seeds delivered, summed over a candidate's
// trials. Each (candidate, trial) is one payload of the trials job (trials_job.hpp), evaluated
// through an EvaluationBackend, so that threads or MPI ranks share the work and every backend
// gives the same numbers. The job's context is the tuning configuration's text.
#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/training/parameter_space.hpp"
#include "algorithms/training/tuning/tuning_config.hpp"
#include "common/evaluation.hpp"

namespace forage {

// A candidate and the environments (trial seeds) it is evaluated on.
struct Candidate {
  Genes genes;
  std::vector<uint64_t> trial_seeds;
};

class ParameterFitness {
 public:
  ParameterFitness(EvaluationBackend& backend, const ParameterSpace& space,
                   const TuningConfig& config);
  // The fitness of each candidate, evaluated together (all their trials in one backend call).
  std::vector<double> evaluate(std::span<const Candidate> candidates);
  long evaluations() const { return evaluations_; }
  // A resumed run continues the count of the run it resumes.
  void set_evaluations(long n) { evaluations_ = n; }

 private:
  EvaluationBackend* backend_;
  const ParameterSpace* space_;
  const TuningConfig* config_;
  Job job_;
  long evaluations_ = 0;
};

// The environments of a candidate: `trials` trial seeds below `environment_seed`.
std::vector<uint64_t> environment_seeds(uint64_t environment_seed, int trials);

}  // namespace forage
