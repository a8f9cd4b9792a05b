#include "experiments/cli/scenario.hpp"

#include <charconv>
#include <cmath>

#include "algorithms/registry.hpp"
#include "arena/io/world_config.hpp"
#include "common/error.hpp"
#include "experiments/cli/options.hpp"

namespace forage::cli {

void ScenarioOptions::add_to(CLI::App& c) {
  c.add_option("--algorithm,-a", algorithm,
               "Algorithm: " + fmt::format("{}", fmt::join(algorithm_names(), ", ")))
      ->capture_default_str();
  c.add_option("--distribution,-d", distribution,
               "Seed distribution: random, semi-clustered, clustered")
      ->capture_default_str();
  c.add_option("--robots,-n", robots, "Swarm size")->capture_default_str();
  c.add_option("--seed,-s", seed, "Master seed (every trial's seed is derived from it)")
      ->capture_default_str();
  c.add_option("--duration", duration_s,
               "Trial length in simulated seconds (default: the world's, 1800)");
  c.add_option("--physics", physics, "Physics engine: kinematic or box2d")->capture_default_str();
  c.add_option("--config", config_file, "World configuration file (TOML, a [world] table)")
      ->check(non_empty());
  c.add_option("--params", params_file,
               "Tuned parameter file (CPFA, Levy: TOML, the best.toml of forage evolve)")
      ->check(non_empty());
  c.add_option("--genome", genome_file, "Evolved network (NeatFA: genome JSON)")
      ->check(non_empty());
  c.add_option("--set", settings, "Algorithm setting key=value (repeatable)");
}

uint64_t parse_seed(const std::string& text, const std::string& flag) {
  uint64_t v = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
    fail("{}: expected a non-negative integer seed, got '{}'", flag, text);
  }
  return v;
}

std::unique_ptr<Scenario> resolve_scenario(const ScenarioOptions& o) {
  auto s = std::make_unique<Scenario>();
  if (!o.config_file.empty()) s->world = load_world_config(o.config_file);
  if (o.duration_s) {
    if (!(*o.duration_s > 0) || !std::isfinite(*o.duration_s)) {
      fail("--duration: must be a positive number of seconds, got {}", *o.duration_s);
    }
    s->world.duration_s = *o.duration_s;
  }
  if (s->world.duration_s > kMaxDurationS ||
      s->world.duration_s * s->world.ticks_per_second > kMaxTicks) {
    fail("--duration: must be at most {:g} s and {:g} ticks, got {} s", kMaxDurationS, kMaxTicks,
         s->world.duration_s);
  }
  if (o.robots < 1 || o.robots > kMaxRobots) {
    fail("--robots: must be between 1 and {}, got {}", kMaxRobots, o.robots);
  }
  s->seed = parse_seed(o.seed, "--seed");
  s->distribution = &s->world.distribution(o.distribution);
  s->setup.physics = parse_physics(o.physics);
  s->physics_name = physics_name(s->setup.physics);
  s->setup.config = &s->world;
  s->setup.robots = o.robots;
  Settings settings;
  if (!o.params_file.empty()) settings.set("params", o.params_file);
  if (!o.genome_file.empty()) settings.set("genome", o.genome_file);
  for (const auto& kv : o.settings) settings.set_assignment(kv);
  s->algorithm = make_algorithm(o.algorithm, settings, s->world);
  return s;
}

}  // namespace forage::cli
