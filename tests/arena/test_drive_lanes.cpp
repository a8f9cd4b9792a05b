// The arcs in lanes (arena/drive_lanes.hpp) are drive()'s bit for bit at every SIMD level, and a
// lockstep batch stepped with them (step_batch) is the batch stepped world by world.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "arena/drive_lanes.hpp"
#include "arena/world.hpp"
#include "common/rng.hpp"
#include "tests/simd_levels.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

void expect_same_pose(const RobotPose& want, const RobotPose& got, std::size_t i) {
  SCOPED_TRACE(::testing::Message() << "robot " << i);
  EXPECT_TRUE(same_bits(want.position.x, got.position.x))
      << want.position.x << " " << got.position.x;
  EXPECT_TRUE(same_bits(want.position.y, got.position.y))
      << want.position.y << " " << got.position.y;
  EXPECT_TRUE(same_bits(want.heading_rad, got.heading_rad))
      << want.heading_rad << " " << got.heading_rad;
  EXPECT_TRUE(same_bits(want.facing.x, got.facing.x));
  EXPECT_TRUE(same_bits(want.facing.y, got.facing.y));
}

// Every path of drive(): straight (equal wheels, or a turn below 1e-9 rad), an arc, a spin in
// place (v = 0), a turn of 0.5 rad or more (a reduced sine), a heading that wraps past pi, and
// signed zeros; 61 robots, so that the last vector is partly padding.
struct Case {
  RobotPose pose;
  WheelSpeeds wheels;
};
std::vector<Case> cases() {
  Rng rng(7);
  std::vector<Case> out;
  const double speeds[] = {0.0, 0.16, -0.16, 0.05, 2.0, -3.5};
  for (int k = 0; k < 61; ++k) {
    const double heading = k % 5 == 0 ? kPi - 1e-3 : (k % 7 == 0 ? -kPi : rng.uniform(-kPi, kPi));
    RobotPose p =
        RobotPose::at({rng.uniform(-4, 4), k % 11 == 0 ? -0.0 : rng.uniform(-4, 4)}, heading);
    WheelSpeeds w{speeds[k % 6], speeds[(k / 6) % 6]};
    if (k % 4 == 0) w = {0.1, 0.1};
    if (k % 9 == 0) w = {0.1, 0.1 + 1e-12};
    if (k % 13 == 0) w.right_mps = -w.left_mps;
    if (k % 3 == 0) w = {rng.uniform(-0.16, 0.16), rng.uniform(-0.16, 0.16)};
    out.push_back({p, w});
  }
  return out;
}

TEST(DriveLanes, AreDriveBitForBitAtEverySimdLevel) {
  const std::vector<Case> all = cases();
  const double separation = 0.14, dt = 1.0 / 16;
  at_every_simd_level([&] {
    DriveLanes lanes;
    lanes.resize(all.size());
    for (std::size_t i = 0; i < all.size(); ++i) lanes.set(i, all[i].pose, all[i].wheels);
    lanes.drive_all(separation, dt);
    for (std::size_t i = 0; i < all.size(); ++i) {
      expect_same_pose(drive(all[i].pose, all[i].wheels, separation, dt), lanes.driven(i), i);
    }
  });
}

TEST(DriveLanes, KeepTheirAnswersWhenTheBatchShrinks) {
  // A batch whose trials end keeps fewer robots; the lanes then serve the rest alone.
  const std::vector<Case> all = cases();
  DriveLanes lanes;
  for (const std::size_t n : {all.size(), std::size_t{13}, std::size_t{13}, std::size_t{1}}) {
    lanes.resize(n);
    for (std::size_t i = 0; i < n; ++i) lanes.set(i, all[i].pose, all[i].wheels);
    lanes.drive_all(0.14, 1.0 / 16);
    ASSERT_EQ(lanes.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      expect_same_pose(drive(all[i].pose, all[i].wheels, 0.14, 1.0 / 16), lanes.driven(i), i);
    }
  }
}

// Robots crowded round the nest, 3 cm apart on the grid start, so that contacts happen (in
// enough worlds at once for the contacts' lanes, ContactLanes), each trial's wheel speeds drawn
// anew every tick; one trial ends early (inactive from then on).
TEST(StepBatch, WithArcsInLanesEqualsEachWorldStepped) {
  WorldConfig config;
  config.start = StartLayout::grid;
  const Distribution& distribution = config.distribution("clustered");
  constexpr int kTrials = 10, kRobots = 16, kTicks = 400;
  auto make = [&](std::vector<std::unique_ptr<World>>& worlds, std::vector<StepContext>& steps) {
    for (int t = 0; t < kTrials; ++t) {
      WorldSetup s;
      s.config = &config;
      s.distribution = &distribution;
      s.robots = kRobots;
      s.trial_seed = 100 + static_cast<uint64_t>(t);
      worlds.push_back(std::make_unique<World>(s));
    }
    steps.reserve(kTrials);
    for (auto& w : worlds) steps.emplace_back(*w);
  };
  std::vector<std::unique_ptr<World>> batch, alone;
  std::vector<StepContext> batch_steps, alone_steps;
  make(batch, batch_steps);
  make(alone, alone_steps);
  std::vector<World*> stepped;
  for (auto& w : batch) stepped.push_back(w.get());
  std::vector<uint8_t> active(kTrials, 1);
  BatchStepScratch scratch;
  Rng rng(3);
  std::vector<RobotCommand> commands(kTrials * kRobots);
  for (int tick = 0; tick < kTicks; ++tick) {
    if (tick == kTicks / 2) active[1] = 0;
    for (RobotCommand& c : commands) {
      c.left_mps = rng.uniform(-0.16, 0.16);
      c.right_mps = tick % 3 == 0 ? c.left_mps : rng.uniform(-0.16, 0.16);
    }
    step_batch(stepped, active, commands, batch_steps, /*arcs_in_lanes=*/true, scratch);
    for (int t = 0; t < kTrials; ++t) {
      if (active[t]) {
        alone[t]->step(std::span(commands).subspan(t * kRobots, kRobots), alone_steps[t]);
      }
    }
  }
  for (int t = 0; t < kTrials; ++t) {
    SCOPED_TRACE(::testing::Message() << "trial " << t);
    EXPECT_EQ(batch[t]->tick(), alone[t]->tick());
    for (int i = 0; i < kRobots; ++i) {
      expect_same_pose(alone[t]->poses()[i], batch[t]->poses()[i], static_cast<std::size_t>(i));
    }
  }
}

}  // namespace
}  // namespace forage
