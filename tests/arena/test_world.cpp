#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "arena/pheromones.hpp"
#include "arena/world.hpp"
#include "common/rng.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

using testing::scripted_world;

const RobotCommand kStop{};

TEST(World, PickupDeliveryAndFitness) {
  const WorldConfig c;
  // A seed 1 m east of the nest; the robot drives west from just beyond it.
  auto w = scripted_world(c, {{1.0, 0.0}}, {RobotPose::at({1.05, 0.0}, kPi)});
  StepContext context(*w);
  std::vector<RobotCommand> west{{0.16, 0.16, LayPheromone::no, {}}};
  w->step(west, context);  // within 0.09 m: picked up during the first tick
  EXPECT_EQ(w->pickups(), 1);
  EXPECT_EQ(w->carried_seed(0), 0);
  EXPECT_EQ(w->seed_state(0), SeedState::carried);
  EXPECT_EQ(w->fitness(), 1.0);
  EXPECT_FALSE(w->all_delivered());
  int ticks = 1;
  while (w->deliveries() == 0 && ticks < 16 * 20) {
    w->step(west, context);
    ++ticks;
    ASSERT_TRUE(w->conservation_holds());
  }
  EXPECT_EQ(w->deliveries(), 1);
  // Delivered once the centre is inside the 0.25 m nest: 1.05 - 0.25 = 0.80 m at 0.01 m/tick.
  EXPECT_EQ(ticks, 80);
  EXPECT_EQ(w->last_delivery_tick(), 80);
  EXPECT_EQ(w->fitness(), 3.0);
  EXPECT_TRUE(w->all_delivered());
  EXPECT_EQ(w->carried_seed(0), -1);
}

TEST(World, PicksTheNearestSeedAndAtMostOne) {
  const WorldConfig c;
  auto w =
      scripted_world(c, {{2.0, 2.0}, {2.04, 2.0}, {2.08, 2.0}}, {RobotPose::at({2.05, 2.0}, 0)});
  StepContext context(*w);
  std::vector<RobotCommand> stop{kStop};
  w->step(stop, context);
  EXPECT_EQ(w->carried_seed(0), 1);
  EXPECT_EQ(w->pickups(), 1);
  w->step(stop, context);
  EXPECT_EQ(w->pickups(), 1);
}

TEST(World, AnySeedWithinAgreesWithTheCount) {
  const WorldConfig c;
  Rng rng(4);
  std::vector<Vec2> seeds;
  for (int i = 0; i < 300; ++i) seeds.push_back({rng.uniform(-1, 1), rng.uniform(-1, 1)});
  auto w = scripted_world(c, seeds, {RobotPose::at({3, 3}, 0)});
  int hits = 0;
  for (int q = 0; q < 3000; ++q) {
    const Vec2 p{rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2)};
    const double radius = q % 2 ? 0.09 : 0.03;
    const bool any = w->count_seeds_on_ground_within(p, radius) > 0;
    EXPECT_EQ(w->any_seed_on_ground_within(p, radius), any) << q;
    hits += any;
  }
  EXPECT_GT(hits, 300);
  EXPECT_LT(hits, 2700);
}

TEST(World, SeedJustOutOfReachIsNotPickedUp) {
  const WorldConfig c;
  auto w = scripted_world(c, {{2.0, 2.0}}, {RobotPose::at({2.0901, 2.0}, 0)});
  StepContext context(*w);
  std::vector<RobotCommand> stop{kStop};
  w->step(stop, context);
  EXPECT_EQ(w->pickups(), 0);
}

TEST(World, ConservationHoldsThroughAWholeTrial) {
  const WorldConfig c;
  WorldSetup s;
  s.config = &c;
  s.distribution = &c.distribution("clustered");
  s.robots = 10;
  s.trial_seed = 42;
  World w(s);
  StepContext context(w);
  Rng rng(1);
  std::vector<RobotCommand> cmd(10);
  for (int t = 0; t < 16 * 300; ++t) {
    for (auto& k : cmd)
      k = {rng.uniform(-0.16, 0.16), rng.uniform(-0.16, 0.16), LayPheromone::no, {}};
    w.step(cmd, context);
    ASSERT_TRUE(w.conservation_holds());
  }
  EXPECT_EQ(w.seed_count(), 256);
}

// A context's seed-free zones hold for its own world only: another world's is refused.
TEST(World, RefusesAnotherWorldsStepContext) {
  const WorldConfig c;
  auto w = scripted_world(c, {}, {RobotPose::at({1, 1}, 0)});
  auto v = scripted_world(c, {}, {RobotPose::at({1, 1}, 0)});
  StepContext v_context(*v);
  std::vector<RobotObservation> obs(1);
  EXPECT_THROW(w->observe(kSenseAll, obs, v_context), std::logic_error);
  EXPECT_THROW(w->step(std::vector{kStop}, v_context), std::logic_error);
}

TEST(World, NonFiniteWheelSpeedsStopTheRobot) {
  const WorldConfig c;
  auto w = scripted_world(c, {}, {RobotPose::at({0.5, 0.5}, 0)});
  StepContext context(*w);
  std::vector<RobotCommand> bad{{NAN, INFINITY, LayPheromone::at_point, {NAN, 0}}};
  w->step(bad, context);
  EXPECT_EQ(w->poses()[0].position, (Vec2{0.5, 0.5}));
  EXPECT_EQ(w->pheromones().size(), 0u);
}

TEST(Pheromones, LayingHereRespectsTheClearance) {
  const WorldConfig c;
  auto w = scripted_world(c, {}, {RobotPose::at({1, 1}, 0)});
  StepContext context(*w);
  std::vector<RobotCommand> lay{{0.16, 0.16, LayPheromone::here, {}}};
  for (int t = 0; t < 10; ++t) w->step(lay, context);  // 0.1 m of driving
  // Laid at x = 1.00 and 1.06: at 1.05 the first marker is still within 0.05 m.
  EXPECT_EQ(w->pheromones().size(), 2u);
  std::vector<RobotCommand> at{{0, 0, LayPheromone::at_point, {3, 3}}};
  w->step(at, context);
  w->step(at, context);  // at_point ignores the clearance (CPFA marks remembered sites)
  EXPECT_EQ(w->pheromones().size(), 4u);
}

// SPEC 1: a robot laying "here" resets every marker within 0.09 m to weight 1 (the original
// NeatFA code), so a used trail outlives the 181 s lifetime; markers farther away, and markers
// laid at a point (CPFA's), age on.
TEST(Pheromones, LayingHereReinforcesMarkersWithinTheRefreshRadius) {
  const WorldConfig c;
  auto w = scripted_world(c, {}, {RobotPose::at({1, 1}, 0)});
  StepContext context(*w);
  const std::vector<RobotCommand> stop{kStop};
  const std::vector<RobotCommand> at{{0, 0, LayPheromone::at_point, {1.08, 1}}};
  const std::vector<RobotCommand> far{{0, 0, LayPheromone::at_point, {1.2, 1}}};
  const std::vector<RobotCommand> here{{0, 0, LayPheromone::here, {}}};
  w->step(at, context);   // 0.08 m from the robot: refreshed
  w->step(far, context);  // 0.2 m away: not
  const int64_t life = w->pheromones().lifetime_ticks();
  for (int64_t t = 0; t < life - 10; ++t) w->step(stop, context);
  w->step(here, context);  // refreshes the marker 0.08 m away; none within 0.05 m: lays one too
  const auto& f = w->pheromones();
  auto weight_at = [&](Vec2 p) {
    double best = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
      if (distance(f.position(k), p) < 1e-12) best = std::max(best, f.weight(k, w->tick()));
    }
    return best;
  };
  EXPECT_NEAR(weight_at({1.08, 1}), std::exp(-c.pheromone_decay_per_s / 16), 1e-12);  // a tick on
  EXPECT_LT(weight_at({1.2, 1}), 0.01);
  for (int t = 0; t < 20; ++t) w->step(stop, context);
  // The far one expired at its lifetime; the refreshed one lives on, found by look-ups.
  EXPECT_EQ(weight_at({1.2, 1}), 0.0);
  EXPECT_GT(weight_at({1.08, 1}), 0.9);
  EXPECT_TRUE(f.any_within({1.08, 1.01}, 0.02));
  EXPECT_FALSE(f.any_within({1.2, 1.01}, 0.02));
  // Without reinforcement it would have expired with the other.
  WorldConfig off;
  off.pheromone_reinforcement = false;
  auto v = scripted_world(off, {}, {RobotPose::at({1, 1}, 0)});
  StepContext v_context(*v);
  v->step(at, v_context);
  for (int64_t t = 0; t < life - 10; ++t) v->step(stop, v_context);
  v->step(here, v_context);
  for (int t = 0; t < 20; ++t) v->step(stop, v_context);
  EXPECT_FALSE(v->pheromones().any_within({1.08, 1.01}, 0.02));
}

// A refresh resets the marker's birth in place; at the end of the life it was queued with, the
// marker is queued again (a new serial) with the birth of its last refresh instead of expiring.
TEST(Pheromones, ARefreshedMarkerIsRequeuedAtTheEndOfItsQueuedLife) {
  PheromoneField f(5.0, 0.0382, 0.001, 16);
  f.lay({1, 1}, 0);
  f.lay({3, 3}, 0);
  EXPECT_EQ(f.refresh_within({1.05, 1}, 0.09, 100).renewed, 1);
  EXPECT_EQ(f.refresh_within({1.05, 1}, 0.09, 100).renewed, 0);  // already weight 1 this tick
  EXPECT_EQ(f.size(), 2u);
  EXPECT_EQ(f.weight(0, 100), 1.0);
  const int64_t life = f.lifetime_ticks();
  f.expire(life);  // (3, 3) expires; (1, 1) is requeued with its birth of tick 100
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f.position(0), (Vec2{1, 1}));
  EXPECT_EQ(f.birth_tick(0), 100);
  EXPECT_EQ(f.serial(0), 2);
  EXPECT_TRUE(f.any_within({1, 1}, 0.01));
  EXPECT_FALSE(f.any_within({3, 3}, 0.01));
  f.expire(100 + life - 1);
  EXPECT_EQ(f.size(), 1u);
  f.expire(100 + life);  // dead by its birth, though queued until its queued life ends
  EXPECT_FALSE(f.alive(0));
  EXPECT_FALSE(f.any_within({1, 1}, 0.01));
  EXPECT_EQ(f.refresh_within({1, 1}, 0.09, 100 + life).renewed, 0);  // the dead are not revived
  f.expire(2 * life);
  EXPECT_EQ(f.size(), 0u);
}

// The laying rule asks the refresh's pass whether a marker lies within the clearance: the
// answer must be any_within's, with live, dead and just-refreshed markers about.
TEST(Pheromones, ARefreshSeesTheMarkersWithinTheClearanceAsAnyWithinDoes) {
  PheromoneField f(5.0, 0.0382, 0.001, 16);
  const int64_t life = f.lifetime_ticks();
  Rng rng(3);
  int64_t tick = 0;
  int near = 0, probes = 0;
  for (; tick < 3 * life; tick += 7) {
    f.expire(tick);
    f.lay({rng.uniform(0.5, 1.5), rng.uniform(0.5, 1.5)}, tick);
    for (int k = 0; k < 3; ++k) {
      const Vec2 p{rng.uniform(0.4, 1.6), rng.uniform(0.4, 1.6)};
      const bool want = f.any_within(p, 0.05);
      EXPECT_EQ(f.refresh_within(p, 0.09, tick, 0.05).any_near, want) << "tick " << tick;
      near += want;
      ++probes;
    }
  }
  EXPECT_GT(near, probes / 10);  // both answers occur often
  EXPECT_LT(near, probes * 9 / 10);
  EXPECT_THROW(f.refresh_within({1, 1}, 0.05, tick, 0.09), std::logic_error);
}

// SPEC 1 pickup: a seed whose centre is within the pickup radius (0.09 m under `equal`) is
// taken, also one the robot drives onto; a robot whose command is not looking takes none.
TEST(Pickup, ASeedWithinTheRadiusIsTakenAndOneDrivenOnto) {
  const WorldConfig c;
  auto w = scripted_world(c, {{1.085, 1.0}}, {RobotPose::at({1, 1}, 0)});
  StepContext context(*w);
  w->step(std::vector{kStop}, context);
  EXPECT_EQ(w->pickups(), 1) << "a seed at 0.085 m";
  auto v = scripted_world(c, {{1.305, 1.0}}, {RobotPose::at({1, 1}, 0)});
  StepContext v_context(*v);
  const std::vector<RobotCommand> east{{0.16, 0.16, LayPheromone::no, {}}};
  int ticks = 0;
  while (v->pickups() == 0 && ticks < 100) {
    v->step(east, v_context);
    ++ticks;
  }
  EXPECT_EQ(v->pickups(), 1);
  EXPECT_EQ(ticks, 22);  // 0.305 - 0.09 = 0.215 m at 0.01 m a tick: inside on the 22nd
  auto u = scripted_world(c, {{1.095, 1.0}}, {RobotPose::at({1, 1}, 0)});
  StepContext u_context(*u);
  u->step(std::vector{kStop}, u_context);
  EXPECT_EQ(u->pickups(), 0) << "a seed at 0.095 m";
}

TEST(Pickup, RefusedWhileTheControllerIsNotLooking) {
  const WorldConfig c;
  auto w = scripted_world(c, {{1.05, 1.0}}, {RobotPose::at({1, 1}, 0)});
  StepContext context(*w);
  RobotCommand blind{};
  blind.looking = false;
  for (int t = 0; t < 50; ++t) w->step(std::vector{blind}, context);
  EXPECT_EQ(w->pickups(), 0);
  w->step(std::vector{kStop}, context);
  EXPECT_EQ(w->pickups(), 1);
}

TEST(Pickup, ASensingPeriodChecksOnlyOnItsTicks) {
  const WorldConfig c;
  static std::vector<Vec2> seeds{{1.305, 1.0}};
  static std::vector<RobotPose> poses{RobotPose::at({1, 1}, 0)};
  WorldSetup s;
  s.config = &c;
  s.seeds = &seeds;
  s.poses = &poses;
  s.sensing = {0.13, 8};  // CPFA under rules = originals: 0.13 m, every 8 ticks
  World w(s);
  StepContext context(w);
  const std::vector<RobotCommand> east{{0.16, 0.16, LayPheromone::no, {}}};
  int ticks = 0;
  while (w.pickups() == 0 && ticks < 100) {
    w.step(east, context);
    ++ticks;
  }
  // Within 0.13 m after 18 ticks (0.305 - 0.13 = 0.175 m), checked on the step of tick 24.
  EXPECT_EQ(ticks, 25);
}

TEST(StartPoses, TheGridIsCentredOnTheNestFacingEast) {
  WorldConfig c;
  c.start = StartLayout::grid;
  Rng rng(1);
  const auto poses = place_robots(c, 6, rng);  // three columns, two rows
  ASSERT_EQ(poses.size(), 6u);
  EXPECT_EQ(poses[0].position, (Vec2{-0.2, 0.1}));
  EXPECT_EQ(poses[5].position, (Vec2{0.2, -0.1}));
  for (const auto& p : poses) EXPECT_EQ(p.heading_rad, 0.0);
}

TEST(Pheromones, DecayAndExpiry) {
  // lambda = 0.0382 / s: weight exp(-lambda t); gone once <= 0.001, after ln(1000) / lambda s.
  PheromoneField f(5.0, 0.0382, 0.001, 16);
  f.lay({1, 1}, 0);
  f.lay({2, 2}, 160);
  EXPECT_NEAR(f.weight(0, 16 * 100), std::exp(-3.82), 1e-12);
  const int64_t life = static_cast<int64_t>(std::ceil(std::log(1000.0) / 0.0382 * 16));
  EXPECT_EQ(f.lifetime_ticks(), life);
  f.expire(life - 1);
  EXPECT_EQ(f.size(), 2u);
  EXPECT_TRUE(f.any_within({1.05, 1}, 0.1));
  f.expire(life);
  EXPECT_EQ(f.size(), 1u);
  EXPECT_FALSE(f.any_within({1.05, 1}, 0.1));
  EXPECT_TRUE(f.any_within({2, 2.09}, 0.1));
  EXPECT_EQ(f.serial(0), 1);
  EXPECT_LE(f.weight(0, 160 + life), 0.001);
}

TEST(Pheromones, ZeroDecayNeverExpires) {
  PheromoneField f(5.0, 0.0, 0.001, 16);
  f.lay({1, 1}, 0);
  f.expire(int64_t{1} << 40);
  EXPECT_EQ(f.size(), 1u);
  EXPECT_EQ(f.weight(0, 1000000), 1.0);
}

TEST(StartPoses, InsideTheStartSquareAndApart) {
  const WorldConfig c;
  for (int n : {1, 6, 30, 60}) {
    Rng rng(n);
    const auto poses = place_robots(c, n, rng);
    ASSERT_EQ(static_cast<int>(poses.size()), n);
    for (int i = 0; i < n; ++i) {
      EXPECT_LE(std::abs(poses[i].position.x), c.start_half_m);
      EXPECT_LE(std::abs(poses[i].position.y), c.start_half_m);
      for (int j = i + 1; j < n; ++j) {
        EXPECT_GE(distance(poses[i].position, poses[j].position), 2 * c.robot_radius_m);
      }
    }
  }
}

TEST(StartPoses, ALargeSwarmGetsALargerSquare) {
  const WorldConfig c;
  Rng rng(1);
  const auto poses = place_robots(c, 1000, rng);
  EXPECT_EQ(poses.size(), 1000u);
}

}  // namespace
}  // namespace forage
