#pragma once
// An experiment definition (experiments/*.toml): which controllers are trained and how, which
// evaluations compare them, and the named budgets ("scales") it can run at.
//
//   [experiment]  name, description, seed
//   [scales.NAME] neatfa_population, neatfa_generations, neatfa_trials, cpfa_population,
//                 cpfa_generations, cpfa_trials, eval_trials, duration_s   (any subset)
//   [[controller]] name, algorithm, train = "evolve" | "none" | "file", distributions,
//                 per_distribution, robots, environments ("fresh" | "fixed"), file, settings
//   [[evaluation]] label, controllers, distributions, robots, at_training_size,
//                 from_experiment, settings
//   [world]       any world setting (arena/config.hpp)
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "arena/config.hpp"

namespace forage {

struct Budget {
  int neatfa_population = 100;
  int neatfa_generations = 300;
  int neatfa_trials = 10;  // per genome (per distribution with fixed environments)
  int cpfa_population = 100;
  int cpfa_generations = 100;
  int cpfa_trials = 8;
  int eval_trials = 10;
  double duration_s = 1800;
};

struct ControllerSpec {
  std::string name;
  std::string algorithm;          // a registered algorithm
  std::string train = "none";     // evolve: NEAT for neatfa, the GA for cpfa; file: committed
  std::vector<std::string> distributions;  // trained on
  bool per_distribution = true;   // one controller per distribution, or one for all of them
  std::vector<int> robots;        // one controller per swarm size trained at
  std::string environments = "fresh";
  std::string file;               // train = "file": the genome or parameter file
  std::map<std::string, std::string> settings;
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
