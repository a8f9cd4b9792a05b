#include "experiments/runner/trial_job.hpp"

#include <memory>

#include <nlohmann/json.hpp>

#include "algorithms/registry.hpp"

namespace forage {
using nlohmann::json;

namespace {

// nlohmann writes doubles in their shortest round-trip form, so results cross processes exactly.
std::string encode_trial_result(const TrialResult& r) {
  return json{{"seed", r.seed},
              {"deliveries", r.deliveries},
              {"percent", r.percent_collected},
              {"fitness", r.fitness},
              {"fitness_percent", r.fitness_percent}}
      .dump();
}

struct ExperimentWorld {
  WorldConfig world;

  std::string run(std::string_view payload) const {
    const json j = json::parse(payload);
    const auto algorithm =
        requested_algorithm(j.at("algorithm").get<std::string>(),
                            j.at("settings").get<std::map<std::string, std::string>>(), world);
    const BatchSetup setup{&world, j.at("robots").get<int>(), PhysicsKind::kinematic, 0};
    const TrialSpec trial{j.at("seed").get<uint64_t>(),
                          &world.distribution(j.at("distribution").get<std::string>())};
    return encode_trial_result(run_batch(*algorithm, setup, {&trial, 1}).front());
  }
};

}  // namespace

std::shared_ptr<const Algorithm> requested_algorithm(const std::string& algorithm,
                                                     const std::map<std::string, std::string>& settings,
                                                     const WorldConfig& world) {
  Settings s;
  for (const auto& [k, v] : settings) s.set(k, v);
  return make_algorithm(algorithm, s, world);
}

void register_experiment_trial_job() {
  register_job_kind(kExperimentTrialJob, [](const std::string& context) -> JobRunner {
    const json c = json::parse(context);
    const ExperimentSpec spec =
        parse_experiment(c.at("text").get<std::string>(), c.at("source").get<std::string>());
    auto w = std::make_shared<ExperimentWorld>();
    w->world = spec.world;
    w->world.duration_s = budget_of(spec, c.at("scale").get<std::string>()).duration_s;
    return [w](std::string_view payload) { return w->run(payload); };
  });
}

Job experiment_trial_job(const ExperimentSpec& spec, const std::string& scale) {
  return {kExperimentTrialJob,
          json{{"text", spec.text}, {"source", spec.source}, {"scale", scale}}.dump()};
}

std::string encode_trial_request(const TrialRequest& r) {
  return json{{"algorithm", r.algorithm},
              {"settings", r.settings},
              {"distribution", r.distribution},
              {"robots", r.robots},
              {"seed", r.seed}}
      .dump();
}

TrialResult decode_trial_result(std::string_view text) {
  const json j = json::parse(text);
  TrialResult r;
  r.seed = j.at("seed").get<uint64_t>();
  r.deliveries = j.at("deliveries").get<int>();
  r.percent_collected = j.at("percent").get<double>();
  r.fitness = j.at("fitness").get<double>();
  r.fitness_percent = j.at("fitness_percent").get<double>();
  return r;
}

}  // namespace forage
