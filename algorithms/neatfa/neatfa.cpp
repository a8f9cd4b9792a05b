#include "algorithms/neatfa/neatfa.hpp"

#include <filesystem>
#include <sstream>

#include "algorithms/neatfa/neat/genome_io.hpp"
#include "algorithms/neatfa/neat/network.hpp"
#include "algorithms/neatfa/neatfa_evolution.hpp"
#include "algorithms/neatfa/synthetic_genome.hpp"
#include "common/error.hpp"
#include "common/json_fields.hpp"

#ifndef FORAGE_SOURCE_DIR
#define FORAGE_SOURCE_DIR "."
#endif

namespace forage {
namespace {

constexpr int kOutLeft = 0, kOutRight = 1, kOutLay = 2;

struct InputGroup {
  const char* name;
  unsigned flag;
  int first, count;
};
constexpr InputGroup kInputGroups[] = {
    {"light", kSenseLight, kInLightFront, 4},
    {"range", kSenseRange, kInRangeFront, 4},
    {"compass", kSenseCompass, kInCompassNorth, 4},
    {"holding", kSenseHolding, kInHolding, 1},
    {"seed", kSenseSeedHere, kInSeedHere, 1},
    {"pheromone", kSensePheromone, kInPheromoneHere, 1},
};

class NeatfaController final : public SwarmController {
 public:
  NeatfaController(const neat::Network& net, const NeatfaOptions& options, double max_speed)
      : net_(net), options_(options), max_speed_(max_speed) {}

  void begin(std::span<const TrialContext> trials) override {
    robots_ = trials.empty() ? 0 : trials[0].robots;
    state_ = std::make_unique<neat::NetworkState>(net_, static_cast<int>(trials.size()) * robots_);
  }

  void act(std::span<const World* const>, std::span<const uint8_t>,
           std::span<const RobotObservation> obs, std::span<RobotCommand> commands) override {
    // Finished trials' lanes are stepped too (their commands are ignored): lanes are
    // independent, and skipping them would only complicate the vector loop.
    auto in = state_->inputs();
    const int lanes = state_->lanes();
    for (int i = 0; i < kNeatInputCount; ++i) {
      float* column = &in(0, i);
      for (int l = 0; l < lanes; ++l) column[l] = obs[l].inputs[i];
    }
    for (const InputGroup& g : kInputGroups) {
      if (options_.zeroed_inputs & g.flag) in.middleCols(g.first, g.count).setZero();
    }
    net_.step(*state_);
    const auto out = state_->outputs();
    for (int l = 0; l < lanes; ++l) {
      RobotCommand& c = commands[l];
      c.left_mps = out(l, kOutLeft) * max_speed_;
      c.right_mps = out(l, kOutRight) * max_speed_;
      c.lay =
          options_.lay_pheromones && out(l, kOutLay) > 0 ? LayPheromone::here : LayPheromone::no;
    }
  }

 private:
  const neat::Network& net_;
  const NeatfaOptions& options_;
  double max_speed_;
  int robots_ = 0;
  std::unique_ptr<neat::NetworkState> state_;
};

class Neatfa final : public Algorithm {
 public:
  Neatfa(const neat::Genome& genome, const NeatfaOptions& options, double max_speed)
      : net_(genome, neat::Activation::kBipolarSigmoid, neat::NetworkMode::kRecurrent),
        options_(options),
        max_speed_(max_speed) {}
  std::string name() const override { return "neatfa"; }
  unsigned sensors() const override { return kSenseAll & ~options_.zeroed_inputs; }
  // Evolution steps a genome's trials together: the paper's 10 per evaluation.
  int lockstep_trials() const override { return NeatfaEvolutionConfig{}.trials; }
  std::unique_ptr<SwarmController> make_controller() const override {
    return std::make_unique<NeatfaController>(net_, options_, max_speed_);
  }

 private:
  neat::Network net_;
  NeatfaOptions options_;
  double max_speed_;
};

}  // namespace

unsigned parse_input_groups(const std::string& names) {
  unsigned flags = 0;
  std::stringstream ss(names);
  std::string name;
  while (std::getline(ss, name, ',')) {
    if (name.empty()) continue;
    bool known = false;
    for (const InputGroup& g : kInputGroups) {
      if (name == g.name) {
        flags |= g.flag;
        known = true;
      }
    }
    if (!known) {
      fail(
          "zero_inputs: unknown input group '{}' (expected light, range, compass, holding, seed, "
          "pheromone)",
          name);
    }
  }
  return flags;
}

std::shared_ptr<const Algorithm> make_neatfa(const neat::Genome& genome,
                                             const NeatfaOptions& options, const WorldConfig& world,
                                             const std::string& where) {
  const int in = genome.count(neat::NodeType::kInput), out = genome.count(neat::NodeType::kOutput);
  if (in != kNeatInputCount || out != 3) {
    fail("{}: a NeatFA genome needs {} inputs and 3 outputs, this one has {} and {}", where,
         static_cast<int>(kNeatInputCount), in, out);
  }
  return std::make_shared<Neatfa>(genome, options, world.max_wheel_speed_mps);
}

std::string default_neatfa_genome_path() {
  return std::string(FORAGE_SOURCE_DIR) + "/results/neatfa/general/champion.json";
}

std::shared_ptr<const Algorithm> make_neatfa_from_settings(Settings& s, const WorldConfig& world) {
  NeatfaOptions options;
  options.lay_pheromones = s.take_bool("lay_pheromones", true);
  options.zeroed_inputs = parse_input_groups(s.take_string("zero_inputs", ""));
  // For benchmarks: a random network of the given size instead of an evolved one.
  const int nodes = s.take_int("synthetic_nodes", 0, 0, 100000);
  if (nodes > 0) {
    const int connections = s.take_int("synthetic_connections", 251, 0, 10000000);
    return make_neatfa(synthetic_genome(kNeatInputCount, 3, nodes, connections, 1), options, world,
                       "synthetic genome");
  }
  // For benchmarks: the genome grown to a given size with its function unchanged.
  const int grow_nodes = s.take_int("grow_nodes", 0, 0, 100000);
  const int grow_connections = s.take_int("grow_connections", 0, 0, 10000000);
  auto file = s.take("genome");
  // What trainers send: the genome itself, as JSON.
  const auto inline_genome = s.take("genome_json");
  if (file && inline_genome) fail("neatfa: give genome or genome_json, not both");
  const std::string path = inline_genome ? "genome_json"
                           : file        ? *file
                                         : default_neatfa_genome_path();
  if (!file && !inline_genome && !std::filesystem::exists(path)) {
    fail("neatfa needs a genome: --genome FILE (no committed general controller at {})", path);
  }
  neat::Genome genome = inline_genome ? neat::genome_from_json(
                                            parse_json(*inline_genome, "setting genome_json"), path)
                                      : neat::load_genome(path);
  if (grow_nodes > 0 || grow_connections > 0) {
    genome =
        grow_genome(genome, grow_nodes > 0 ? grow_nodes : static_cast<int>(genome.nodes.size()),
                    grow_connections > 0 ? grow_connections : genome.enabled_connections(), 1);
  }
  return make_neatfa(genome, options, world, path);
}

}  // namespace forage
