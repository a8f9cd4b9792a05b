#pragma once
// Physics engines behind one interface. The world hands an engine every robot's wheel speeds
// once per tick; the engine moves the robots, keeping them apart and inside the walls.
#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "arena/config.hpp"
#include "arena/geometry.hpp"
#include "arena/spatial_grid.hpp"
#include "common/portable_math.hpp"

namespace forage {

struct RobotPose {
  Vec2 position;
  double heading_rad = 0.0;
  Vec2 facing{1.0, 0.0};  // unit(heading_rad), kept by the engines so that sensors need no trig

  static RobotPose at(Vec2 position, double heading_rad) {
    return {position, heading_rad, unit(heading_rad)};
  }
};

struct WheelSpeeds {
  double left_mps = 0.0;
  double right_mps = 0.0;
};

enum class PhysicsKind { kinematic, box2d };

// "kinematic" or "box2d"; anything else is a UserError.
PhysicsKind parse_physics(const std::string& name);
const char* physics_name(PhysicsKind kind);

namespace detail {
// cos and sin of the last turns: controllers turn in place at one or two fixed speeds tick after
// tick, so most calls repeat an angle. A pure memo: the values are exactly pmath::sincos's.
struct TurnMemo {
  double turn[2] = {0.0, 0.0};
  double cos[2] = {1.0, 1.0};
  double sin[2] = {0.0, 0.0};
  int next = 0;

  void cos_sin(double t, double& c, double& s) {
    // The slot is chosen without a branch: robots turning left and right interleave, which a
    // branch per slot would mispredict. A turn is never in both slots (it is stored on a miss).
    int k = turn[1] == t;
    if (turn[k] != t) k = remember(t);
    c = cos[k];
    s = sin[k];
  }
  // Out of line: the engines' step stays small for the controllers whose turns repeat.
  [[gnu::noinline]] int remember(double t) {
    const pmath::SinCos sc = pmath::sincos_for_small_angles(t);
    const int k = next;
    turn[k] = t;
    cos[k] = sc.cos;
    sin[k] = sc.sin;
    next ^= 1;
    return k;
  }
};

}  // namespace detail

// Exact differential-drive motion: constant wheel speeds for `dt_s` trace a circular arc (a
// straight line when the speeds are equal). Inline: the engines call it per robot per tick.
inline RobotPose drive(RobotPose pose, WheelSpeeds wheels, double wheel_separation_m, double dt_s) {
  const double v = 0.5 * (wheels.left_mps + wheels.right_mps);
  const double omega = (wheels.right_mps - wheels.left_mps) / wheel_separation_m;
  const double turn = omega * dt_s;
  // Equal wheel speeds (how navigating robots drive straight) make the turn exactly zero: tested
  // first, since that test does not wait for the division, so a mispredicted branch costs less.
  if (wheels.left_mps == wheels.right_mps || std::abs(turn) < 1e-9) {
    pose.position = pose.position + (v * dt_s) * pose.facing;
    pose.heading_rad = wrap_angle(pose.heading_rad + turn);
    return pose;
  }
  // Rotate the facing vector by the turn; the arc's chord follows from the two facings.
  const Vec2 f = pose.facing;
  static thread_local detail::TurnMemo memo;
  double c, s;
  memo.cos_sin(turn, c, s);
  const Vec2 g{f.x * c - f.y * s, f.x * s + f.y * c};
  if (v != 0.0) {
    const double radius = v / omega;
    pose.position.x += radius * (g.y - f.y);
    pose.position.y -= radius * (g.x - f.x);
  }
  pose.heading_rad = wrap_angle(pose.heading_rad + turn);
  pose.facing = g;
  return pose;
}

class PhysicsEngine {
 public:
  virtual ~PhysicsEngine() = default;
  // Advances one tick. `poses` holds every robot's pose and is updated in place; `near` lists
  // each robot's neighbours as they were before this step (an engine may use it as a broad
  // phase: it covers at least contact_reach_m(config)).
  virtual void step(std::vector<RobotPose>& poses, std::span<const WheelSpeeds> wheels,
                    const NeighbourLists& near) = 0;
  // An engine whose step() moves every robot by drive() and then settles the contacts can have
  // the arcs of a whole lockstep batch computed together (step_batch in world.hpp): step() is
  // then remember_starts(poses), drive() of every pose, settle(poses, near).
  virtual bool drives_then_settles() const { return false; }
  virtual void remember_starts(const std::vector<RobotPose>& /*poses*/) {}
  virtual void settle(std::vector<RobotPose>& /*poses*/, const NeighbourLists& /*near*/) {}
  // An engine that holds contacts by the motors (the kinematic engine's `motor` rule) can have
  // the contacts of a lockstep batch settled together (settle_batch).
  virtual bool settles_in_lanes() const { return false; }
};

struct SettleBatchScratch;  // arena/contact_lanes.hpp

// One world of a lockstep batch after its arcs: its engine, its poses, its neighbour lists.
struct SettleJob {
  PhysicsEngine* engine;
  std::vector<RobotPose>* poses;
  const NeighbourLists* near;
};

// settle() for every job, with the same poses bit for bit. Where every engine settles_in_lanes(),
// with the same rules, the motor-held contacts' passes run in lanes across the worlds
// (ContactLanes) for as many whole vectors of worlds as have contacts; otherwise each engine
// settles its own.
void settle_batch(std::span<const SettleJob> jobs, SettleBatchScratch& scratch);

// One engine per trial: Box2D is deterministic only for the same creation order, so a fresh
// world is built for every trial from the robots' initial poses.
std::unique_ptr<PhysicsEngine> make_physics_engine(PhysicsKind kind, const WorldConfig& config,
                                                   const std::vector<RobotPose>& initial);

// How far apart (per axis) two robots may be at the start of a tick and touch at its end.
double contact_reach_m(const WorldConfig& config);

std::unique_ptr<PhysicsEngine> make_kinematic_engine(const WorldConfig& config);
std::unique_ptr<PhysicsEngine> make_box2d_engine(const WorldConfig& config,
                                                 const std::vector<RobotPose>& initial);

}  // namespace forage
