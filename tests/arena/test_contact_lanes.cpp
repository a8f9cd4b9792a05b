// The motor-held contacts of a lockstep batch cut in lanes across its worlds (settle_batch,
// arena/contact_lanes.hpp) give every world's poses as its own engine's settle() does, bit for
// bit, at every SIMD level.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "arena/contact_lanes.hpp"
#include "arena/physics.hpp"
#include "common/rng.hpp"
#include "tests/simd_levels.hpp"

namespace forage {
namespace {

// One world's tick after its arcs: where its robots started and where the arcs took them.
struct Tick {
  std::vector<RobotPose> start, moved;
};

// Robots on a grid just apart, each moved up to a tick's worth of wheel speed (some much
// farther, so that cuts disagree and wedges end in the fallback); robot 1 moves into robot 0,
// parked, so that every crowd has a contact.
Tick crowd(const WorldConfig& c, int robots, Rng& rng) {
  Tick t;
  const double spacing = 2 * c.robot_radius_m + 0.002, step = c.max_wheel_speed_mps * c.dt_s();
  const int side = 6;
  for (int k = 0; k < robots; ++k) {
    const Vec2 at{-2.0 + spacing * (k % side), 1.0 + spacing * (k / side)};
    t.start.push_back(RobotPose::at(at, rng.uniform(-kPi, kPi)));
    const double reach = k % 7 == 0 ? 4 * step : step;
    Vec2 move{rng.uniform(-reach, reach), rng.uniform(-reach, reach)};
    if (k < 2) move = {k == 0 ? 0.0 : -0.007, 0.0};
    t.moved.push_back(RobotPose::at(at + move, 0.0));
  }
  return t;
}

// The rare paths: centres made to coincide (from distinct starts, and from one start), a pair
// moving apart while overlapping (neither moves toward the other), and a cut that would push a
// robot through a wall (the only kind whose clamp survives the fallback: by less than the slop).
Tick corner_cases(const WorldConfig& c) {
  const double wall = c.arena_half_m - c.robot_radius_m;
  Tick t;
  auto add = [&](Vec2 start, Vec2 moved) {
    t.start.push_back(RobotPose::at(start, 0.0));
    t.moved.push_back(RobotPose::at(moved, 0.0));
  };
  add({0.0, 0.0}, {0.1, 0.0});  // coincident now, from starts 0.2 m apart
  add({0.2, 0.0}, {0.1, 0.0});
  add({0.0, 2.0}, {0.01, 2.0});  // coincident now, from the same start
  add({0.0, 2.0}, {0.01, 2.0});
  add({-2.0, -2.0}, {-2.05, -2.0});  // overlapping and moving apart
  add({-1.9, -2.0}, {-1.85, -2.0});
  // Along the north wall into a parked robot 1e-4 rad off the line: cut back 1 micron into the
  // wall, held at it, and left touching within the slop.
  const double contact = 2 * c.robot_radius_m, off = (contact - 0.01) * 1e-4;
  add({0.0, wall}, {0.02, wall});
  add({0.02 + contact - 0.01, wall - off}, {0.02 + contact - 0.01, wall - off});
  return t;
}

NeighbourLists lists_at(const WorldConfig& c, const std::vector<RobotPose>& poses) {
  std::vector<Vec2> points;
  for (const RobotPose& p : poses) points.push_back(p.position);
  const double half = contact_reach_m(c);
  NeighbourLists near;
  near.build_by_pairs(GridGeometry(c.arena_half_m, 2 * half), points, half);
  return near;
}

// Worlds of crowds of 2 to 30, one with no contact, and the corner cases: each world settled by
// its own engine, and all of them as one batch. 16 worlds with contacts fill whole vectors at
// every level, so all are cut in lanes; of 17, the one with the fewest contacts is left to its
// own engine.
void expect_batch_settles_as_alone(std::size_t worlds_with_contacts) {
  const WorldConfig c;
  Rng rng(11);
  std::vector<Tick> ticks;
  ticks.push_back(corner_cases(c));
  ticks.push_back(Tick{{RobotPose::at({3.0, 3.0}, 0.0)}, {RobotPose::at({3.01, 3.0}, 0.0)}});
  const int sizes[] = {30, 2, 9, 30, 17, 5, 30, 24, 12};
  for (std::size_t w = 1; w < worlds_with_contacts; ++w)
    ticks.push_back(crowd(c, sizes[w % 9], rng));
  std::vector<NeighbourLists> near;
  for (const Tick& t : ticks) near.push_back(lists_at(c, t.start));
  at_every_simd_level([&] {
    std::vector<std::unique_ptr<PhysicsEngine>> alone, batch;
    std::vector<std::vector<RobotPose>> alone_poses, batch_poses;
    for (const Tick& t : ticks) {
      for (auto* engines : {&alone, &batch}) {
        engines->push_back(make_kinematic_engine(c));
        engines->back()->remember_starts(t.start);
      }
      alone_poses.push_back(t.moved);
      batch_poses.push_back(t.moved);
    }
    std::vector<SettleJob> jobs;
    for (std::size_t w = 0; w < ticks.size(); ++w) {
      alone[w]->settle(alone_poses[w], near[w]);
      jobs.push_back({batch[w].get(), &batch_poses[w], &near[w]});
    }
    SettleBatchScratch scratch;
    settle_batch(jobs, scratch);
    int moved = 0;
    for (std::size_t w = 0; w < ticks.size(); ++w) {
      for (std::size_t i = 0; i < ticks[w].moved.size(); ++i) {
        SCOPED_TRACE(::testing::Message() << "world " << w << ", robot " << i);
        const Vec2 want = alone_poses[w][i].position, got = batch_poses[w][i].position;
        EXPECT_TRUE(same_bits(want, got))
            << want.x << " " << want.y << " / " << got.x << " " << got.y;
        moved += !same_bits(want, ticks[w].moved[i].position);
      }
    }
    EXPECT_GT(moved, 100) << "too few robots were cut back for the check to mean much";
  });
}

TEST(ContactLanes, SettleABatchOfWholeVectorsAsEachEngineAloneAtEverySimdLevel) {
  expect_batch_settles_as_alone(16);
}

TEST(ContactLanes, SettleTheWorldsLeftOverAsEachEngineAloneAtEverySimdLevel) {
  expect_batch_settles_as_alone(17);
}

}  // namespace
}  // namespace forage
