#include "algorithms/neatfa/neat/config.hpp"

#include <cstdint>
#include <limits>
#include <vector>

#include "common/error.hpp"
#include "common/limits.hpp"

namespace forage::neat {
namespace {

// One table of keys drives TOML reading, JSON writing and JSON reading, so the three can
// never disagree about a name or a range.
struct RealKey {
  const char* key;
  double Config::*field;
  double lo, hi;
};
struct IntKey {
  const char* key;
  int Config::*field;
  int lo, hi;
};
struct BoolKey {
  const char* key;
  bool Config::*field;
};

constexpr double kBig = 1e6;
const RealKey kRealKeys[] = {
    {"bias_value", &Config::bias_value, -kBig, kBig},
    {"weight_init_range", &Config::weight_init_range, 0.0, kBig},
    {"excess_coefficient", &Config::excess_coefficient, 0.0, kBig},
    {"disjoint_coefficient", &Config::disjoint_coefficient, 0.0, kBig},
    {"weight_coefficient", &Config::weight_coefficient, 0.0, kBig},
    {"compatibility_threshold", &Config::compatibility_threshold, 0.0, kBig},
    {"threshold_step", &Config::threshold_step, 0.0, kBig},
    {"threshold_min", &Config::threshold_min, 0.0, kBig},
    {"survival_fraction", &Config::survival_fraction, 0.0, 1.0},
    {"mutate_only_prob", &Config::mutate_only_prob, 0.0, 1.0},
    {"mate_only_prob", &Config::mate_only_prob, 0.0, 1.0},
    {"interspecies_mating", &Config::interspecies_mating, 0.0, 1.0},
    {"mate_average_prob", &Config::mate_average_prob, 0.0, 1.0},
    {"disable_inherited", &Config::disable_inherited, 0.0, 1.0},
    {"stagnation_penalty", &Config::stagnation_penalty, 0.0, 1.0},
    {"weight_mutation_prob", &Config::weight_mutation_prob, 0.0, 1.0},
    {"weight_power", &Config::weight_power, 0.0, kBig},
    {"weight_replace_prob", &Config::weight_replace_prob, 0.0, 1.0},
    {"weight_limit", &Config::weight_limit, 0.0, kBig},
    {"add_node_prob", &Config::add_node_prob, 0.0, 1.0},
    {"add_link_prob", &Config::add_link_prob, 0.0, 1.0},
    {"toggle_enable_prob", &Config::toggle_enable_prob, 0.0, 1.0},
};
const IntKey kIntKeys[] = {
    {"inputs", &Config::inputs, 1, 100000},
    {"outputs", &Config::outputs, 1, 100000},
    {"population_size", &Config::population_size, 1, kMaxPopulation},
    {"initial_hidden_max", &Config::initial_hidden_max, 0, 100000},
    {"normalize_min_genes", &Config::normalize_min_genes, 0, std::numeric_limits<int>::max()},
    {"target_species", &Config::target_species, 0, kMaxPopulation},
    {"champion_copy_above", &Config::champion_copy_above, 0, std::numeric_limits<int>::max()},
    {"stagnation_generations", &Config::stagnation_generations, 1, std::numeric_limits<int>::max()},
    {"add_link_attempts", &Config::add_link_attempts, 1, 100000},
};
const BoolKey kBoolKeys[] = {
    {"bias_node", &Config::bias_node},
    {"allow_recurrent", &Config::allow_recurrent},
    {"allow_self_loops", &Config::allow_self_loops},
    {"normalize_distance", &Config::normalize_distance},
};

const std::vector<std::string> kTopologyNames = {"minimal", "random_hidden"};
const std::vector<std::string> kStagnationNames = {"penalty", "stop"};

template <typename Enum>
bool read_enum(TomlReader& r, const char* key, const std::vector<std::string>& names, Enum& e) {
  std::string name;
  if (!r.get_choice(key, name, names)) return false;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) e = static_cast<Enum>(i);
  }
  return true;
}

// Reads every key but `preset` into `c`.
void read_fields(TomlReader& r, Config& c) {
  for (const auto& k : kRealKeys) r.get(k.key, c.*k.field, k.lo, k.hi);
  for (const auto& k : kIntKeys) r.get(k.key, c.*k.field, k.lo, k.hi);
  for (const auto& k : kBoolKeys) r.get(k.key, c.*k.field);
  std::string activation;
  if (r.get_choice("activation", activation, activation_names())) {
    c.activation = activation_from_name(activation);
  }
  read_enum(r, "initial_topology", kTopologyNames, c.initial_topology);
  read_enum(r, "stagnation_mode", kStagnationNames, c.stagnation_mode);
}

// Config::validate's message, prefixed with the file it was read from.
void validate_in(const Config& c, const TomlReader& r) {
  try {
    c.validate();
  } catch (const UserError& e) {
    fail("{}: {}", r.source(), e.what());
  }
}

}  // namespace

Config Config::paper(int inputs, int outputs) {
  Config c;
  c.inputs = inputs;
  c.outputs = outputs;
  c.bias_node = true;
  c.activation = Activation::kSteepenedSigmoid;
  c.allow_recurrent = false;
  c.allow_self_loops = false;
  c.population_size = 150;
  c.normalize_distance = true;
  c.stagnation_generations = 15;
  c.stagnation_mode = StagnationMode::kStop;
  c.weight_mutation_prob = 0.8;
  c.add_link_prob = 0.05;
  return c;
}

void Config::validate() const {
  if (allow_self_loops && !allow_recurrent) {
    fail("allow_self_loops needs allow_recurrent (a self-loop is a cycle)");
  }
  if (target_species > population_size) {
    fail("target_species ({}) exceeds population_size ({})", target_species, population_size);
  }
}

nlohmann::json Config::to_json() const {
  nlohmann::json j;
  for (const auto& k : kRealKeys) j[k.key] = this->*k.field;
  for (const auto& k : kIntKeys) j[k.key] = this->*k.field;
  for (const auto& k : kBoolKeys) j[k.key] = this->*k.field;
  j["activation"] = activation_name(activation);
  j["initial_topology"] = kTopologyNames[static_cast<int>(initial_topology)];
  j["stagnation_mode"] = kStagnationNames[static_cast<int>(stagnation_mode)];
  return j;
}

Config Config::from_json(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) fail("{}: config must be an object", source);
  toml::table t;
  for (const auto& [key, v] : j.items()) {
    if (v.is_boolean()) {
      t.insert(key, v.get<bool>());
    } else if (v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(INT64_MAX)) {
      fail("{}: config.{}: too large", source, key);
    } else if (v.is_number_integer()) {
      t.insert(key, v.get<int64_t>());
    } else if (v.is_number()) {
      t.insert(key, v.get<double>());
    } else if (v.is_string()) {
      t.insert(key, v.get<std::string>());
    } else {
      fail("{}: config.{}: must be a number, boolean or string", source, key);
    }
  }
  TomlReader r = TomlReader::from_table(std::move(t), source + ": config");
  Config c;
  read_fields(r, c);
  r.finish();
  validate_in(c, r);
  return c;
}

Config read_config(TomlReader& r, const Config& base) {
  Config c = base;
  std::string preset;
  if (r.get_choice("preset", preset, {"neatfa", "paper"})) {
    // The preset replaces the base, but the base's problem shape is kept unless overridden.
    c = preset == "paper" ? Config::paper(base.inputs, base.outputs) : Config{};
    c.inputs = base.inputs;
    c.outputs = base.outputs;
  }
  read_fields(r, c);
  r.finish();
  validate_in(c, r);
  return c;
}

}  // namespace forage::neat
