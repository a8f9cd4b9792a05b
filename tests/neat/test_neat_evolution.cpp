// Running an evolution: exact population size, unique ids, thread independence, and
// checkpoints taken after evaluation that resume exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "algorithms/neatfa/neat/checkpoint.hpp"
#include "algorithms/neatfa/neat/evolution.hpp"
#include "algorithms/neatfa/neat/genome_io.hpp"
#include "algorithms/neatfa/neat/network.hpp"
#include "common/error.hpp"

namespace forage::neat {
namespace {

// A recurrent task with noise from the genome's seed: rewards an output that follows a
// delayed input, so structure and weights both matter.
double noisy_task(const Genome& g, uint64_t seed) {
  const Network net(g, Activation::kBipolarSigmoid, NetworkMode::kRecurrent);
  NetworkState state(net, 4);
  Rng rng(seed);
  double score = 0;
  for (int t = 0; t < 20; ++t) {
    for (int l = 0; l < 4; ++l) {
      state.inputs()(l, 0) = static_cast<float>(std::sin(0.3 * t + l));
      state.inputs()(l, 1) = static_cast<float>(rng.uniform(-0.1, 0.1));
    }
    net.step(state);
    for (int l = 0; l < 4; ++l)
      score -= std::abs(state.outputs()(l, 0) - std::sin(0.3 * (t - 1) + l));
  }
  return 100 + score;
}

Config small_config() {
  Config c;
  c.inputs = 2;
  c.outputs = 1;
  c.population_size = 40;
  c.add_node_prob = 0.2;
  c.add_link_prob = 0.3;
  c.stagnation_generations = 3;
  c.target_species = 4;
  return c;
}

std::vector<GenerationStats> run(Evolution& evo, int generations, int threads) {
  ParallelEvaluator eval(noisy_task, threads);
  std::vector<GenerationStats> out;
  for (int g = 0; g < generations; ++g) out.push_back(evo.advance(eval));
  return out;
}

TEST(NeatEvolution, PopulationSizeStaysExactAndIdsStayUnique) {
  Evolution evo(small_config(), 3);
  ParallelEvaluator eval(noisy_task, 1);
  std::set<uint64_t> genome_ids, species_ids;
  std::set<std::pair<uint64_t, std::string>> contents;  // (id, genome) seen
  for (int g = 0; g < 25; ++g) {
    evo.advance(eval);
    ASSERT_EQ(evo.genomes().size(), 40u);
    std::size_t members = 0;
    for (const auto& sp : evo.species()) members += sp.members.size();
    ASSERT_EQ(members, 40u);
    for (const auto& genome : evo.genomes()) {
      genome.validate("evolved");
      contents.emplace(genome.id, genome_to_json(genome).dump());
      genome_ids.insert(genome.id);
    }
    for (const auto& sp : evo.species()) species_ids.insert(sp.id);
  }
  // An id never names two different genomes (champions copied unchanged keep theirs).
  EXPECT_EQ(contents.size(), genome_ids.size());
  EXPECT_EQ(evo.state().next_species_id, *species_ids.rbegin() + 1);
}

TEST(NeatEvolution, ResultsDoNotDependOnThreadCount) {
  Evolution one(small_config(), 11), two(small_config(), 11);
  EXPECT_EQ(run(one, 8, 1), run(two, 8, 2));
}

TEST(NeatEvolution, ResumeFromCheckpointEqualsUninterruptedRun) {
  const int total = 12, split = 5;
  Evolution uninterrupted(small_config(), 21);
  const auto expected = run(uninterrupted, total, 1);

  Evolution first(small_config(), 21);
  auto stats = run(first, split, 2);
  const auto path = std::filesystem::temp_directory_path() / "forage_test_neat_resume.json";
  first.save_checkpoint(path);
  Evolution resumed = Evolution::load_checkpoint(path);
  std::filesystem::remove(path);
  EXPECT_EQ(resumed.stats(), stats.back());
  const auto rest = run(resumed, total - split, 2);
  stats.insert(stats.end(), rest.begin(), rest.end());

  ASSERT_EQ(stats.size(), expected.size());
  for (int g = 0; g < total; ++g) EXPECT_EQ(stats[g], expected[g]) << "generation " << g;
  EXPECT_EQ(resumed.checkpoint(), uninterrupted.checkpoint());
}

TEST(NeatEvolution, CheckpointsOnlyAfterEvaluation) {
  Evolution evo(small_config(), 1);
  EXPECT_THROW(evo.checkpoint(), std::logic_error);
  ParallelEvaluator eval(noisy_task, 1);
  evo.evaluate(eval);
  const nlohmann::json ck = evo.checkpoint();
  EXPECT_EQ(ck["generation"], 0);
  EXPECT_EQ(ck["fitness"].size(), 40u);
  evo.reproduce();
  EXPECT_THROW(evo.checkpoint(), std::logic_error);
}

TEST(NeatEvolution, NonFiniteFitnessIsAnError) {
  Evolution evo(small_config(), 1);
  ParallelEvaluator eval([](const Genome&, uint64_t) { return std::nan(""); }, 1);
  EXPECT_THROW(evo.evaluate(eval), UserError);
}

nlohmann::json sample_checkpoint() {
  Evolution evo(small_config(), 5);
  run(evo, 3, 1);
  return evo.checkpoint();
}

std::string load_error(const nlohmann::json& j) {
  try {
    checkpoint_from_json(j, "run.ckpt");
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(NeatEvolution, MalformedCheckpointsAreNamedErrors) {
  const nlohmann::json good = sample_checkpoint();
  EXPECT_EQ(load_error(good), "");
  auto broken = [&](auto edit) {
    nlohmann::json j = good;
    edit(j);
    return load_error(j);
  };
  EXPECT_NE(broken([](auto& j) { j["format"] = "x"; }).find("not a NEAT checkpoint"),
            std::string::npos);
  EXPECT_NE(broken([](auto& j) { j.erase("rng"); }).find("run.ckpt: missing \"rng\""),
            std::string::npos);
  EXPECT_NE(broken([](auto& j) { j["genomes"].erase(0); }).find("population_size is 40"),
            std::string::npos);
  EXPECT_NE(broken([](auto& j) { j["next_genome_id"] = 3; }).find("is not below next_genome_id"),
            std::string::npos);
  EXPECT_NE(broken([](auto& j) { j["next_innovation"] = 0; }).find("not below next_innovation"),
            std::string::npos);
  EXPECT_NE(broken([](auto& j) {
              j["species"][0]["members"].push_back(0);
            }).find("out of range, out of order or in two species"),
            std::string::npos);
  EXPECT_NE(broken([](auto& j) { j["fitness"][2] = "high"; }).find("fitness[2]: must be a number"),
            std::string::npos);
  EXPECT_NE(broken([](auto& j) {
              j["genomes"][4]["connections"][0]["to"] = 999;
            }).find("run.ckpt: genomes[4]: connections[0]: to node 999 does not exist"),
            std::string::npos);
  EXPECT_NE(broken([](auto& j) {
              j["config"]["add_node_prob"] = 7;
            }).find("run.ckpt: config: add_node_prob: must be in [0, 1]"),
            std::string::npos);
}

}  // namespace
}  // namespace forage::neat
