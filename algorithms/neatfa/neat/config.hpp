#pragma once
// Every probability and coefficient of NEAT. The defaults are NeatFA's (SPEC 2: the original
// run's JNeat configuration); Config::paper() gives the NEAT paper's XOR / pole settings.
// A Config is plain data: set fields directly or read them from a TOML table.
#include <string>

#include <nlohmann/json.hpp>

#include "algorithms/neatfa/neat/activation.hpp"
#include "common/toml_reader.hpp"

namespace forage::neat {

enum class InitialTopology {
  kMinimal,       // every input (and the bias node) connected to every output, no hidden node
  kRandomHidden,  // 0..initial_hidden_max hidden nodes, fully (and, if allowed, recurrently)
                  // connected: the original NeatFA run's start
};

enum class StagnationMode {
  kPenalty,  // JNeat: a stagnant species' shared fitness is multiplied by stagnation_penalty
  kStop,     // NEAT paper: a stagnant species gets no offspring
};

struct Config {
  // --- The problem's shape.
  int inputs = 16;          // input nodes, excluding the bias node
  int outputs = 3;          // output nodes
  bool bias_node = false;   // add a node of constant value (NeatFA feeds its own +1 input)
  double bias_value = 1.0;  // the bias node's value (the original code's pole experiments: 0.5)
  Activation activation = Activation::kBipolarSigmoid;
  bool allow_recurrent = true;   // add-link may close cycles (networks then run recurrently)
  bool allow_self_loops = true;  // add-link may connect a node to itself (needs allow_recurrent)

  // --- Population and initial genomes.
  int population_size = 100;
  InitialTopology initial_topology = InitialTopology::kMinimal;
  int initial_hidden_max = 5;      // kRandomHidden: hidden nodes drawn uniformly in [0, max]
  double weight_init_range = 1.0;  // initial and new-link weights uniform in (-r, r)

  // --- Speciation: distance = c1 E / N + c2 D / N + c3 W (E excess, D disjoint genes, W mean
  // absolute weight difference of matching genes). N is 1 unless normalize_distance is set and
  // the larger genome has at least normalize_min_genes genes (the paper's rule).
  double excess_coefficient = 1.0;    // c1
  double disjoint_coefficient = 1.0;  // c2
  double weight_coefficient = 0.4;    // c3
  bool normalize_distance = false;
  int normalize_min_genes = 20;
  double compatibility_threshold = 3.0;
  // When > 0, the threshold moves by threshold_step after each speciation towards this many
  // species, never below threshold_min. 0 keeps it fixed.
  int target_species = 0;
  double threshold_step = 0.3;
  double threshold_min = 0.3;

  // --- Reproduction.
  double survival_fraction = 0.2;      // the best floor(f * size) + 1 members of a species breed
  int champion_copy_above = 5;         // a species with more members has its champion copied
  double mutate_only_prob = 0.25;      // offspring made by mutation alone, without crossover
  double mate_only_prob = 0.2;         // crossover offspring left unmutated
  double interspecies_mating = 0.001;  // crossover partner taken from another species
  double mate_average_prob = 0.4;      // crossover averages matching weights (else picks one)
  double disable_inherited = 0.75;     // an inherited gene disabled in either parent is disabled

  // --- Stagnation: a species whose best fitness has not risen for stagnation_generations
  // generations is stagnant; the species holding the generation's best genome never is.
  int stagnation_generations = 50;
  StagnationMode stagnation_mode = StagnationMode::kPenalty;
  double stagnation_penalty = 0.01;

  // --- Mutation: an offspring gets add-node, else add-link, else weight (and toggle) mutation.
  double weight_mutation_prob = 0.9;  // the genome's weights are mutated
  double weight_power = 2.5;          // perturbation uniform in (-p, p); replacement likewise
  double weight_replace_prob = 0.1;   // per weight: replaced instead of perturbed
  double weight_limit = 8.0;          // mutated weights are clamped to +-limit (original NEAT)
  double add_node_prob = 0.03;
  double add_link_prob = 0.08;
  int add_link_attempts = 20;       // random node pairs tried before add-link gives up
  double toggle_enable_prob = 0.0;  // flips the enabled bit of one random connection

  // The NEAT paper's settings (Stanley & Miikkulainen 2002) for XOR and pole balancing:
  // population 150, steepened sigmoid, bias node, no recurrence, stagnant species stop
  // after 15 generations. The paper does not give the perturbation size; this keeps the
  // original code's 2.5 (tasks::xor_config() raises it, see there).
  static Config paper(int inputs, int outputs);

  // Errors (UserError) on values that are individually valid but inconsistent together.
  void validate() const;

  // The config as a flat JSON object whose keys are the TOML keys (for checkpoints).
  nlohmann::json to_json() const;
  // Reads a checkpoint's config object with the same validation as a TOML file.
  static Config from_json(const nlohmann::json& j, const std::string& source);
};

// Reads a config from a TOML table the caller owns, e.g. reader.table("neat"). Every key is
// optional; `preset = "neatfa" | "paper"` selects the base the other keys override (default:
// `base`). Unknown keys and invalid values are UserErrors naming the file and key.
Config read_config(TomlReader& table, const Config& base = Config{});

}  // namespace forage::neat
