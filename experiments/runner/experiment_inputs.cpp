#include "experiments/runner/experiment_inputs.hpp"

#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "common/error.hpp"

namespace forage {
namespace {
using nlohmann::json;

json toml_as_json(const toml::table& t) {
  std::ostringstream text;
  text << toml::json_formatter{t};
  return json::parse(text.str());
}

json controller_json(const ControllerSpec& c) {
  return {{"name", c.name},
          {"algorithm", c.algorithm},
          {"train", c.train},
          {"distributions", c.distributions},
          {"per_distribution", c.per_distribution},
          {"robots", c.robots},
          {"environments", c.environments},
          {"file", c.file},
          {"settings", c.settings},
          {"trainer_settings", toml_as_json(c.trainer_settings)}};
}

json evaluation_json(const EvaluationSpec& e) {
  return {{"label", e.label},
          {"controllers", e.controllers},
          {"distributions", e.distributions},
          {"robots", e.robots},
          {"at_training_size", e.at_training_size},
          {"from_experiment", e.from_experiment},
          {"settings", e.settings}};
}

// The world table as JSON data. toml++ writes its tables with sorted keys, and JSON compares
// 1800 and 1800.0 as equal numbers, so only the values count.
json world_json(const ExperimentSpec& spec, const Budget& b) {
  std::ostringstream text;
  text << toml::json_formatter(world_table(spec, b));
  return json::parse(text.str());
}

// A value in a message: short, on one line.
std::string shown(const json* value) {
  if (!value) return "absent";
  std::string s = value->dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

bool holds_structure(const json& array) {
  for (const json& x : array) {
    if (x.is_structured()) return true;
  }
  return false;
}

std::string entries(std::size_t n) {
  return fmt::format("{} {}", n, n == 1 ? "entry" : "entries");
}

struct Difference {
  std::string path;
  std::string a, b;
};

// The first path at which `a` and `b` differ, with the two values; nullopt if they are equal.
// Arrays of tables are compared entry by entry; other arrays (robots = [2, 4]) are shown whole.
std::optional<Difference> first_difference(const json* a, const json* b, const std::string& path) {
  if (a && b && *a == *b) return std::nullopt;
  if (a && b && a->is_object() && b->is_object()) {
    std::set<std::string> keys;
    for (const auto& [k, v] : a->items()) keys.insert(k);
    for (const auto& [k, v] : b->items()) keys.insert(k);
    for (const std::string& k : keys) {
      const json* x = a->contains(k) ? &(*a)[k] : nullptr;
      const json* y = b->contains(k) ? &(*b)[k] : nullptr;
      if (auto d = first_difference(x, y, path.empty() ? k : path + "." + k)) return d;
    }
  }
  if (a && b && a->is_array() && b->is_array() && (holds_structure(*a) || holds_structure(*b))) {
    for (std::size_t i = 0; i < std::min(a->size(), b->size()); ++i) {
      if (auto d = first_difference(&(*a)[i], &(*b)[i], fmt::format("{}[{}]", path, i))) return d;
    }
    return Difference{path, entries(a->size()), entries(b->size())};
  }
  return Difference{path, shown(a), shown(b)};
}

}  // namespace

nlohmann::ordered_json budget_json(const Budget& b) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const std::string& algorithm : trainable_algorithm_names()) {
    const BudgetValues& values = b.training.at(algorithm);
    for (const BudgetKey& k : find_trainer(algorithm)->budget_keys()) {
      const double v = values.at(k.key);
      const std::string key = algorithm + "_" + k.key;
      if (k.integer) {
        j[key] = static_cast<int64_t>(v);
      } else {
        j[key] = v;
      }
    }
  }
  j["eval_trials"] = b.eval_trials;
  j["duration_s"] = b.duration_s;
  return j;
}

toml::table world_table(const ExperimentSpec& spec, const Budget& budget) {
  toml::table world;
  const toml::table root = toml::parse(spec.text, spec.source);
  if (const toml::table* w = root["world"].as_table()) world = *w;
  world.insert_or_assign("duration_s", budget.duration_s);
  return world;
}

json result_inputs(const ExperimentSpec& spec, const std::string& scale) {
  const Budget& b = budget_of(spec, scale);
  json controllers = json::array(), evaluations = json::array();
  for (const auto& c : spec.controllers) controllers.push_back(controller_json(c));
  for (const auto& e : spec.evaluations) evaluations.push_back(evaluation_json(e));
  return {{"experiment", {{"name", spec.name}, {"seed", spec.seed}}},
          {"scales", {{scale, json(budget_json(b))}}},
          {"controller", controllers},
          {"evaluation", evaluations},
          {"world", world_json(spec, b)}};
}

void check_same_inputs(const ExperimentSpec& spec, const std::string& scale, const json& manifest,
                       const std::string& where) {
  if (!manifest.is_object() || !manifest.contains("text") || !manifest["text"].is_string() ||
      !manifest.contains("scale") || !manifest["scale"].is_string()) {
    fail("{}: not an experiment's manifest (no text or scale); pass --force to start again", where);
  }
  const std::string run_scale = manifest["scale"].get<std::string>();
  if (run_scale != scale) {
    fail("{}: the run is at scale '{}', not '{}'; pass --scale {} (or --force to start again)",
         where, run_scale, scale, run_scale);
  }
  const ExperimentSpec run =
      parse_experiment(manifest["text"].get<std::string>(), where + " (the run's experiment)");
  const json a = result_inputs(run, scale), b = result_inputs(spec, scale);
  if (auto d = first_difference(&a, &b, "")) {
    fail(
        "{}: the run differs from {} in {}: {} in the run, {} in the file; resume with the "
        "file it was started with, or pass --force to start again",
        where, spec.source, d->path, d->a, d->b);
  }
}

}  // namespace forage
