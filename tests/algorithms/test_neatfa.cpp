#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "algorithms/neatfa/neat/genome_io.hpp"
#include "algorithms/neatfa/neatfa.hpp"
#include "algorithms/neatfa/synthetic_genome.hpp"
#include "algorithms/registry.hpp"
#include "arena/trial.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

using neat::ConnectionGene;
using neat::Genome;
using neat::NodeType;

// 16 inputs (ids 0..15), 3 outputs (16, 17, 18) and the given connections.
Genome direct_genome(std::vector<ConnectionGene> connections) {
  Genome g;
  for (int i = 0; i < 16; ++i) g.nodes.push_back({i, NodeType::kInput});
  for (int o = 16; o < 19; ++o) g.nodes.push_back({o, NodeType::kOutput});
  g.connections = std::move(connections);
  return g;
}

double bipolar(double s) {
  return 2.0 / (1.0 + std::exp(-s)) - 1.0;
}

struct OneTick {
  std::vector<RobotCommand> commands;
  std::unique_ptr<World> world;
};

// Runs one controller tick for one hand-placed robot and returns its command.
RobotCommand act_once(const Algorithm& a, World& w) {
  auto controller = a.make_controller();
  const TrialContext context{1, w.robot_count(), &w};
  controller->begin(std::span(&context, 1));
  std::vector<RobotObservation> obs(w.robot_count());
  StepContext step_context(w);
  w.observe(a.sensors(), obs, step_context);
  std::vector<RobotCommand> cmd(w.robot_count());
  const World* view = &w;
  const uint8_t active = 1;
  controller->act(std::span(&view, 1), std::span(&active, 1), obs, cmd);
  return cmd[0];
}

TEST(Neatfa, OutputsMapToWheelsAndLaying) {
  const WorldConfig c;
  // Bias (input 15) drives left at +2, right at -1, laying at +0.5.
  const Genome g =
      direct_genome({{0, 15, 16, 2.0, true}, {1, 15, 17, -1.0, true}, {2, 15, 18, 0.5, true}});
  auto a = make_neatfa(g, {}, c);
  auto w = testing::scripted_world(c, {}, {RobotPose::at({1, 1}, 0)});
  const RobotCommand cmd = act_once(*a, *w);
  EXPECT_NEAR(cmd.left_mps, 0.16 * bipolar(2.0), 1e-6);
  EXPECT_NEAR(cmd.right_mps, 0.16 * bipolar(-1.0), 1e-6);
  EXPECT_EQ(cmd.lay, LayPheromone::here);

  NeatfaOptions no_laying;
  no_laying.lay_pheromones = false;
  EXPECT_EQ(act_once(*make_neatfa(g, no_laying, c), *w).lay, LayPheromone::no);
}

TEST(Neatfa, InputsReachTheNetworkInTheirOrder) {
  const WorldConfig c;
  // Compass east (input 10) -> left wheel; holding (input 12, -1 when empty) -> right wheel.
  const Genome g = direct_genome({{0, 10, 16, 1.0, true}, {1, 12, 17, 1.0, true}});
  auto w = testing::scripted_world(c, {}, {RobotPose::at({1, 1}, 0)});  // facing east
  RobotCommand cmd = act_once(*make_neatfa(g, {}, c), *w);
  EXPECT_NEAR(cmd.left_mps, 0.16 * bipolar(1.0), 1e-6);
  EXPECT_NEAR(cmd.right_mps, 0.16 * bipolar(-1.0), 1e-6);
  NeatfaOptions ablated;
  ablated.zeroed_inputs = parse_input_groups("compass,holding");
  cmd = act_once(*make_neatfa(g, ablated, c), *w);
  EXPECT_NEAR(cmd.left_mps, 0.0, 1e-7);
  EXPECT_NEAR(cmd.right_mps, 0.0, 1e-7);
  EXPECT_THROW(parse_input_groups("light,smell"), UserError);
}

TEST(Neatfa, BatchedTrialsEqualTrialsRunAlone) {
  WorldConfig c;
  c.duration_s = 60;
  auto a = make_neatfa(synthetic_genome(16, 3, 50, 251, 7), {}, c);
  std::vector<TrialSpec> specs;
  for (int k = 0; k < 5; ++k) specs.push_back({trial_seed(4, k), &c.distribution("random")});
  const BatchSetup setup{&c, 6, PhysicsKind::kinematic, 0};
  const auto alone = run_trials(*a, setup, specs, 1, 1);
  const auto batched = run_trials(*a, setup, specs, 1, 5);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(alone[k].pickups, batched[k].pickups);
    EXPECT_EQ(alone[k].deliveries, batched[k].deliveries);
    EXPECT_EQ(alone[k].fitness, batched[k].fitness);
  }
}

TEST(Neatfa, ItsRobotsReallyMove) {
  WorldConfig c;
  c.duration_s = 60;
  const Genome g =
      direct_genome({{0, 15, 16, 3.0, true}, {1, 15, 17, 2.0, true}, {2, 15, 18, 1.0, true}});
  auto a = make_neatfa(g, {}, c);
  std::vector<TrialSpec> specs{{trial_seed(1, 0), &c.distribution("random")}};
  WorldSetup s{&c, specs[0].distribution, 6, specs[0].seed, PhysicsKind::kinematic, 0.0382, {}};
  World w(s);
  const Vec2 start = w.poses()[0].position;
  auto controller = a->make_controller();
  const TrialContext ctx{specs[0].seed, 6, &w};
  controller->begin(std::span(&ctx, 1));
  std::vector<RobotObservation> obs(6);
  std::vector<RobotCommand> cmd(6);
  const World* view = &w;
  const uint8_t active = 1;
  StepContext step_context(w);
  for (int t = 0; t < 160; ++t) {
    w.observe(a->sensors(), obs, step_context);
    controller->act(std::span(&view, 1), std::span(&active, 1), obs, cmd);
    w.step(cmd, step_context);
  }
  EXPECT_GT(distance(start, w.poses()[0].position), 0.1);
  EXPECT_GT(w.pheromones().size(), 0u);
}

TEST(Neatfa, GenomeFilesAreValidated) {
  const std::string dir = ::testing::TempDir();
  const std::string good = dir + "good.json", shape = dir + "shape.json", bad = dir + "bad.json";
  neat::save_genome(direct_genome({{0, 15, 16, 1.0, true}}), good);
  Genome small;
  small.nodes = {{0, NodeType::kInput}, {1, NodeType::kOutput}};
  neat::save_genome(small, shape);
  std::ofstream(bad) << "{\"nodes\": [";
  auto ok = testing::run_forage("run -a neatfa --genome " + good + " -n 2 --duration 10");
  EXPECT_EQ(ok.status, 0) << ok.err;
  for (const auto& [file, fragment] :
       std::vector<std::pair<std::string, std::string>>{{shape, "needs 16 inputs and 3 outputs"},
                                                        {bad, "bad.json"},
                                                        {dir + "none.json", "no such file"}}) {
    const auto r = testing::run_forage("run -a neatfa --genome " + file + " -n 2 --duration 10");
    EXPECT_EQ(r.status, 2) << file;
    EXPECT_NE(r.err.find("forage: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  }
  const auto unknown =
      testing::run_forage("run -a neatfa --genome " + good + " --set zero_inputs=smell");
  EXPECT_EQ(unknown.status, 2);
}

}  // namespace
}  // namespace forage
