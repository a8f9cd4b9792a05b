// Config: SPEC 2 defaults, the paper preset, TOML reading and validation, JSON round trip.
#include <gtest/gtest.h>

#include "algorithms/neatfa/neat/config.hpp"
#include "common/error.hpp"

namespace forage::neat {
namespace {

Config read(const std::string& text) {
  TomlReader r = TomlReader::from_string(text, "run.toml");
  TomlReader t = r.table("neat");
  return read_config(t);
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(NeatConfig, DefaultsAreSpecSection2) {
  const Config c;
  EXPECT_EQ(c.population_size, 100);
  EXPECT_EQ(c.inputs, 16);
  EXPECT_EQ(c.outputs, 3);
  EXPECT_FALSE(c.bias_node);
  EXPECT_EQ(c.activation, Activation::kBipolarSigmoid);
  EXPECT_TRUE(c.allow_recurrent && c.allow_self_loops);
  EXPECT_DOUBLE_EQ(c.compatibility_threshold, 3.0);
  EXPECT_DOUBLE_EQ(c.weight_coefficient, 0.4);
  EXPECT_DOUBLE_EQ(c.weight_mutation_prob, 0.9);
  EXPECT_DOUBLE_EQ(c.weight_power, 2.5);
  EXPECT_DOUBLE_EQ(c.add_node_prob, 0.03);
  EXPECT_DOUBLE_EQ(c.add_link_prob, 0.08);
  EXPECT_DOUBLE_EQ(c.interspecies_mating, 0.001);
  EXPECT_DOUBLE_EQ(c.mutate_only_prob, 0.25);
  EXPECT_DOUBLE_EQ(c.mate_only_prob, 0.2);
  EXPECT_DOUBLE_EQ(c.survival_fraction, 0.2);
  EXPECT_EQ(c.stagnation_generations, 50);
  EXPECT_EQ(c.stagnation_mode, StagnationMode::kPenalty);
  EXPECT_DOUBLE_EQ(c.stagnation_penalty, 0.01);
  EXPECT_EQ(c.champion_copy_above, 5);
  EXPECT_DOUBLE_EQ(c.disable_inherited, 0.75);
}

TEST(NeatConfig, PaperPreset) {
  const Config c = Config::paper(2, 1);
  EXPECT_EQ(c.population_size, 150);
  EXPECT_TRUE(c.bias_node);
  EXPECT_FALSE(c.allow_recurrent);
  EXPECT_EQ(c.activation, Activation::kSteepenedSigmoid);
  EXPECT_EQ(c.stagnation_generations, 15);
  EXPECT_EQ(c.stagnation_mode, StagnationMode::kStop);
  EXPECT_DOUBLE_EQ(c.weight_mutation_prob, 0.8);
  EXPECT_DOUBLE_EQ(c.add_link_prob, 0.05);
  EXPECT_EQ(read("[neat]\npreset = \"paper\"\n").population_size, 150);
}

TEST(NeatConfig, ReadsTomlKeys) {
  const Config c = read(R"([neat]
population_size = 60
activation = "tanh"
initial_topology = "random_hidden"
stagnation_mode = "stop"
add_link_prob = 0.3
bias_node = true
bias_value = 0.5
)");
  EXPECT_EQ(c.population_size, 60);
  EXPECT_EQ(c.activation, Activation::kTanh);
  EXPECT_EQ(c.initial_topology, InitialTopology::kRandomHidden);
  EXPECT_EQ(c.stagnation_mode, StagnationMode::kStop);
  EXPECT_DOUBLE_EQ(c.add_link_prob, 0.3);
  EXPECT_TRUE(c.bias_node);
  EXPECT_DOUBLE_EQ(c.bias_value, 0.5);
}

TEST(NeatConfig, ErrorsNameFileAndKey) {
  EXPECT_EQ(error_of("[neat]\nadd_node_probb = 0.1\n"),
            "run.toml: neat.add_node_probb: unknown key");
  EXPECT_NE(error_of("[neat]\nadd_node_prob = 1.5\n")
                .find("run.toml: neat.add_node_prob: must be in [0, 1]"),
            std::string::npos);
  EXPECT_NE(
      error_of("[neat]\nactivation = \"relu\"\n").find("neat.activation: unknown value 'relu'"),
      std::string::npos);
  EXPECT_NE(error_of("[neat]\npopulation_size = \"many\"\n").find("must be an integer"),
            std::string::npos);
  EXPECT_NE(
      error_of("[neat]\nallow_recurrent = false\n").find("allow_self_loops needs allow_recurrent"),
      std::string::npos);
}

TEST(NeatConfig, JsonRoundTrip) {
  Config c = Config::paper(6, 1);
  c.target_species = 12;
  c.initial_topology = InitialTopology::kRandomHidden;
  const Config back = Config::from_json(nlohmann::json::parse(c.to_json().dump()), "ck");
  EXPECT_EQ(back.to_json(), c.to_json());
  nlohmann::json bad = c.to_json();
  bad["survival_fraction"] = 2.0;
  EXPECT_THROW(Config::from_json(bad, "ck"), UserError);
}

}  // namespace
}  // namespace forage::neat
