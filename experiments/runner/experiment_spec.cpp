#include "experiments/runner/experiment_spec.hpp"

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "arena/io/world_config.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/limits.hpp"
#include "common/toml_reader.hpp"

namespace forage {
namespace {

// A [settings] table: any scalar values, handed to the algorithm as text (which validates them).
std::map<std::string, std::string> read_settings(TomlReader& parent) {
  std::map<std::string, std::string> out;
  TomlReader t = parent.table("settings");
  for (const auto& [key, node] : t.raw()) {
    const std::string k(key.str());
    if (auto s = node.value_exact<std::string>()) {
      out[k] = *s;
    } else if (auto i = node.value_exact<int64_t>()) {
      out[k] = std::to_string(*i);
    } else if (auto d = node.value_exact<double>()) {
      out[k] = fmt::format("{}", *d);
    } else if (auto b = node.value_exact<bool>()) {
      out[k] = *b ? "true" : "false";
    } else {
      t.error(k, "a setting must be a string, number or boolean");
    }
  }
  return out;
}

Budget read_budget(TomlReader& t) {
  Budget b;
  for (const std::string& algorithm : trainable_algorithm_names()) {
    BudgetValues& values = b.training[algorithm];
    for (const BudgetKey& k : find_trainer(algorithm)->budget_keys()) {
      const std::string key = algorithm + "_" + k.key;
      if (k.integer) {
        int64_t v = static_cast<int64_t>(k.fallback);
        t.get(key, v, static_cast<int64_t>(k.lo), static_cast<int64_t>(k.hi));
        values[k.key] = static_cast<double>(v);
      } else {
        double v = k.fallback;
        t.get(key, v, k.lo, k.hi);
        values[k.key] = v;
      }
    }
  }
  t.get("eval_trials", b.eval_trials, 1, kMaxTrials);
  t.get("duration_s", b.duration_s, 1.0, kMaxDurationS);
  t.finish();
  return b;
}

}  // namespace

ExperimentSpec parse_experiment(const std::string& text, const std::string& source) {
  ExperimentSpec s;
  s.text = text;
  s.source = source;
  TomlReader root = TomlReader::from_string(text, source);
  TomlReader e = root.table("experiment");
  if (!e.get_name("name", s.name)) e.error("name", "an experiment needs a name");
  e.get("description", s.description);
  e.get("seed", s.seed);
  e.finish();
  TomlReader world = root.table("world");
  read_world_config(world, s.world);
  TomlReader scales = root.table("scales");
  for (const std::string& name : scales.keys()) {
    TomlReader t = scales.table(name);
    s.scales[name] = read_budget(t);
  }
  scales.finish();
  if (s.scales.empty()) root.error("scales", "define at least one scale (e.g. [scales.paper])");
  const auto algorithms = algorithm_names();
  for (TomlReader& t : root.tables("controller")) {
    ControllerSpec c;
    if (!t.get_name("name", c.name)) t.error("name", "a controller needs a name");
    if (!t.get_choice("algorithm", c.algorithm, algorithms)) t.error("algorithm", "missing");
    t.get_choice("train", c.train, {"evolve", "none", "file"});
    t.get("distributions", c.distributions);
    check_distribution_names(t, "distributions", c.distributions, s.world);
    t.get("per_distribution", c.per_distribution);
    t.get("robots", c.robots, 1, kMaxRobots);
    t.get_choice("environments", c.environments, {"fresh", "fixed", "common"});
    t.get("file", c.file);
    c.settings = read_settings(t);
    const Trainer* trainer = find_trainer(c.algorithm);
    if (trainer && !trainer->settings_table().empty() && t.has(trainer->settings_table())) {
      TomlReader own = t.table(trainer->settings_table());
      c.trainer_settings = own.raw();
      trainer->check_trainer_settings(c.trainer_settings,
                                      fmt::format("{}: controller '{}'", source, c.name));
    }
    t.finish();
    if (c.train == "evolve") {
      if (!trainer) {
        t.error("train", fmt::format("{} has no trainer (trainable: {})", c.algorithm,
                                     fmt::join(trainable_algorithm_names(), ", ")));
      }
      if (c.distributions.empty())
        t.error("distributions", "an evolved controller trains on at least one");
      if (c.robots.empty())
        t.error("robots", "an evolved controller trains at one swarm size at least");
      if (!trainer->trains_on_several_distributions() && !c.per_distribution) {
        t.error("per_distribution",
                fmt::format("the {} trainer trains on one distribution at a time", c.algorithm));
      }
    }
    if (c.train == "file" && c.file.empty()) t.error("file", "train = \"file\" needs a file");
    if (c.train == "file" && !trainer) {
      t.error("file", fmt::format("{} has no trainer, so no trained file to load", c.algorithm));
    }
    for (const auto& other : s.controllers) {
      if (other.name == c.name)
        t.error("name", fmt::format("controller '{}' is defined twice", c.name));
    }
    s.controllers.push_back(std::move(c));
  }
  for (TomlReader& t : root.tables("evaluation")) {
    EvaluationSpec v;
    t.get_name("label", v.label);
    t.get("controllers", v.controllers);
    t.get("distributions", v.distributions);
    v.conditions = s.world;
    TomlReader world_keys = t.table("world");
    if (!world_keys.raw().empty()) {
      toml::table document;
      document.insert("world", world_keys.raw());
      v.world = toml_text(document);
      read_world_config(world_keys, v.conditions);
    }
    check_distribution_names(t, "distributions", v.distributions, v.conditions);
    t.get("robots", v.robots, 1, kMaxRobots);
    t.get("at_training_size", v.at_training_size);
    t.get_name("from_experiment", v.from_experiment);
    v.settings = read_settings(t);
    t.finish();
    if (v.controllers.empty() || v.distributions.empty()) {
      t.error("controllers", "an evaluation names its controllers and distributions");
    }
    if (v.robots.empty() && !v.at_training_size) t.error("robots", "missing");
    if (v.from_experiment.empty()) {
      for (const auto& name : v.controllers) {
        bool known = false;
        for (const auto& c : s.controllers) known = known || c.name == name;
        if (!known) t.error("controllers", fmt::format("no controller named '{}'", name));
      }
    }
    s.evaluations.push_back(std::move(v));
  }
  root.finish();
  return s;
}

ExperimentSpec load_experiment(const std::string& path) {
  return parse_experiment(read_file(path), path);
}

const Budget& budget_of(const ExperimentSpec& spec, const std::string& scale) {
  auto it = spec.scales.find(scale);
  if (it == spec.scales.end()) {
    std::vector<std::string> names;
    for (const auto& [n, b] : spec.scales) names.push_back(n);
    fail("{}: no scale '{}' (expected one of: {})", spec.source, scale, fmt::join(names, ", "));
  }
  return it->second;
}

}  // namespace forage
