#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "common/rng.hpp"

#include "arena/sensor_lanes.hpp"
#include "arena/world.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

using testing::scripted_world;

RobotObservation observe_robot(World& w, int i, unsigned sensors = kSenseAll | kSenseObstacle) {
  std::vector<RobotObservation> obs(w.robot_count());
  StepContext context(w);
  w.observe(sensors, obs, context);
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

TEST(Sensors, ProximityRaysSeeRobotsAndWalls) {
  const WorldConfig c;
  // B 0.2 m straight ahead: ray 0 meets it 0.03 m from the body, reading 0.7. The rays at
  // +/-15 degrees meet it too, a little farther, so the sum points straight ahead.
  auto w = scripted_world(c, {}, {RobotPose::at({0, 0}, 0), RobotPose::at({0.2, 0}, 1)});
  auto o = observe_robot(*w, 0, kSenseProximity);
  EXPECT_GT(o.proximity_robots.x, 0.7);
  EXPECT_NEAR(o.proximity_robots.y, 0.0, 1e-12);
  EXPECT_EQ(o.proximity_resultant.x, o.proximity_robots.x);
  EXPECT_EQ(o.proximity_resultant.y, o.proximity_robots.y);
  // Alone, facing north 0.1 m from the east wall: the wall is to the right, in the resultant
  // only; ray 18 (straight right) reads 1 - 0.015 / 0.1.
  auto side = scripted_world(c, {}, {RobotPose::at({4.9, 0}, kPi / 2)});
  o = observe_robot(*side, 0, kSenseProximity);
  EXPECT_EQ(o.proximity_robots.x, 0.0);
  EXPECT_EQ(o.proximity_robots.y, 0.0);
  EXPECT_LT(o.proximity_resultant.y, -0.85);
  EXPECT_NEAR(o.proximity_resultant.x, 0.0, 1e-12);
  // Nothing within reach: both sums are zero.
  auto alone = scripted_world(c, {}, {RobotPose::at({1, 1}, 0.3), RobotPose::at({1.4, 1}, 0)});
  o = observe_robot(*alone, 0, kSenseProximity);
  EXPECT_EQ(o.proximity_resultant.x, 0.0);
  EXPECT_EQ(o.proximity_robots.y, 0.0);
}

// The rays as plainly as the SPEC puts them: every ray against every robot in sight and every
// wall. The sensor skips what cannot be seen (walls out of reach, rays with nothing on them);
// skipping must not change a bit.
struct PlainRays {
  Vec2 resultant, robots;
};
PlainRays plain_rays(const WorldConfig& c, const std::vector<RobotPose>& poses, int i) {
  const double r = c.robot_radius_m, reach = c.range_reach_m, h = c.arena_half_m;
  const RobotPose& me = poses[i];
  const Vec2 f = me.facing, p = me.position;
  PlainRays out{{0.0, 0.0}, {0.0, 0.0}};
  for (int k = 0; k < kProximityRays; ++k) {
    const Vec2 u = unit(2 * kPi * k / kProximityRays);
    double robot = reach;
    for (int j = 0; j < static_cast<int>(poses.size()); ++j) {
      const Vec2 d = poses[j].position - p;
      if (j == i || d.norm2() >= c.range_sight_m() * c.range_sight_m()) continue;
      const Vec2 rel{d.x * f.x + d.y * f.y, f.x * d.y - f.y * d.x};
      const double along = u.x * rel.x + u.y * rel.y, across = u.x * rel.y - u.y * rel.x;
      if (along > 0 && std::abs(across) < r) {
        const double chord = std::sqrt(std::max(0.0, r * r - across * across));
        robot = std::min(robot, std::max(0.0, along - chord - r));
      }
    }
    const Vec2 w{f.x * u.x - f.y * u.y, f.x * u.y + f.y * u.x};
    double t = std::numeric_limits<double>::infinity();
    if (w.x > 0) t = std::min(t, (h - p.x) / w.x);
    if (w.x < 0) t = std::min(t, (-h - p.x) / w.x);
    if (w.y > 0) t = std::min(t, (h - p.y) / w.y);
    if (w.y < 0) t = std::min(t, (-h - p.y) / w.y);
    const double wall = t - r < reach ? std::max(0.0, t - r) : reach;
    const double gap = std::min(robot, wall);
    if (gap < reach) out.resultant = out.resultant + (1.0 - gap / reach) * u;
    if (robot < reach) out.robots = out.robots + (1.0 - robot / reach) * u;
  }
  return out;
}

// `count` robots apart from each other, within 0.3 m of `centre` along each axis (inside the
// walls), with random headings.
std::vector<RobotPose> crowd_around(const WorldConfig& c, Vec2 centre, int count, Rng& rng) {
  const double edge = c.arena_half_m - c.robot_radius_m;
  std::vector<RobotPose> poses;
  while (static_cast<int>(poses.size()) < count) {
    const Vec2 q{std::clamp(centre.x + rng.uniform(-0.3, 0.3), -edge, edge),
                 std::clamp(centre.y + rng.uniform(-0.3, 0.3), -edge, edge)};
    const bool apart = std::all_of(poses.begin(), poses.end(), [&](const RobotPose& o) {
      return distance2(o.position, q) >= 4 * c.robot_radius_m * c.robot_radius_m;
    });
    if (apart) poses.push_back(RobotPose::at(q, rng.uniform(-kPi, kPi)));
  }
  return poses;
}

TEST(Sensors, ProximityRaysAreThePlainRaysBitForBit) {
  const WorldConfig c;
  Rng rng(20261222);
  const double edge = c.arena_half_m - c.robot_radius_m;
  int walls_seen = 0, robots_seen = 0;
  for (int layout = 0; layout < 400; ++layout) {
    // Five robots crowded around a random point, a third of the time in a corner and
    // a third against a wall, so that rays meet robots, walls and both.
    const int kind = layout % 3;
    Vec2 centre{rng.uniform(-4.5, 4.5), rng.uniform(-4.5, 4.5)};
    if (kind > 0) centre.x = edge - 0.2;
    if (kind > 1) centre.y = -(edge - 0.2);
    const std::vector<RobotPose> poses = crowd_around(c, centre, 5, rng);
    auto w = scripted_world(c, {}, poses);
    for (int i = 0; i < 5; ++i) {
      const RobotObservation o = observe_robot(*w, i, kSenseProximity);
      const PlainRays want = plain_rays(c, poses, i);
      EXPECT_EQ(o.proximity_resultant.x, want.resultant.x) << layout << " " << i;
      EXPECT_EQ(o.proximity_resultant.y, want.resultant.y) << layout << " " << i;
      EXPECT_EQ(o.proximity_robots.x, want.robots.x) << layout << " " << i;
      EXPECT_EQ(o.proximity_robots.y, want.robots.y) << layout << " " << i;
      walls_seen += want.resultant.x != want.robots.x || want.resultant.y != want.robots.y;
      robots_seen += want.robots.x != 0.0 || want.robots.y != 0.0;
    }
  }
  EXPECT_GT(walls_seen, 200);  // the layouts exercise both kinds of obstacle
  EXPECT_GT(robots_seen, 500);
}

// A range sector's reading of its least gap (SPEC 2).
float plain_sector_reading(double gap, double reach) {
  return static_cast<float>(gap < reach ? 1.0 - gap / reach : 0.0);
}

// The range sectors' view of the walls as plainly as the SPEC puts it: every wall along every
// sector's nearest ray, with its cosine (testing::spec_wall_gap). The sensor finds the cosines
// as the components of the sectors' edge rays, in double lanes: a reading at most one float32
// step away (where the two roundings of a gap fall either side of a float).
std::array<float, 4> plain_wall_sectors(const WorldConfig& c, const RobotPose& pose) {
  std::array<float, 4> out{};
  for (int s = 0; s < 4; ++s) {
    out[s] = plain_sector_reading(testing::spec_wall_gap(c, pose, s), c.range_reach_m);
  }
  return out;
}

TEST(Sensors, RangeSectorsSeeWallsAsThePlainRays) {
  const WorldConfig c;
  Rng rng(122);
  const double edge = c.arena_half_m - c.robot_radius_m;
  int seen = 0;
  for (int n = 0; n < 4000; ++n) {
    // Within 0.2 m of the east wall, a third of the time in the north-east corner.
    const double x = edge - rng.uniform(0.0, 0.2);
    const double y = n % 3 == 0 ? edge - rng.uniform(0.0, 0.2) : rng.uniform(-4.0, 4.0);
    const RobotPose pose = RobotPose::at({x, y}, rng.uniform(-kPi, kPi));
    auto w = scripted_world(c, {}, {pose});
    const RobotObservation o = observe_robot(*w, 0, kSenseRange);
    const std::array<float, 4> want = plain_wall_sectors(c, pose);
    for (int s = 0; s < 4; ++s) {
      EXPECT_NEAR(o.inputs[kInRangeFront + s], want[s], 6e-8) << n << " " << s;
      seen += want[s] > 0.0f;
    }
  }
  EXPECT_GT(seen, 4000);  // most robots see a wall in one sector or more
}

// The range sectors' view of other robots as plainly as the SPEC puts it: each sector reads the
// least gap of the robots in sight whose centre lies in it. The sensor takes every robot into
// all four minima through a select; that must not change a bit.
// `crowded` counts the sectors with two robots or more in sight.
std::array<float, 4> plain_robot_sectors(const WorldConfig& c, const std::vector<RobotPose>& poses,
                                         int i, int& crowded) {
  const double r = c.robot_radius_m, reach = c.range_reach_m, seen = c.range_sight_m();
  const RobotPose& me = poses[i];
  double gap[4] = {reach, reach, reach, reach};
  int in_sight[4] = {0, 0, 0, 0};
  for (std::size_t j = 0; j < poses.size(); ++j) {
    if (static_cast<int>(j) == i) continue;
    const Vec2 d = poses[j].position - me.position;
    const double d2 = d.norm2();
    if (d2 >= seen * seen) continue;
    const double ahead = d.x * me.facing.x + d.y * me.facing.y;
    const double left = me.facing.x * d.y - me.facing.y * d.x;
    const int s = ahead >= std::abs(left) ? 0 : (-ahead > std::abs(left) ? 2 : (left > 0 ? 1 : 3));
    gap[s] = std::min(gap[s], std::max(0.0, std::sqrt(d2) - 2 * r));
    crowded += ++in_sight[s] == 2;
  }
  std::array<float, 4> out{};
  for (int s = 0; s < 4; ++s) out[s] = plain_sector_reading(gap[s], reach);
  return out;
}

TEST(Sensors, RangeSectorsSeeRobotsAsThePlainMinimumBitForBit) {
  const WorldConfig c;
  Rng rng(20261222);
  int seen = 0, crowded = 0;
  for (int layout = 0; layout < 400; ++layout) {
    // Eight robots crowded around a point away from the walls, so that a sector sees
    // no robot, one, or several.
    const Vec2 centre{rng.uniform(-4.0, 4.0), rng.uniform(-4.0, 4.0)};
    const std::vector<RobotPose> poses = crowd_around(c, centre, 8, rng);
    auto w = scripted_world(c, {}, poses);
    for (int i = 0; i < 8; ++i) {
      const RobotObservation o = observe_robot(*w, i, kSenseRange);
      const std::array<float, 4> want = plain_robot_sectors(c, poses, i, crowded);
      for (int s = 0; s < 4; ++s) {
        EXPECT_EQ(o.inputs[kInRangeFront + s], want[s]) << layout << " " << i << " " << s;
        seen += want[s] > 0.0f;
      }
    }
  }
  EXPECT_GT(seen, 4000);    // sectors see robots
  EXPECT_GT(crowded, 500);  // and often more than one, whose least gap is the reading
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
