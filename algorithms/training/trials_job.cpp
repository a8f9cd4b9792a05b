#include "algorithms/training/trials_job.hpp"

#include <memory>
#include <mutex>

#include <nlohmann/json.hpp>

#include "arena/io/world_config.hpp"
#include "common/toml_reader.hpp"

namespace forage {
using nlohmann::json;

namespace {

// nlohmann writes doubles in their shortest round-trip form, so results cross processes exactly.
json result_json(const TrialResult& r) {
  return {{"seed", r.seed},
          {"robots", r.robots},
          {"pickups", r.pickups},
          {"deliveries", r.deliveries},
          {"fitness", r.fitness},
          {"percent", r.percent_collected},
          {"fitness_percent", r.fitness_percent}};
}

struct TrialsRunner {
  WorldConfig world;
  AlgorithmMaker make = nullptr;

  std::string run(std::string_view payload) const {
    const json j = json::parse(payload);
    WorldConfig conditions = world;
    if (j.contains("world")) {
      TomlReader root = TomlReader::from_string(j["world"].get<std::string>(), "trials payload");
      TomlReader w = root.table("world");
      read_world_config(w, conditions);
      root.finish();
    }
    const auto algorithm =
        make(j.at("algorithm").get<std::string>(),
             j.at("settings").get<std::map<std::string, std::string>>(), conditions);
    const BatchSetup setup{&conditions, j.at("robots").get<int>(),
                           parse_physics(j.at("physics").get<std::string>()), 0};
    std::vector<TrialSpec> trials;
    for (const json& t : j.at("trials")) {
      trials.push_back(
          {t.at(0).get<uint64_t>(), &conditions.distribution(t.at(1).get<std::string>())});
    }
    json out = json::array();
    for (const TrialResult& r : run_batch(*algorithm, setup, trials)) out.push_back(result_json(r));
    return out.dump();
  }
};

}  // namespace

Job trials_job(const std::string& toml_document, std::optional<double> duration_s) {
  json context{{"toml", toml_document}};
  if (duration_s) context["duration_s"] = *duration_s;
  return {kTrialsJob, context.dump()};
}

std::string encode_trials_request(const TrialsRequest& r) {
  json trials = json::array();
  for (const auto& t : r.trials) trials.push_back({t.seed, t.distribution});
  json j{{"algorithm", r.algorithm},
         {"settings", r.settings},
         {"robots", r.robots},
         {"physics", physics_name(r.physics)},
         {"trials", trials}};
  if (!r.world.empty()) j["world"] = r.world;
  return j.dump();
}

std::vector<TrialResult> decode_trials_results(std::string_view text) {
  std::vector<TrialResult> results;
  for (const json& j : json::parse(text)) {
    TrialResult r;
    r.seed = j.at("seed").get<uint64_t>();
    r.robots = j.at("robots").get<int>();
    r.pickups = j.at("pickups").get<int>();
    r.deliveries = j.at("deliveries").get<int>();
    r.fitness = j.at("fitness").get<double>();
    r.percent_collected = j.at("percent").get<double>();
    r.fitness_percent = j.at("fitness_percent").get<double>();
    results.push_back(r);
  }
  return results;
}

void register_trials_job(AlgorithmMaker make) {
  static std::once_flag once;
  std::call_once(once, [make] {
    register_job_kind(kTrialsJob, [make](const std::string& context) -> JobRunner {
      const json c = json::parse(context);
      auto runner = std::make_shared<TrialsRunner>();
      runner->make = make;
      TomlReader root =
          TomlReader::from_string(c.at("toml").get<std::string>(), "evaluation context");
      TomlReader w = root.table("world");
      read_world_config(w, runner->world);
      if (c.contains("duration_s")) runner->world.duration_s = c["duration_s"].get<double>();
      return [runner](std::string_view payload) { return runner->run(payload); };
    });
  });
}

double total_fitness(const std::vector<TrialResult>& results) {
  double sum = 0.0;
  for (const TrialResult& r : results) sum += r.fitness;
  return sum;
}

double total_deliveries(const std::vector<TrialResult>& results) {
  double sum = 0.0;
  for (const TrialResult& r : results) sum += r.deliveries;
  return sum;
}

}  // namespace forage
