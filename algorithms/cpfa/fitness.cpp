#include "algorithms/cpfa/fitness.hpp"

#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "algorithms/cpfa/cpfa.hpp"
#include "arena/trial.hpp"

namespace forage {

std::string encode_cpfa_trial(const CpfaGenes& genes, uint64_t trial_seed) {
  // nlohmann writes doubles in their shortest round-trip form: the worker reads the same bits.
  return nlohmann::json{{"genes", genes}, {"seed", trial_seed}}.dump();
}

CpfaTrial decode_cpfa_trial(std::string_view payload) {
  const auto j = nlohmann::json::parse(payload);
  CpfaTrial t{j.at("genes").get<CpfaGenes>(), j.at("seed").get<uint64_t>()};
  if (clamp_to_bounds(t.genes) != t.genes)
    throw std::logic_error("cpfa-trial: genes out of bounds");
  return t;
}

namespace {

// What a runner keeps from the context: the world and the evaluation settings.
struct TrialRunner {
  TuningConfig config;
  const Distribution* distribution = nullptr;

  std::string operator()(std::string_view payload) const {
    const CpfaTrial t = decode_cpfa_trial(payload);
    const auto algorithm = make_cpfa_algorithm(from_genes(t.genes), config.world);
    BatchSetup setup;
    setup.config = &config.world;
    setup.robots = config.evaluation.robots;
    setup.physics = config.evaluation.physics;
    const TrialSpec spec{t.seed, distribution};
    return fmt::format("{}", run_batch(*algorithm, setup, {&spec, 1}).front().deliveries);
  }
};

}  // namespace

void register_cpfa_trial_job() {
  register_job_kind(kCpfaTrialJob, [](const std::string& context) -> JobRunner {
    auto runner = std::make_shared<TrialRunner>();
    runner->config = parse_tuning_config(context, "tuning context");
    runner->distribution =
        &runner->config.world.distribution(runner->config.evaluation.distribution);
    return [runner](std::string_view payload) { return (*runner)(payload); };
  });
}

CpfaFitness::CpfaFitness(EvaluationBackend& backend, const TuningConfig& config)
    : backend_(&backend), job_{kCpfaTrialJob, config.text} {
  register_cpfa_trial_job();
}

std::vector<double> CpfaFitness::evaluate(std::span<const Candidate> candidates) {
  std::vector<std::string> payloads;
  for (const Candidate& c : candidates) {
    for (uint64_t seed : c.trial_seeds) payloads.push_back(encode_cpfa_trial(c.genes, seed));
  }
  const std::vector<std::string> results = backend_->run(job_, payloads);
  std::vector<double> fitness;
  std::size_t k = 0;
  for (const Candidate& c : candidates) {
    double sum = 0.0;
    for (std::size_t i = 0; i < c.trial_seeds.size(); ++i) sum += std::stod(results[k++]);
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
