// The shared waypoint Navigator (SPEC 3): turn in place, drive straight, arrival, turning to a
// heading, out-of-area targets, obstacle avoidance. Robots are moved with the arena's exact
// differential-drive motion, without a world.
#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/navigation/navigation.hpp"
#include "arena/physics.hpp"

namespace forage {
namespace {

constexpr double kDt = 1.0 / 16.0;
constexpr double kSeparation = 0.14;

NavigationParams params_with(Avoidance avoidance) {
  NavigationParams p;
  p.avoidance = avoidance;
  return p;
}

struct Bot {
  NavigationParams params;
  Navigator nav{params};
  RobotPose pose;

  Bot(Vec2 p, double heading, Avoidance avoidance = Avoidance::rays)
      : params(params_with(avoidance)), pose(RobotPose::at(p, heading)) {}
  Bot(const Bot&) = delete;

  RobotObservation observe() const {
    RobotObservation o;
    o.position = pose.position;
    o.heading_rad = pose.heading_rad;
    o.facing = pose.facing;
    return o;
  }
  RobotCommand tick(const RobotObservation& o) {
    const RobotCommand c = nav.step(o);
    pose = drive(pose, {c.left_mps, c.right_mps}, kSeparation, kDt);
    return c;
  }
  RobotCommand tick() { return tick(observe()); }
  // Ticks until the move is complete; returns the number of ticks (or -1 after `limit`).
  int run(int limit = 10000) {
    for (int t = 0; t < limit; ++t) {
      tick();
      if (nav.arrived()) return t + 1;
    }
    return -1;
  }
};

bool turning_left(const RobotCommand& c) {
  return c.left_mps == -0.08 && c.right_mps == 0.08;
}
bool turning_right(const RobotCommand& c) {
  return c.left_mps == 0.08 && c.right_mps == -0.08;
}
bool driving(const RobotCommand& c) {
  return c.left_mps == 0.16 && c.right_mps == 0.16;
}

TEST(Navigation, TurnsInPlaceThenDrivesStraightAndArrives) {
  Bot b({0, 0}, 0.0);
  b.nav.go_to({0, 1}, b.observe());  // due north, a quarter turn to the left
  RobotCommand c = b.tick();
  EXPECT_TRUE(turning_left(c));
  int turns = 1;
  while (turning_left(c = b.tick())) ++turns;
  EXPECT_TRUE(driving(c));
  // 0.0714 rad a tick: from pi/2 to within 0.1 rad of it.
  EXPECT_EQ(turns, static_cast<int>(std::ceil((kPi / 2 - 0.1) / (0.16 / kSeparation * kDt))));
  EXPECT_LE(std::abs(wrap_angle(b.pose.heading_rad - kPi / 2)), 0.1);
  EXPECT_NEAR(b.pose.position.norm(), 0.01, 1e-12);  // turning in place did not move it
  const int ticks = b.run();
  ASSERT_GT(ticks, 0);
  EXPECT_LE(distance(b.pose.position, {0, 1}), 0.05);
  EXPECT_GT(distance(b.pose.position, {0, 1}), 0.04);  // stops as soon as it is within reach
  // 0.94 m at 0.01 m a tick, and a few ticks correcting the heading (within 0.1 rad of north).
  EXPECT_GE(ticks, 94);
  EXPECT_LE(ticks, 102);
  const RobotCommand halt = b.tick();
  EXPECT_EQ(halt.left_mps, 0.0);
  EXPECT_EQ(halt.right_mps, 0.0);
}

TEST(Navigation, TurnsTheShorterWay) {
  for (double target_heading : {-2.0, -0.5, 0.5, 2.0, 3.1}) {
    Bot b({1, 1}, 0.3);
    b.nav.go_to(b.pose.position + 2.0 * unit(target_heading), b.observe());
    const RobotCommand c = b.tick();
    const double e = wrap_angle(target_heading - 0.3);
    EXPECT_TRUE(e > 0 ? turning_left(c) : turning_right(c)) << target_heading;
  }
  // Straight behind: an error of -pi, to the right.
  Bot b({0, 0}, 0.0);
  b.nav.go_to({-1, 0}, b.observe());
  EXPECT_TRUE(turning_right(b.tick()));
}

TEST(Navigation, DrivesWhenTheHeadingIsWithinTheTolerance) {
  // The heading test without trigonometry agrees with the angle it stands for.
  for (double h = -3.1; h < 3.2; h += 0.37) {
    for (double e = -0.3; e <= 0.3; e += 0.013) {
      Bot b({0.5, -0.5}, h);
      b.nav.go_to(b.pose.position + 1.0 * unit(h + e), b.observe());
      const RobotCommand c = b.tick();
      if (std::abs(e) < 0.0999) {
        EXPECT_TRUE(driving(c)) << h << " " << e;
      } else if (std::abs(e) > 0.1001) {
        EXPECT_FALSE(driving(c)) << h << " " << e;
      }
    }
  }
}

TEST(Navigation, CollinearWaypointsCostNoTurning) {
  Bot b({0, 0}, 0.0);
  int ticks = 0;
  for (int k = 1; k <= 20; ++k) {
    b.nav.go_to({0.16 * k, 0}, b.observe());
    for (;;) {
      const RobotObservation o = b.observe();
      const RobotCommand c = b.nav.step(o);
      if (b.nav.arrived()) break;  // the caller hands over the next waypoint in the same tick
      EXPECT_TRUE(driving(c));
      b.pose = drive(b.pose, {c.left_mps, c.right_mps}, kSeparation, kDt);
      ++ticks;
    }
  }
  EXPECT_EQ(b.pose.heading_rad, 0.0);
  EXPECT_NEAR(ticks * 0.01, 0.16 * 20 - 0.05, 0.011);  // full speed all the way
}

TEST(Navigation, TurnToReachesTheHeading) {
  Bot b({0, 0}, 0.0);
  b.nav.turn_to(kPi);
  ASSERT_GT(b.run(), 0);
  EXPECT_LE(std::abs(wrap_angle(b.pose.heading_rad - kPi)), 0.1);
  EXPECT_LT(b.pose.position.norm(), 1e-12);
}

TEST(Navigation, TargetOutsideTheAreaIsTurnedRightUntilInside) {
  Bot b({4.0, 0}, 0.0);
  b.nav.go_to({6.0, 0}, b.observe());  // 2 m east, beyond +/-4.915
  const Vec2 t = b.nav.target();
  EXPECT_LE(std::abs(t.x), 4.915);
  EXPECT_LE(std::abs(t.y), 4.915);
  EXPECT_NEAR(distance(t, b.pose.position), 2.0, 1e-12);
  // The first right turn of 37.5 degrees that lands inside: two turns (x = 4 + 2 cos 75 deg).
  EXPECT_NEAR(bearing(b.pose.position, t), -2 * 37.5 * kPi / 180, 1e-12);
  // A target inside is kept as it is.
  b.nav.go_to({4.9, -4.9}, b.observe());
  EXPECT_EQ(b.nav.target(), (Vec2{4.9, -4.9}));
}

TEST(Navigation, NearestAvoidsAnObstacleAheadThenCarriesOn) {
  Bot b({0, 0}, 0.0, Avoidance::nearest);
  b.nav.go_to({2, 0}, b.observe());
  RobotObservation o = b.observe();
  o.obstacle_gap_m = 0.05;
  o.obstacle_direction = unit(0.2);  // ahead, a little to the left: turn right
  RobotCommand c = b.tick(o);
  EXPECT_TRUE(b.nav.avoiding());
  EXPECT_TRUE(turning_right(c));
  while (turning_right(c = b.tick())) {
  }
  const double turned = -b.pose.heading_rad;
  EXPECT_NEAR(turned, 37.5 * kPi / 180 + 0.2, 0.1);
  // Drives 0.08 m away, then heads for the target again.
  const Vec2 from = b.pose.position;
  while (b.nav.avoiding()) {
    EXPECT_TRUE(driving(c));
    c = b.tick();
  }
  EXPECT_NEAR(distance(b.pose.position, from), 0.08, 0.011);
  EXPECT_TRUE(turning_left(c));  // back toward the target
  ASSERT_GT(b.run(), 0);
  EXPECT_LE(distance(b.pose.position, {2, 0}), 0.05);
}

TEST(Navigation, NearestIgnoresObstaclesBesideOrBeyondTheTarget) {
  Bot b({0, 0}, 0.0, Avoidance::nearest);
  b.nav.go_to({1, 0}, b.observe());
  RobotObservation o = b.observe();
  o.obstacle_gap_m = 0.02;
  o.obstacle_direction = unit(1.0);  // beside, outside the 37.5 degree cone
  EXPECT_TRUE(driving(b.nav.step(o)));
  EXPECT_FALSE(b.nav.avoiding());
  Bot near({0, 0}, 0.0, Avoidance::nearest);
  near.nav.go_to({0.06, 0}, near.observe());
  o = near.observe();
  o.obstacle_gap_m = 0.08;  // straight ahead, but beyond the target (a wall behind it)
  o.obstacle_direction = {1.0, 0.0};
  EXPECT_TRUE(driving(near.nav.step(o)));
  EXPECT_FALSE(near.nav.avoiding());
}

// The originals' avoidance (SPEC 3): the resultant of the 24 rays within 37.5 degrees of ahead
// interrupts the move; the robot turns away and drives open-loop for 0.08 m's worth of ticks.
TEST(Navigation, RaysAvoidWhenTheResultantPointsAheadThenDriveOpenLoop) {
  Bot b({0, 0}, 0.0);
  b.nav.go_to({2, 0}, b.observe());
  RobotObservation o = b.observe();
  o.proximity_resultant = o.proximity_robots = 0.5 * unit(0.2);  // ahead, a little to the left
  RobotCommand c = b.tick(o);
  EXPECT_TRUE(b.nav.avoiding());
  EXPECT_TRUE(turning_right(c));
  while (turning_right(c = b.tick())) {
  }
  EXPECT_NEAR(-b.pose.heading_rad, 37.5 * kPi / 180 + 0.2, 0.1);
  // Eight ticks of driving (0.08 m at 0.01 m a tick) whether or not the robot moves: the
  // position is held still here, as if blocked.
  int drove = 0;
  const RobotPose held = b.pose;
  while (b.nav.avoiding() && drove < 100) {
    EXPECT_TRUE(driving(c));
    ++drove;
    b.pose = held;
    c = b.tick();
  }
  EXPECT_EQ(drove, b.params.avoid_drive_ticks);
  EXPECT_EQ(b.params.avoid_drive_ticks, 8);
  EXPECT_TRUE(turning_left(c));  // back toward the target
}

TEST(Navigation, RaysIgnoreAResultantBesideTheWay) {
  Bot b({0, 0}, 0.0);
  b.nav.go_to({1, 0}, b.observe());
  RobotObservation o = b.observe();
  o.proximity_resultant = o.proximity_robots = 0.8 * unit(0.7);  // outside the 37.5 degree cone
  EXPECT_TRUE(driving(b.nav.step(o)));
  EXPECT_FALSE(b.nav.avoiding());
}

TEST(Navigation, RaysIgnoreTheWallNextToTheTarget) {
  const Vec2 target{4.9, 0.0};  // on the foraging area's edge, the wall 0.1 m beyond
  Bot b({4.8, 0}, 0.0);
  b.nav.go_to(target, b.observe());
  RobotObservation o = b.observe();
  o.proximity_resultant = {0.7, 0.0};  // the wall, straight ahead
  EXPECT_TRUE(driving(b.nav.step(o)));
  EXPECT_FALSE(b.nav.avoiding());
  o.proximity_robots = {0.3, 0.0};  // a robot in the way counts
  o.proximity_resultant = {1.0, 0.0};
  b.nav.step(o);
  EXPECT_TRUE(b.nav.avoiding());
}

}  // namespace
}  // namespace forage
