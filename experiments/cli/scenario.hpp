#pragma once
// The options that say what to simulate (algorithm, world, swarm, seed), shared by `run`,
// `bench` and the other commands that run trials, and their validation.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "arena/config.hpp"
#include "arena/controller.hpp"
#include "arena/trial.hpp"
#include "common/limits.hpp"

namespace forage::cli {

struct ScenarioOptions {
  std::string algorithm = "random";
  std::string distribution = "semi-clustered";
  int robots = 6;
  std::string seed = "1";
  std::optional<double> duration_s;  // default: the world's
  std::string physics = "kinematic";
  std::string config_file;  // empty: none (an empty value given is refused)
  std::string params_file;
  std::string genome_file;
  std::vector<std::string> settings;  // key=value

  void add_to(CLI::App& command);
};

struct Scenario {
  WorldConfig world;
  std::shared_ptr<const Algorithm> algorithm;
  const Distribution* distribution = nullptr;
  BatchSetup setup;
  uint64_t seed = 0;
  std::string physics_name;
};

// Loads the world config and builds the algorithm; bad values are UserErrors naming the flag.
// The returned Scenario must not be moved (setup and distribution point into `world`).
std::unique_ptr<Scenario> resolve_scenario(const ScenarioOptions& options);

uint64_t parse_seed(const std::string& text, const std::string& flag);

}  // namespace forage::cli
