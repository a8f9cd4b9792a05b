#include <gtest/gtest.h>

#include <cmath>

#include "arena/world.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

using testing::scripted_world;

RobotObservation observe_robot(World& w, int i) {
  std::vector<RobotObservation> obs(w.robot_count());
  StepContext context(w);
  w.observe(kSenseAll, obs, context);
  return obs[i];
}

TEST(Sensors, LightEyesFollowTheBearingToTheNest) {
  const WorldConfig c;
  const double strength = std::exp(-2.0 * std::sqrt(1.0 + 0.25) / 3.0);  // robot 1 m away
  auto facing_nest = scripted_world(c, {}, {RobotPose::at({1, 0}, kPi)});
  auto o = observe_robot(*facing_nest, 0);
  EXPECT_NEAR(o.inputs[kInLightFront], strength, 1e-6);
  EXPECT_NEAR(o.inputs[kInLightLeft], 0.0, 1e-6);
  EXPECT_NEAR(o.inputs[kInLightBack], 0.0, 1e-6);
  EXPECT_NEAR(o.inputs[kInLightRight], 0.0, 1e-6);

  // Heading 45 degrees: the nest lies 135 degrees to the left, 45 degrees off the left and back
  // eyes' axes.
  auto oblique = scripted_world(c, {}, {RobotPose::at({1, 0}, kPi / 4)});
  o = observe_robot(*oblique, 0);
  EXPECT_NEAR(o.inputs[kInLightFront], 0.0, 1e-6);
  EXPECT_NEAR(o.inputs[kInLightLeft], 0.5 * strength, 1e-6);
  EXPECT_NEAR(o.inputs[kInLightBack], 0.5 * strength, 1e-6);
  EXPECT_NEAR(o.inputs[kInLightRight], 0.0, 1e-6);
}

TEST(Sensors, RangeDetectorsSeeRobotsBySector) {
  const WorldConfig c;
  // A at the origin facing east; B 0.2 m ahead (gap 0.03), C 0.22 m to the right (gap 0.05),
  // D 0.4 m behind (out of reach).
  auto w = scripted_world(c, {},
                          {RobotPose::at({0, 0}, 0), RobotPose::at({0.2, 0}, 1),
                           RobotPose::at({0, -0.22}, 2), RobotPose::at({-0.4, 0}, 3)});
  const auto o = observe_robot(*w, 0);
  EXPECT_NEAR(o.inputs[kInRangeFront], 0.7, 1e-6);
  EXPECT_NEAR(o.inputs[kInRangeRight], 0.5, 1e-6);
  EXPECT_NEAR(o.inputs[kInRangeLeft], 0.0, 1e-6);
  EXPECT_NEAR(o.inputs[kInRangeBack], 0.0, 1e-6);
  EXPECT_NEAR(o.obstacle_gap_m, 0.03, 1e-9);
  EXPECT_NEAR(o.obstacle_bearing_rad(), 0.0, 1e-9);
}

TEST(Sensors, RangeDetectorsSeeWallsAlongTheNearestRay) {
  const WorldConfig c;
  // 0.15 m from the east wall, facing it: gap 0.065 ahead. The left sector's nearest ray is 45
  // degrees off the wall normal: 0.15 / cos 45 - 0.085 = 0.127 > reach, unseen.
  auto w = scripted_world(c, {}, {RobotPose::at({4.85, 0}, 0)});
  auto o = observe_robot(*w, 0);
  EXPECT_NEAR(o.inputs[kInRangeFront], 1.0 - 0.065 / 0.1, 1e-6);
  EXPECT_NEAR(o.inputs[kInRangeLeft], 0.0, 1e-6);
  EXPECT_NEAR(o.inputs[kInRangeRight], 0.0, 1e-6);
  // Facing north 0.1 m from the east wall: the wall is to the right, 0.015 m from the body.
  auto side = scripted_world(c, {}, {RobotPose::at({4.9, 0}, kPi / 2)});
  o = observe_robot(*side, 0);
  EXPECT_NEAR(o.inputs[kInRangeRight], 1.0 - 0.015 / 0.1, 1e-6);
  // The front sector's nearest ray is 45 degrees off: 0.1 / cos 45 - 0.085 = 0.056.
  EXPECT_NEAR(o.inputs[kInRangeFront], 1.0 - (0.1 / std::cos(kPi / 4) - 0.085) / 0.1, 1e-6);
  EXPECT_NEAR(o.inputs[kInRangeLeft], 0.0, 1e-6);
  EXPECT_NEAR(o.obstacle_bearing_rad(), -kPi / 2, 1e-9);
}

TEST(Sensors, CompassBiasAndBinaryInputs) {
  const WorldConfig c;
  auto w = scripted_world(c, {{2.0, 2.0}, {2.05, 2.0}}, {RobotPose::at({3, 3}, kPi / 6)});
  auto o = observe_robot(*w, 0);
  EXPECT_NEAR(o.inputs[kInCompassNorth], 0.5, 1e-6);
  EXPECT_NEAR(o.inputs[kInCompassSouth], 0.0, 1e-6);
  EXPECT_NEAR(o.inputs[kInCompassEast], std::sqrt(3.0) / 2, 1e-6);
  EXPECT_NEAR(o.inputs[kInCompassWest], 0.0, 1e-6);
  EXPECT_EQ(o.inputs[kInBias], 1.0f);
  EXPECT_EQ(o.inputs[kInHolding], -1.0f);
  EXPECT_EQ(o.inputs[kInSeedHere], -1.0f);
  EXPECT_EQ(o.inputs[kInPheromoneHere], -1.0f);

  // On top of two seeds: picks one up, still senses the other.
  auto on_seeds = scripted_world(c, {{2.0, 2.0}, {2.05, 2.0}}, {RobotPose::at({2.0, 2.0}, 0)});
  StepContext on_seeds_context(*on_seeds);
  std::vector<RobotCommand> lay{{0, 0, LayPheromone::here, {}}};
  on_seeds->step(lay, on_seeds_context);
  o = observe_robot(*on_seeds, 0);
  EXPECT_TRUE(o.holding);
  EXPECT_TRUE(o.picked_up);
  EXPECT_EQ(o.inputs[kInHolding], 1.0f);
  EXPECT_EQ(o.inputs[kInSeedHere], 1.0f);
  EXPECT_EQ(o.inputs[kInPheromoneHere], 1.0f);
}

TEST(Sensors, UnrequestedGroupsStayZero) {
  const WorldConfig c;
  auto w = scripted_world(c, {}, {RobotPose::at({1, 0}, kPi)});
  std::vector<RobotObservation> obs(1);
  StepContext context(*w);
  w->observe(kSenseCompass, obs, context);
  EXPECT_EQ(obs[0].inputs[kInLightFront], 0.0f);
  EXPECT_EQ(obs[0].inputs[kInHolding], 0.0f);
  EXPECT_NEAR(obs[0].inputs[kInCompassWest], 1.0, 1e-6);
}

}  // namespace
}  // namespace forage
