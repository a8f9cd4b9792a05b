// The kinematic engine: exact differential-drive integration, then contacts resolved as
// positional corrections (robots are discs that push each other apart equally, walls clamp).
// Cost is linear in the number of robots: neighbours come from a uniform grid.
#include <algorithm>
#include <cmath>

#include "arena/physics.hpp"
#include "arena/spatial_grid.hpp"

namespace forage {
namespace {

class KinematicEngine final : public PhysicsEngine {
 public:
  KinematicEngine(const WorldConfig& c, int robots)
      : radius_(c.robot_radius_m),
        wall_(c.arena_half_m - c.robot_radius_m),
        separation_(c.wheel_separation_m),
        dt_(c.dt_s()),
        grid_(c.arena_half_m, 2 * c.robot_radius_m),
        points_(robots) {}

  void step(std::vector<RobotPose>& poses, std::span<const WheelSpeeds> wheels) override {
    for (std::size_t i = 0; i < poses.size(); ++i) {
      poses[i] = drive(poses[i], wheels[i], separation_, dt_);
      clamp_to_walls(poses[i].position);
    }
    // A robot moves at most 0.01 m a tick, so overlaps are shallow; a few relaxation passes
    // settle even a crowd at the nest. Each pass ends inside the walls.
    constexpr int kPasses = 4;
    for (int pass = 0; pass < kPasses; ++pass) {
      if (!separate(poses)) break;
    }
  }

 private:
  void clamp_to_walls(Vec2& p) const {
    p.x = std::clamp(p.x, -wall_, wall_);
    p.y = std::clamp(p.y, -wall_, wall_);
  }

  // One pass of pairwise separation; returns whether any pair overlapped.
  bool separate(std::vector<RobotPose>& poses) {
    const std::size_t n = poses.size();
    for (std::size_t i = 0; i < n; ++i) points_[i] = poses[i].position;
    grid_.rebuild(points_);
    const double contact = 2 * radius_;
    const double contact2 = contact * contact;
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
      grid_.for_each_near(points_[i], contact, [&](int j) {
        if (static_cast<std::size_t>(j) <= i) return;
        Vec2 d = poses[j].position - poses[i].position;
        const double d2 = d.norm2();
        if (d2 >= contact2) return;
        any = true;
        double dist = std::sqrt(d2);
        if (dist < 1e-12) {  // coincident centres: separate along x, deterministically
          d = {1.0, 0.0};
          dist = 1.0;
        }
        const double push = 0.5 * (contact - std::sqrt(d2)) / dist;
        poses[i].position = poses[i].position - push * d;
        poses[j].position = poses[j].position + push * d;
      });
    }
    for (auto& p : poses) clamp_to_walls(p.position);
    return any;
  }

  double radius_, wall_, separation_, dt_;
  DynamicGrid grid_;
  std::vector<Vec2> points_;
};

}  // namespace

std::unique_ptr<PhysicsEngine> make_kinematic_engine(const WorldConfig& config, int robots) {
  return std::make_unique<KinematicEngine>(config, robots);
}

}  // namespace forage
