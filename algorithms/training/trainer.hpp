#pragma once
// A trainer: the second plug-in kind beside the controller (algorithms/registry.hpp). An
// algorithm that is trained registers one next to its factory; the experiment runner and
// `forage evolve NAME` drive it without knowing what it does. A trainer knows its algorithm;
// what it trains against is the arena through the trials job (trials_job.hpp), so the thread
// and MPI backends serve every trainer alike.
//
// The contract of a training folder: the trainer writes a checkpoint.json there after each step
// it completes (last, so that it never refers to outputs that are not on disk); `resume`
// continues from it exactly (an interrupted run, even by kill -9, finishes with the files an
// uninterrupted one writes), and resuming a finished run does nothing new. The trained
// controller is the file `artifact()` in the folder, loaded by the algorithm's setting
// `artifact_setting()`.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "common/evaluation.hpp"

namespace forage {

// A budget key of the experiment file's scales: `<algorithm>_<key>` (e.g. neatfa_population).
struct BudgetKey {
  const char* key;
  double fallback;
  double lo, hi;
  bool integer = true;
  const char* meaning = "";
};

using BudgetValues = std::map<std::string, double>;  // key -> value, every key of the trainer

// What the experiment runner asks of a trainer: one controller, trained on these conditions.
struct TrainingPlan {
  std::string id;  // the variant, for messages (e.g. neatfa-semi-clustered-6)
  uint64_t seed = 0;
  int robots = 0;
  std::vector<std::string> distributions;
  std::string environments = "fresh";  // "fresh" | "fixed" | "common" (trainers that support them)
  BudgetValues budget;
  toml::table world;             // the experiment's [world] table, with the scale's trial length
  std::string command;           // how the experiment was run, for the artifact's comment
  toml::table trainer_settings;  // the controller's own table for its trainer (settings_table)

  int budget_int(const std::string& key) const { return static_cast<int>(budget.at(key)); }
};

// `forage evolve NAME --config FILE --out DIR [--seed S] [--resume]`.
struct EvolveRequest {
  std::string config_file;
  std::filesystem::path out;
  std::optional<uint64_t> seed;  // over the configuration's own
  bool resume = false;
};

enum class TrainOutcome { finished, interrupted };

class Trainer {
 public:
  virtual ~Trainer() = default;
  virtual std::string summary() const = 0;  // for `forage evolve --help`
  virtual std::span<const BudgetKey> budget_keys() const = 0;
  // Whether one controller can train on several distributions at once (per_distribution = false).
  virtual bool trains_on_several_distributions() const = 0;
  virtual std::string artifact() const = 0;
  virtual std::string artifact_setting() const = 0;
  // The key of a table an experiment's controller may give this trainer (NeatFA: "neat", its
  // NEAT settings), or empty for none; check_trainer_settings rejects a bad one when the
  // experiment file is read, naming `where`, not when training starts.
  virtual std::string settings_table() const { return ""; }
  virtual void check_trainer_settings(const toml::table& /*settings*/,
                                      const std::string& /*where*/) const {}

  virtual TrainOutcome train(const TrainingPlan& plan, const std::filesystem::path& dir,
                             EvaluationBackend& backend, bool resume) const = 0;
  virtual TrainOutcome evolve(const EvolveRequest& request, EvaluationBackend& backend) const = 0;
};

// Text of a TOML table as a document (what trainers build their configuration from).
std::string toml_text(const toml::table& table);

}  // namespace forage
