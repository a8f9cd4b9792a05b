#pragma once
// An experiment's evaluation trials as jobs of the evaluation backend, one payload per trial,
// so that its threads or MPI ranks share them. The context is the experiment itself (its text
// and scale), from which every process rebuilds the same world; a payload names the algorithm,
// its settings, the distribution, the swarm size and the trial seed.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "arena/controller.hpp"
#include "arena/trial.hpp"
#include "common/evaluation.hpp"
#include "experiments/runner/experiment_spec.hpp"

namespace forage {

inline constexpr const char* kExperimentTrialJob = "experiment-trial";

struct TrialRequest {
  std::string algorithm;
  std::map<std::string, std::string> settings;  // files named by absolute path
  std::string distribution;
  int robots = 0;
  uint64_t seed = 0;
};

// The algorithm a request names, built from its settings (a bad one is a UserError).
std::shared_ptr<const Algorithm> requested_algorithm(const std::string& algorithm,
                                                     const std::map<std::string, std::string>& settings,
                                                     const WorldConfig& world);

void register_experiment_trial_job();
Job experiment_trial_job(const ExperimentSpec& spec, const std::string& scale);
std::string encode_trial_request(const TrialRequest& request);
// The fields of a TrialResult that evaluations report, exactly as the evaluating process had them.
TrialResult decode_trial_result(std::string_view text);

}  // namespace forage
