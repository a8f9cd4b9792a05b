// Motor-held contacts (SPEC 1): no robot ever displaces another. Exact positions for the
// kinematic engine; the Box2D engine (force-limited joints) within its single precision.
#include <gtest/gtest.h>

#include <cmath>

#include "arena/physics.hpp"
#include "arena/world.hpp"
#include "common/rng.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

using testing::scripted_world;

const RobotCommand kForward{0.16, 0.16, LayPheromone::no, {}};
const RobotCommand kStop{};

double min_gap(const World& w) {
  double gap = INFINITY;
  const auto& p = w.poses();
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      gap = std::min(gap, distance(p[i].position, p[j].position) - 2 * w.config().robot_radius_m);
    }
  }
  return gap;
}

TEST(MotorContacts, AParkedRobotTouchedByADrivingOneDoesNotMove) {
  const WorldConfig c;
  // Robot 0 drives east into robot 1, parked 0.25 m ahead (centres 0.08 m apart at contact).
  const Vec2 parked{1.25, 0.0};
  auto w = scripted_world(c, {}, {RobotPose::at({1.0, 0.0}, 0.0), RobotPose::at(parked, 0.5)});
  StepContext context(*w);
  for (int t = 0; t < 16 * 5; ++t) w->step(std::vector{kForward, kStop}, context);
  EXPECT_EQ(w->poses()[1].position, parked) << "the parked robot was displaced";
  EXPECT_NEAR(distance(w->poses()[0].position, parked), 2 * c.robot_radius_m, 1e-9);
  EXPECT_NEAR(w->poses()[0].position.y, 0.0, 1e-12);
}

TEST(MotorContacts, TwoRobotsHeadOnStallTouching) {
  const WorldConfig c;
  auto w = scripted_world(c, {}, {RobotPose::at({-0.3, 0.5}, 0.0), RobotPose::at({0.3, 0.5}, kPi)});
  StepContext context(*w);
  for (int t = 0; t < 16 * 10; ++t) w->step(std::vector{kForward, kForward}, context);
  const Vec2 a = w->poses()[0].position, b = w->poses()[1].position;
  EXPECT_NEAR(a.x, -c.robot_radius_m, 1e-9);
  EXPECT_NEAR(b.x, c.robot_radius_m, 1e-9);
  EXPECT_NEAR(a.y, 0.5, 1e-12);
  EXPECT_NEAR(b.y, 0.5, 1e-12);
}

TEST(MotorContacts, SlidingPastIsKept) {
  const WorldConfig c;
  // Robot 0 drives east, its line 0.1 m off robot 1's centre: it is deflected round, not stopped.
  const Vec2 parked{1.0, 0.1};
  auto w = scripted_world(c, {}, {RobotPose::at({0.5, 0.0}, 0.0), RobotPose::at(parked, 0.0)});
  StepContext context(*w);
  for (int t = 0; t < 16 * 8; ++t) w->step(std::vector{kForward, kStop}, context);
  EXPECT_EQ(w->poses()[1].position, parked);
  EXPECT_GT(w->poses()[0].position.x, 1.2) << "the mover did not slide past";
}

TEST(MotorContacts, ARobotDrivingIntoAParkedCrowdStopsAtIt) {
  const WorldConfig c;
  // A parked wall of three robots across the mover's path.
  std::vector<RobotPose> poses{RobotPose::at({0.0, 0.0}, 0.0)};
  for (int k = -1; k <= 1; ++k) poses.push_back(RobotPose::at({0.6, 0.17 * k}, 1.0));
  auto w = scripted_world(c, {}, poses);
  StepContext context(*w);
  std::vector<RobotCommand> cmd{kForward, kStop, kStop, kStop};
  for (int t = 0; t < 16 * 10; ++t) w->step(cmd, context);
  for (int k = 1; k <= 3; ++k) EXPECT_EQ(w->poses()[k].position, poses[k].position);
  EXPECT_NEAR(w->poses()[0].position.x, 0.6 - 2 * c.robot_radius_m, 1e-9);
  EXPECT_GE(min_gap(*w), -1e-9);
}

// Thirty robots driving straight at the nest centre, head-on from a ring: a jam that holds.
TEST(MotorContacts, ThirtyRobotsConvergingFormAJamThatPersists) {
  const WorldConfig c;
  std::vector<RobotPose> poses;
  for (int i = 0; i < 30; ++i) {
    const double a = kTwoPi * i / 30;
    poses.push_back(RobotPose::at({1.5 * std::cos(a), 1.5 * std::sin(a)}, a + kPi));
  }
  auto w = scripted_world(c, {}, poses);
  StepContext context(*w);
  std::vector<RobotCommand> cmd(30, kForward);
  std::vector<RobotPose> at_60s;
  for (int t = 1; t <= 16 * 300; ++t) {
    w->step(cmd, context);
    ASSERT_GE(min_gap(*w), -1e-9) << "overlap at tick " << t;
    if (t == 16 * 60) at_60s = w->poses();
  }
  // From 60 s to 300 s of pushing, nobody moved: the jam persists as long as they push.
  for (int i = 0; i < 30; ++i) {
    EXPECT_LT(distance(w->poses()[i].position, at_60s[i].position), 1e-6) << "robot " << i;
  }
  // And it is a jam, not a pile at the centre: the ring closed at the radius where 30 discs touch.
  for (const auto& p : w->poses()) EXPECT_GT(p.position.norm(), 0.3);
}

// A crowd of 64 robots driving at random: nothing overlaps after any tick, however few passes
// the cuts get to agree (the fallback keeps the start positions, which never overlap). The pass
// count is live: it changes where a crowd ends, not that it never overlaps.
std::vector<RobotPose> random_crowd_after_a_minute(int contact_passes) {
  WorldConfig c;
  c.contact_passes = contact_passes;
  Rng rng(7);
  std::vector<RobotPose> poses;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      poses.push_back(RobotPose::at({-0.7 + 0.2 * i, -0.7 + 0.2 * j}, rng.uniform(-kPi, kPi)));
    }
  }
  auto w = scripted_world(c, {}, poses);
  StepContext context(*w);
  for (int t = 0; t < 16 * 60; ++t) {
    std::vector<RobotCommand> cmd(poses.size());
    for (auto& k : cmd)
      k = {rng.uniform(-0.16, 0.16), rng.uniform(-0.16, 0.16), LayPheromone::no, {}};
    w->step(cmd, context);
    EXPECT_GE(min_gap(*w), -1e-9) << "tick " << t << ", " << contact_passes << " passes";
  }
  return w->poses();
}

TEST(MotorContacts, NothingOverlapsInARandomCrowd) {
  random_crowd_after_a_minute(4);
  const auto one = random_crowd_after_a_minute(1);
  const auto twelve = random_crowd_after_a_minute(12);
  bool differ = false;
  for (std::size_t i = 0; i < one.size(); ++i) {
    differ = differ || one[i].position != twelve[i].position;
  }
  EXPECT_TRUE(differ) << "contact_passes changed nothing in a crowd";
}

// The fallback reverts robots to their starts until no pair overlaps, and a revert can land on a
// robot that was far away after the arcs: its candidates must reach that pair. (A fallback that
// checked only the pairs close after the arcs, enough while robots move no farther than their
// wheels allow, would miss it: here robots are moved a metre.)
TEST(MotorContacts, TheFallbackReachesAPairFarApartAfterTheArcs) {
  const WorldConfig c;
  const double contact = 2 * c.robot_radius_m;
  // Robot 0 moved 1 m east and now overlaps robot 1, parked: neither moved toward the other, so
  // no cut separates them and robot 0 goes back to its start. Robot 2 moved from far west to
  // just east of that start, 0.84 m from robot 0 after the arcs: it overlaps robot 0 once
  // reverted, and goes back too. Robots 3 and 4, far off, are one cut that makes the fallback run.
  const std::vector<RobotPose> start{
      RobotPose::at({0.0, 0.0}, 0.0), RobotPose::at({1.0, contact - 0.02}, 0.0),
      RobotPose::at({-1.0, 0.0}, 0.0), RobotPose::at({3.0, 3.0}, 0.0),
      RobotPose::at({3.0 + contact + 0.005, 3.0}, 0.0)};
  std::vector<RobotPose> poses = start;
  poses[0].position = {1.0, 0.0};
  poses[2].position = {contact - 0.01, 0.0};
  poses[3].position = {3.01, 3.0};
  std::vector<Vec2> points;
  for (const RobotPose& p : start) points.push_back(p.position);
  NeighbourLists near;
  near.build_by_pairs(GridGeometry(c.arena_half_m, 3.0), points, 1.5);
  const auto engine = make_kinematic_engine(c);
  engine->remember_starts(start);
  engine->settle(poses, near);
  EXPECT_EQ(poses[0].position, start[0].position);
  EXPECT_EQ(poses[1].position, start[1].position);
  EXPECT_EQ(poses[2].position, start[2].position) << "the revert did not reach robot 2";
  EXPECT_NEAR(distance(poses[3].position, poses[4].position), contact, 1e-9);
  EXPECT_EQ(poses[4].position, start[4].position);
}

TEST(ShoveContacts, TheFirstSpecsRuleStillPushes) {
  WorldConfig c;
  c.contacts = ContactRule::shove;
  const Vec2 parked{1.25, 0.0};
  auto w = scripted_world(c, {}, {RobotPose::at({1.0, 0.0}, 0.0), RobotPose::at(parked, 0.5)});
  StepContext context(*w);
  for (int t = 0; t < 16 * 5; ++t) w->step(std::vector{kForward, kStop}, context);
  EXPECT_GT(w->poses()[1].position.x, parked.x + 0.1);
}

TEST(Box2dContacts, AStoppedRobotHoldsAgainstAPush) {
  const WorldConfig c;
  const Vec2 parked{1.25, 0.0};
  auto w = scripted_world(c, {}, {RobotPose::at({1.0, 0.0}, 0.0), RobotPose::at(parked, 0.5)},
                          PhysicsKind::box2d);
  StepContext context(*w);
  for (int t = 0; t < 16 * 10; ++t) w->step(std::vector{kForward, kStop}, context);
  // Equal motors: the push stalls once the impact's momentum is damped (under 2 cm).
  EXPECT_LT(distance(w->poses()[1].position, parked), 0.02);
  EXPECT_LT(w->poses()[0].position.x, parked.x - 0.14);
}

TEST(Box2dContacts, TwoRobotsHeadOnStall) {
  const WorldConfig c;
  auto w = scripted_world(c, {}, {RobotPose::at({-0.3, 0.5}, 0.0), RobotPose::at({0.3, 0.5}, kPi)},
                          PhysicsKind::box2d);
  StepContext context(*w);
  for (int t = 0; t < 16 * 10; ++t) w->step(std::vector{kForward, kForward}, context);
  EXPECT_NEAR(w->poses()[0].position.x, -c.robot_radius_m, 0.01);
  EXPECT_NEAR(w->poses()[1].position.x, c.robot_radius_m, 0.01);
}

}  // namespace
}  // namespace forage
