#pragma once
// An experiment definition (experiments/*.toml): which controllers are trained and how, which
// evaluations compare them, and the named budgets ("scales") it can run at.
//
//   [experiment]  name, description, seed
//   [scales.NAME] eval_trials, duration_s, and each trainer's budget keys as
//                 <algorithm>_<key> (neatfa_population, cpfa_trials, ...)   (any subset)
//   [[controller]] name, algorithm, train = "evolve" | "none" | "file", distributions,
//                 per_distribution, robots, environments ("fresh" | "fixed" | "common"),
//                 file, settings, and the trainer's own table (NeatFA: neat = { ... })
//   [[evaluation]] label, controllers, distributions, robots, at_training_size,
//                 from_experiment, settings, world (world settings for its trials alone)
//   [world]       any world setting (arena/config.hpp)
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "algorithms/training/trainer.hpp"
#include "arena/config.hpp"

namespace forage {

struct Budget {
  // Per trainable algorithm, its trainer's budget keys (training/trainer.hpp), defaults filled.
  std::map<std::string, BudgetValues> training;
  int eval_trials = 10;
  double duration_s = 1800;
};

struct ControllerSpec {
  std::string name;
  std::string algorithm;                   // a registered algorithm
  std::string train = "none";              // evolve: by the algorithm's trainer; file: committed
  std::vector<std::string> distributions;  // trained on
  bool per_distribution = true;  // one controller per distribution, or one for all of them
  std::vector<int> robots;       // one controller per swarm size trained at
  std::string environments = "fresh";
  std::string file;  // train = "file": the genome or parameter file
  std::map<std::string, std::string> settings;
  toml::table trainer_settings;  // its trainer's own table (NeatFA: neat = { ... })
};

struct EvaluationSpec {
  std::string label = "main";
  std::vector<std::string> controllers;
  std::vector<std::string> distributions;
  std::vector<int> robots;
  bool at_training_size = false;  // trained controllers only at the size they were trained at
  std::string from_experiment;    // controllers trained by another experiment (its output
                                  // folder is a sibling of this one's)
  std::map<std::string, std::string> settings;
  // [evaluation.world]: world keys over the experiment's [world] for these trials alone (an
  // error model's level, a larger arena), as a TOML document; empty: none. `conditions` is the
  // experiment's world with them.
  std::string world;
  WorldConfig conditions;
};

struct ExperimentSpec {
  std::string name;
  std::string description;
  uint64_t seed = 1;
  std::map<std::string, Budget> scales;
  std::vector<ControllerSpec> controllers;
  std::vector<EvaluationSpec> evaluations;
  WorldConfig world;
  std::string text;    // the file as written (recorded in the manifest)
  std::string source;  // its path
};

ExperimentSpec load_experiment(const std::string& path);
ExperimentSpec parse_experiment(const std::string& text, const std::string& source);

// The named scale; an unknown name is a UserError listing the known ones.
const Budget& budget_of(const ExperimentSpec& spec, const std::string& scale);

}  // namespace forage
