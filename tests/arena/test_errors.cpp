// The error models (ErrorModels, arena/errors.hpp): each does what it says, touches only what
// it should, and draws the same noise however it is called. That every model off changes
// nothing is pinned by the golden hashes of tests/algorithms/test_determinism.cpp.
#include <gtest/gtest.h>

#include <vector>

#include "arena/errors.hpp"
#include "arena/world.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

using testing::scripted_world;

RobotCommand drive(double left, double right, bool looking = true) {
  RobotCommand c;
  c.left_mps = left;
  c.right_mps = right;
  c.looking = looking;
  return c;
}

std::vector<RobotObservation> observe(const World& w, StepContext& context,
                                      unsigned sensors = kSenseAll) {
  std::vector<RobotObservation> o(static_cast<std::size_t>(w.robot_count()));
  w.observe(sensors, o, context);
  return o;
}

TEST(RobotFailure, AFailedRobotNeverMovesAgainAndDropsItsSeedWhereItStops) {
  WorldConfig c;
  c.errors.failure_mean_s = 3.0;
  auto w = scripted_world(c, {{1.0, 0.0}, {3.0, 3.0}}, {RobotPose::at({1.0, 0.0}, 0.0)});
  StepContext context(*w);
  const int64_t fails_at = w->failure_tick(0);
  ASSERT_GT(fails_at, 2) << "pick another layout: the robot must live long enough to pick up";
  ASSERT_LT(fails_at, 16 * 60);
  w->step(std::vector{drive(0.1, 0.1)}, context);  // on the seed, looking: picks it up
  ASSERT_EQ(w->carried_seed(0), 0);
  while (w->tick() <= fails_at) w->step(std::vector{drive(0.1, 0.12)}, context);
  EXPECT_TRUE(w->failed(0));
  const Vec2 stopped_at = w->poses()[0].position;
  EXPECT_EQ(w->carried_seed(0), -1);
  EXPECT_EQ(w->seed_state(0), SeedState::ground);
  EXPECT_EQ(w->seed_positions()[0], stopped_at) << "dropped where it stopped";
  EXPECT_EQ(w->drops(), 1);
  EXPECT_TRUE(w->conservation_holds());
  for (int t = 0; t < 16 * 30; ++t) w->step(std::vector{drive(0.16, 0.16)}, context);
  EXPECT_EQ(w->poses()[0].position, stopped_at) << "a failed robot moved";
  EXPECT_EQ(w->pickups(), 1) << "a failed robot picked up the seed it stands on";
  EXPECT_TRUE(w->conservation_holds());
}

TEST(RobotFailure, FailureTimesAreExponentialWithTheGivenMean) {
  ErrorModels e;
  EXPECT_EQ(failure_tick(e, 1, 0, 16), kNeverFails);
  e.failure_mean_s = 100.0;
  double sum = 0.0;
  const int robots = 20000;
  for (int r = 0; r < robots; ++r) sum += static_cast<double>(failure_tick(e, 7, r, 16)) / 16;
  EXPECT_NEAR(sum / robots, 100.0, 3.0);  // sd of the mean: 100 / sqrt(20000) = 0.7
}

// The same drives with and without localisation error: the robots end where they end without
// it; only what they read of their position differs.
TEST(LocalisationError, IsSeenByTheControllerOnlyNeverByTheWorld) {
  WorldConfig clean, noisy;
  noisy.errors.position_noise_m = 0.3;
  noisy.errors.odometry_drift = 0.2;
  const std::vector<RobotPose> poses{RobotPose::at({1.0, 0.0}, 0.0),
                                     RobotPose::at({-2.0, 1.0}, 1.0)};
  auto a = scripted_world(clean, {}, poses);
  auto b = scripted_world(noisy, {}, poses);
  StepContext ca(*a), cb(*b);
  double largest_error = 0.0;
  for (int t = 0; t < 16 * 20; ++t) {
    const auto oa = observe(*a, ca), ob = observe(*b, cb);
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(oa[i].position, a->poses()[i].position);
      largest_error = std::max(largest_error, distance(ob[i].position, b->poses()[i].position));
    }
    const std::vector cmd{drive(0.16, 0.15), drive(0.12, 0.16)};
    a->step(cmd, ca);
    b->step(cmd, cb);
  }
  for (int i = 0; i < 2; ++i) EXPECT_EQ(a->poses()[i].position, b->poses()[i].position);
  EXPECT_GT(largest_error, 0.3);
}

TEST(LocalisationError, ReadingsAreRedrawnEachTickAndRepeatable) {
  WorldConfig c;
  c.errors.position_noise_m = 0.1;
  const std::vector<RobotPose> poses{RobotPose::at({1.0, 0.0}, 0.0)};
  auto w = scripted_world(c, {}, poses);
  StepContext context(*w), fresh(*w);
  const Vec2 first = observe(*w, context)[0].position;
  EXPECT_EQ(observe(*w, fresh)[0].position, first) << "the same tick reads the same";
  EXPECT_NE(first, w->poses()[0].position);
  w->step(std::vector{drive(0.0, 0.0)}, context);
  EXPECT_NE(observe(*w, context)[0].position, first) << "redrawn at the next reading";
}

TEST(LocalisationError, TheOdometryDriftIsResetInTheNest) {
  WorldConfig c;
  c.errors.odometry_drift = 0.5;
  // Drives 2 m west, into the nest at the centre.
  auto w = scripted_world(c, {}, {RobotPose::at({2.0, 0.0}, kPi)});
  StepContext context(*w);
  for (int t = 0; t < 16 * 5; ++t) w->step(std::vector{drive(0.16, 0.16)}, context);
  EXPECT_GT(distance(w->believed_position(0), w->poses()[0].position), 1e-3) << "drifted";
  while (w->poses()[0].position.norm() > c.nest_radius_m) {
    w->step(std::vector{drive(0.16, 0.16)}, context);
  }
  EXPECT_EQ(w->believed_position(0), w->poses()[0].position);
}

TEST(DetectionError, AMissProbabilityOfOneCollectsNothing) {
  WorldConfig c;
  c.errors.detection_miss = 1.0;
  auto w = scripted_world(c, {{1.0, 0.0}}, {RobotPose::at({1.0, 0.0}, 0.0)});
  StepContext context(*w);
  for (int t = 0; t < 16 * 60; ++t) w->step(std::vector{drive(0.0, 0.0)}, context);
  EXPECT_EQ(w->pickups(), 0);
}

TEST(DetectionError, AMissProbabilityOfAHalfMissesAboutHalfTheChecks) {
  WorldConfig c;
  c.errors.detection_miss = 0.5;
  int first_checks = 0;
  const int trials = 400;
  for (int k = 0; k < trials; ++k) {
    // A robot parked on a seed: its first successful check is geometric with p = 1/2.
    WorldSetup s;
    const std::vector<Vec2> seeds{{1.0, 0.0}};
    const std::vector<RobotPose> poses{RobotPose::at({1.0, 0.0}, 0.0)};
    s.config = &c;
    s.seeds = &seeds;
    s.poses = &poses;
    s.trial_seed = static_cast<uint64_t>(k);
    s.sensing = {c.pickup_radius_m, 1};
    World w(s);
    StepContext context(w);
    w.step(std::vector{drive(0.0, 0.0)}, context);
    first_checks += w.pickups();
  }
  EXPECT_NEAR(static_cast<double>(first_checks) / trials, 0.5, 0.1);
}

TEST(WheelNoise, BendsAStraightDriveAndRepeats) {
  WorldConfig clean, noisy;
  noisy.errors.wheel_noise = 0.2;
  const std::vector<RobotPose> poses{RobotPose::at({-2.0, 0.0}, 0.0)};
  auto a = scripted_world(clean, {}, poses), b = scripted_world(noisy, {}, poses),
       b2 = scripted_world(noisy, {}, poses);
  StepContext ca(*a), cb(*b), cb2(*b2);
  for (int t = 0; t < 16 * 10; ++t) {
    const std::vector cmd{drive(0.1, 0.1)};
    a->step(cmd, ca);
    b->step(cmd, cb);
    b2->step(cmd, cb2);
  }
  EXPECT_EQ(a->poses()[0].position.y, 0.0);
  EXPECT_GT(std::abs(b->poses()[0].position.y), 1e-3) << "noisy wheels still drove straight";
  EXPECT_EQ(b->poses()[0].position, b2->poses()[0].position);
}

TEST(SensorNoise, PerturbsTheLightAndRangeInputsWithinTheirRangeAndNothingElse) {
  WorldConfig clean, noisy;
  noisy.errors.sensor_noise = 0.2;
  // Two robots side by side, near the nest: light and range readings are not zero.
  const std::vector<RobotPose> poses{RobotPose::at({0.5, 0.0}, 0.0),
                                     RobotPose::at({0.5, 0.2}, 0.0)};
  auto a = scripted_world(clean, {}, poses), b = scripted_world(noisy, {}, poses);
  StepContext ca(*a), cb(*b);
  const auto oa = observe(*a, ca), ob = observe(*b, cb);
  int changed = 0;
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < kNeatInputCount; ++k) {
      const bool noisy_input = k >= kInLightFront && k <= kInRangeRight;
      EXPECT_GE(ob[i].inputs[k], noisy_input ? 0.0f : -1.0f);
      EXPECT_LE(ob[i].inputs[k], 1.0f);
      if (noisy_input) {
        changed += ob[i].inputs[k] != oa[i].inputs[k];
      } else {
        EXPECT_EQ(ob[i].inputs[k], oa[i].inputs[k]) << "input " << k;
      }
    }
    EXPECT_EQ(ob[i].position, oa[i].position);
  }
  EXPECT_GE(changed, 8);
}

}  // namespace
}  // namespace forage
