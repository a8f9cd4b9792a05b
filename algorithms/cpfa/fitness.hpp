#pragma once
// The fitness the tuners maximise (SPEC 3): seeds delivered, summed over a candidate's trials.
// Each (candidate, trial) is one payload of the "cpfa-trial" job kind, evaluated through an
// EvaluationBackend, so that threads or MPI ranks share the work and every backend gives the
// same numbers. The job's context is the tuning configuration's text: any process can rebuild
// the runner from it.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "algorithms/cpfa/parameters.hpp"
#include "algorithms/cpfa/tuning_config.hpp"
#include "common/evaluation.hpp"

namespace forage {

inline constexpr const char* kCpfaTrialJob = "cpfa-trial";

// Registers the "cpfa-trial" job kind (idempotent). A worker process calls it before serving.
void register_cpfa_trial_job();

// Payload: {"genes": [7 numbers], "seed": trial seed}; result: the seeds delivered, as text.
std::string encode_cpfa_trial(const CpfaGenes& genes, uint64_t trial_seed);
struct CpfaTrial {
  CpfaGenes genes;
  uint64_t seed;
};
CpfaTrial decode_cpfa_trial(std::string_view payload);

// A candidate and the environments (trial seeds) it is evaluated on.
struct Candidate {
  CpfaGenes genes;
  std::vector<uint64_t> trial_seeds;
};

class CpfaFitness {
 public:
  CpfaFitness(EvaluationBackend& backend, const TuningConfig& config);
  // The fitness of each candidate, evaluated together (all their trials in one backend call).
  std::vector<double> evaluate(std::span<const Candidate> candidates);
  long evaluations() const { return evaluations_; }

 private:
  EvaluationBackend* backend_;
  Job job_;
  long evaluations_ = 0;
};

// The environments of a candidate: `trials` trial seeds below `environment_seed`.
std::vector<uint64_t> environment_seeds(uint64_t environment_seed, int trials);

}  // namespace forage
