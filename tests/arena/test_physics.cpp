#include <gtest/gtest.h>

#include <box2d/box2d.h>

#include <chrono>
#include <cmath>

#include "arena/world.hpp"
#include "common/rng.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

using testing::scripted_world;

class BothEngines : public ::testing::TestWithParam<PhysicsKind> {
 protected:
  // Box2D works in single precision.
  double tol() const { return GetParam() == PhysicsKind::box2d ? 2e-3 : 1e-9; }

  std::unique_ptr<World> one_robot(Vec2 at, double heading) {
    return scripted_world(config_, {}, {RobotPose::at(at, heading)}, GetParam());
  }

  void drive(World& w, double left, double right, int ticks) {
    std::vector<RobotCommand> cmd(w.robot_count(), RobotCommand{left, right, LayPheromone::no, {}});
    StepContext context(w);
    for (int t = 0; t < ticks; ++t) w.step(cmd, context);
  }

  WorldConfig config_;
};

TEST_P(BothEngines, StraightLine) {
  auto w = one_robot({0, 0}, kPi / 4);
  drive(*w, 0.16, 0.16, 160);  // 10 s at 0.16 m/s
  const Vec2 p = w->poses()[0].position;
  EXPECT_NEAR(p.x, 1.6 * std::cos(kPi / 4), tol());
  EXPECT_NEAR(p.y, 1.6 * std::sin(kPi / 4), tol());
  EXPECT_NEAR(w->poses()[0].heading_rad, kPi / 4, tol());
}

TEST_P(BothEngines, SpinInPlace) {
  auto w = one_robot({1, 1}, 0.0);
  drive(*w, -0.08, 0.08, 16);  // omega = 0.16 / 0.14 rad/s for 1 s
  EXPECT_NEAR(w->poses()[0].position.x, 1.0, tol());
  EXPECT_NEAR(w->poses()[0].position.y, 1.0, tol());
  EXPECT_NEAR(w->poses()[0].heading_rad, 0.16 / 0.14, tol());
}

TEST_P(BothEngines, ArcHasTheRadiusOfTheWheelSpeeds) {
  // v = 0.12, omega = 0.08 / 0.14: radius v / omega = 0.21 m, centre to the left.
  auto w = one_robot({0, 0}, 0.0);
  const double omega = 0.08 / 0.14;
  const Vec2 centre{0.0, 0.21};
  for (int t = 1; t <= 96; ++t) {
    drive(*w, 0.08, 0.16, 1);
    const RobotPose& p = w->poses()[0];
    ASSERT_NEAR(distance(p.position, centre), 0.21, tol()) << "tick " << t;
    ASSERT_NEAR(std::remainder(p.heading_rad - omega * t / 16.0, kTwoPi), 0.0, 5 * tol());
  }
}

TEST_P(BothEngines, WallsHoldAtFullSpeed) {
  auto w = one_robot({4.5, 0.3}, 0.1);
  const double limit = config_.arena_half_m - config_.robot_radius_m;
  const double slack = GetParam() == PhysicsKind::box2d ? 0.006 : 1e-12;  // Box2D's linear slop
  for (int t = 0; t < 16 * 60; ++t) {
    drive(*w, 0.16, t % 300 < 150 ? 0.16 : 0.15, 1);
    const Vec2 p = w->poses()[0].position;
    ASSERT_LE(std::abs(p.x), limit + slack);
    ASSERT_LE(std::abs(p.y), limit + slack);
  }
}

TEST_P(BothEngines, RobotsNeverOverlapBeyondASmallTolerance) {
  // Thirty robots all driving at the nest from a ring: a crowd that pushes.
  std::vector<RobotPose> poses;
  for (int i = 0; i < 30; ++i) {
    const double a = kTwoPi * i / 30;
    poses.push_back(RobotPose::at({1.5 * std::cos(a), 1.5 * std::sin(a)}, a + kPi));
  }
  auto w = scripted_world(config_, {}, poses, GetParam());
  StepContext context(*w);
  Rng rng(3);
  const double contact = 2 * config_.robot_radius_m;
  double worst = 0;
  for (int t = 0; t < 16 * 60; ++t) {
    std::vector<RobotCommand> cmd(30);
    for (int i = 0; i < 30; ++i) {
      // Drive toward the nest, with some jitter.
      const RobotPose& p = w->poses()[i];
      const double e =
          std::remainder(std::atan2(-p.position.y, -p.position.x) - p.heading_rad, kTwoPi);
      const double turn = std::clamp(e, -1.0, 1.0) * 0.05 + rng.uniform(-0.01, 0.01);
      cmd[i] = {0.14 - turn, 0.14 + turn, LayPheromone::no, {}};
    }
    w->step(cmd, context);
    for (int i = 0; i < 30; ++i) {
      for (int j = i + 1; j < 30; ++j) {
        worst = std::max(worst, contact - distance(w->poses()[i].position, w->poses()[j].position));
      }
    }
  }
  // The kinematic engine's motor-held contacts never overlap; Box2D's soft contacts let a crowd
  // of 30 robots pushing with 15 N each compress by about 3 cm (docs/arena.md).
  const double allowed = GetParam() == PhysicsKind::box2d ? 0.035 : 1e-9;
  EXPECT_LT(worst, allowed) << "deepest overlap " << worst << " m";
}

INSTANTIATE_TEST_SUITE_P(Engines, BothEngines,
                         ::testing::Values(PhysicsKind::kinematic, PhysicsKind::box2d),
                         [](const auto& info) { return std::string(physics_name(info.param)); });

// physics_box2d.cpp replaces Box2D's step timers (gettimeofday for a profile nobody reads) with
// functions that do nothing: a timer reads zero however long it runs. If the dynamic linker
// stopped binding Box2D's calls to them, this would read about 2 ms.
TEST(Box2dEngine, StepTimersAreOff) {
  const b2Timer timer;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(2)) {
  }
  EXPECT_EQ(timer.GetMilliseconds(), 0.0f);
  b2World world(b2Vec2(0.0f, 0.0f));
  b2BodyDef def;
  def.type = b2_dynamicBody;
  world.CreateBody(&def)->SetLinearVelocity(b2Vec2(1.0f, 0.0f));
  world.Step(1.0f / 16, 6, 2);
  EXPECT_EQ(world.GetProfile().step, 0.0f);
}

TEST(Kinematic, DriveIsExactForAQuarterCircle) {
  // Wheels 0 and 0.14: v = 0.07, omega = 1 rad/s, radius 0.07 m.
  RobotPose p = RobotPose::at({0, 0}, 0);
  p = drive(p, {0.0, 0.14}, 0.14, kPi / 2);
  EXPECT_NEAR(p.position.x, 0.07, 1e-12);
  EXPECT_NEAR(p.position.y, 0.07, 1e-12);
  EXPECT_NEAR(p.heading_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(p.facing.x, 0.0, 1e-12);
  EXPECT_NEAR(p.facing.y, 1.0, 1e-12);
}

}  // namespace
}  // namespace forage
