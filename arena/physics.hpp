#pragma once
// Physics engines behind one interface. The world hands an engine every robot's wheel speeds
// once per tick; the engine moves the robots, keeping them apart and inside the walls.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "arena/config.hpp"
#include "arena/geometry.hpp"
#include "arena/spatial_grid.hpp"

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

// Exact differential-drive motion: constant wheel speeds for `dt_s` trace a circular arc (a
// straight line when the speeds are equal).
RobotPose drive(RobotPose pose, WheelSpeeds wheels, double wheel_separation_m, double dt_s);

class PhysicsEngine {
 public:
  virtual ~PhysicsEngine() = default;
  // Advances one tick. `poses` holds every robot's pose and is updated in place; `near` lists
  // each robot's neighbours as they were before this step (an engine may use it as a broad
  // phase: it covers at least contact_reach_m(config)).
  virtual void step(std::vector<RobotPose>& poses, std::span<const WheelSpeeds> wheels,
                    const NeighbourLists& near) = 0;
};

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
