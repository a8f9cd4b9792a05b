#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include "algorithms/levy/levy_params.hpp"
#include "algorithms/registry.hpp"
#include "arena/step_context.hpp"
#include "arena/trial.hpp"
#include "common/error.hpp"
#include "common/rng.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

// The inverted power law gives the tail P(L > l) = (l / l0)^-(mu - 1): the empirical tail of
// many draws matches it at several lengths, for a heavy-tailed and a near-Brownian mu.
TEST(Levy, StepLengthsFollowThePowerLawTail) {
  for (const double mu : {1.5, 2.0, 2.8}) {
    const LevyParams p{mu, 0.1};
    Rng rng(7);
    std::vector<double> steps;
    const int n = 200'000;
    for (int i = 0; i < n; ++i) steps.push_back(levy_step_length(p, 1.0 - rng.uniform(), 1e9));
    EXPECT_GE(*std::min_element(steps.begin(), steps.end()), p.step_scale_m);
    for (const double l : {0.15, 0.3, 1.0, 3.0}) {
      const double expected = std::pow(l / p.step_scale_m, -(mu - 1.0));
      const double seen = static_cast<double>(std::count_if(steps.begin(), steps.end(),
                                                            [&](double s) { return s > l; })) /
                          n;
      // Four binomial standard errors, and at least one draw's worth.
      const double tolerance = 4 * std::sqrt(expected * (1 - expected) / n) + 1.0 / n;
      EXPECT_NEAR(seen, expected, tolerance) << "mu " << mu << ", l " << l;
    }
  }
}

TEST(Levy, StepsAreCappedAtTheLongestUsefulStep) {
  const LevyParams p{1.2, 0.2};
  EXPECT_DOUBLE_EQ(levy_step_length(p, 1.0, 5.0), 0.2);  // u = 1: the shortest step, l0
  EXPECT_DOUBLE_EQ(levy_step_length(p, 1e-9, 5.0), 5.0);
}

TEST(Levy, SettingsOverrideTheDefaultsWithinBounds) {
  Settings s;
  s.set("mu", "1.7");
  const LevyParams p = take_levy_params(s);
  EXPECT_DOUBLE_EQ(p.mu, 1.7);
  EXPECT_DOUBLE_EQ(p.step_scale_m, LevyParams{}.step_scale_m);

  Settings out_of_range;
  out_of_range.set("mu", "1.0");  // the power law is not normalisable at mu <= 1
  EXPECT_THROW(take_levy_params(out_of_range), UserError);
}

TEST(Levy, ParameterFilesAreCheckedAndNamed) {
  const std::string path = ::testing::TempDir() + "levy_params_test.toml";
  {
    std::ofstream f(path);
    f << "mu = 2.5\nstep_scale_m = 0.5\n";
  }
  Settings s;
  s.set("params", path);
  const LevyParams p = take_levy_params(s);
  EXPECT_DOUBLE_EQ(p.mu, 2.5);
  EXPECT_DOUBLE_EQ(p.step_scale_m, 0.5);
  {
    std::ofstream f(path);
    f << "mu = 2.5\nstep_scale = 0.5\n";  // a misspelt key
  }
  Settings bad;
  bad.set("params", path);
  try {
    take_levy_params(bad);
    FAIL() << "an unknown key was accepted";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Levy, AnUnknownSettingIsAnError) {
  WorldConfig world;
  Settings s;
  s.set("exponent", "2");
  EXPECT_THROW(make_algorithm("levy", s, world), UserError);
}

// How close to the nest centre one robot comes while taking home the seed it starts on, before
// it walks out again (it is found by then).
double closest_approach_to_centre(const std::string& return_to) {
  WorldConfig world;
  Settings settings;
  settings.set("return_to", return_to);
  const auto levy = make_algorithm("levy", settings, world);
  auto w = testing::scripted_world(world, {{1.0, 0.0}}, {RobotPose::at({1.0, 0.0}, kPi)});
  StepContext context(*w);
  auto controller = levy->make_controller();
  const TrialContext trial{3, 1, w.get()};
  controller->begin({&trial, 1});
  const World* worlds[] = {w.get()};
  const uint8_t active[] = {1};
  double closest = 1e9;
  for (int tick = 0; tick < 16 * 60; ++tick) {
    RobotObservation o;
    w->observe(levy->sensors(), {&o, 1}, context);
    RobotCommand c;
    controller->act(worlds, active, {&o, 1}, {&c, 1});
    w->step({&c, 1}, context);
    if (w->deliveries() == 1) closest = std::min(closest, w->poses()[0].position.norm());
  }
  EXPECT_EQ(w->deliveries(), 1) << return_to;
  return closest;
}

// Like CPFA and DDSA, a robot that delivers drives on to the nest centre (SPEC 1) before its
// next step; return_to = rim turns it at the nest's edge.
TEST(Levy, DrivesOnToTheNestCentreAfterTheDrop) {
  WorldConfig world;
  EXPECT_LT(closest_approach_to_centre("centre"), 0.06);
  EXPECT_GT(closest_approach_to_centre("rim"), world.nest_radius_m - 0.05);
}

TEST(Levy, ASwarmCollectsSeedsDeterministically) {
  WorldConfig world;
  world.duration_s = 300;
  const auto levy = make_algorithm("levy", {}, world);
  const BatchSetup setup{&world, 6, PhysicsKind::kinematic, 0};
  std::vector<TrialSpec> specs;
  for (int k = 0; k < 2; ++k) specs.push_back({trial_seed(5, k), &world.distribution("random")});
  const auto a = run_trials(*levy, setup, specs, 1);
  const auto b = run_trials(*levy, setup, specs, 2);
  ASSERT_EQ(a.size(), 2u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_GT(a[i].deliveries, 0) << "trial " << i;
    EXPECT_EQ(a[i].deliveries, b[i].deliveries);
    EXPECT_EQ(a[i].fitness, b[i].fitness);
  }
}

}  // namespace
}  // namespace forage
