#include "algorithms/training/tuning/tuning_config.hpp"

#include <fmt/format.h>

#include "arena/io/world_config.hpp"
#include "common/atomic_file.hpp"
#include "common/limits.hpp"
#include "common/toml_reader.hpp"

namespace forage {

std::vector<std::string> nlopt_algorithm_names() {
  return {"GN_ESCH", "GN_CRS2_LM", "GN_ISRES", "GN_DIRECT", "GN_DIRECT_L"};
}

long TuningConfig::evaluation_budget() const {
  return kind == "ga" ? static_cast<long>(ga.population) * ga.generations : nlopt.evaluations;
}

namespace {

void read_ga(TomlReader& t, GaSettings& ga) {
  t.get("population", ga.population, 2, kMaxPopulation);
  t.get("generations", ga.generations, 1, kMaxGenerations);
  t.get("tournament", ga.tournament, 1, 1000);
  t.get("crossover_rate", ga.crossover_rate, 0.0, 1.0);
  t.get("mutation_rate", ga.mutation_rate, 0.0, 1.0);
  t.get("mutation_stddev", ga.mutation_stddev, 0.0, 100.0);
  t.get("elitism", ga.elitism, 0, kMaxPopulation);
  if (ga.elitism >= ga.population) t.error("elitism", "must be smaller than the population");
  t.finish();
}

void read_nlopt(TomlReader& t, NloptSettings& n) {
  t.get_choice("algorithm", n.algorithm, nlopt_algorithm_names());
  t.get("evaluations", n.evaluations, 1, 100'000'000);
  t.get("population", n.population, 0, kMaxPopulation);
  t.get("evaluations_per_row", n.evaluations_per_row, 1, 100'000'000);
  t.finish();
}

void read_evaluation(TomlReader& t, EvaluationSettings& e, const WorldConfig& world) {
  t.get("robots", e.robots, 1, kMaxRobots);
  t.get_choice("distribution", e.distribution, world.distribution_names());
  t.get("trials", e.trials, 1, 100'000);
  std::string physics = physics_name(e.physics);
  t.get_choice("physics", physics, {"kinematic", "box2d"});
  e.physics = parse_physics(physics);
  t.finish();
}

}  // namespace

TuningConfig parse_tuning_config(std::string_view text, const std::string& source_name) {
  TomlReader root = TomlReader::from_string(text, source_name);
  TuningConfig c;
  c.text = std::string(text);
  // The world first: it defines the distribution names the evaluation may use.
  TomlReader world = root.table("world");
  read_world_config(world, c.world);
  TomlReader tuner = root.table("tuner");
  tuner.get_choice("kind", c.kind, {"ga", "nlopt"});
  tuner.get("seed", c.seed);
  tuner.finish();
  TomlReader evaluation = root.table("evaluation");
  read_evaluation(evaluation, c.evaluation, c.world);
  // Only the chosen tuner's table may appear, so that no budget is silently ignored.
  const std::string other = c.kind == "ga" ? "nlopt" : "ga";
  if (root.has(other)) root.error(other, fmt::format("is not used by tuner.kind = \"{}\"", c.kind));
  TomlReader own = root.table(c.kind);
  if (c.kind == "ga") {
    read_ga(own, c.ga);
  } else {
    read_nlopt(own, c.nlopt);
  }
  root.finish();
  return c;
}

TuningConfig load_tuning_config(const std::filesystem::path& path) {
  return parse_tuning_config(read_file(path), path.string());
}

}  // namespace forage
