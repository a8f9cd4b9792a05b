#include "algorithms/training/tuning/fitness.hpp"

#include "algorithms/training/trials_job.hpp"
#include "arena/trial.hpp"

namespace forage {

ParameterFitness::ParameterFitness(EvaluationBackend& backend, const ParameterSpace& space,
                                   const TuningConfig& config)
    : backend_(&backend), space_(&space), config_(&config), job_(trials_job(config.text)) {}

std::vector<double> ParameterFitness::evaluate(std::span<const Candidate> candidates) {
  const EvaluationSettings& e = config_->evaluation;
  std::vector<std::string> payloads;
  for (const Candidate& c : candidates) {
    TrialsRequest request{
        space_->algorithm, genes_to_settings(*space_, c.genes), e.robots, e.physics, {}, {}};
    // One trial a payload: the threads (and ranks) share a candidate's trials.
    for (uint64_t seed : c.trial_seeds) {
      request.trials = {{seed, e.distribution}};
      payloads.push_back(encode_trials_request(request));
    }
  }
  const std::vector<std::string> results = backend_->run(job_, payloads);
  std::vector<double> fitness;
  std::size_t k = 0;
  for (const Candidate& c : candidates) {
    double sum = 0.0;
    for (std::size_t i = 0; i < c.trial_seeds.size(); ++i) {
      sum += total_deliveries(decode_trials_results(results[k++]));
    }
    fitness.push_back(sum);
  }
  evaluations_ += static_cast<long>(candidates.size());
  return fitness;
}

std::vector<uint64_t> environment_seeds(uint64_t environment_seed, int trials) {
  std::vector<uint64_t> seeds;
  for (int k = 0; k < trials; ++k) seeds.push_back(trial_seed(environment_seed, k));
  return seeds;
}

}  // namespace forage
