// The kinematic engine: exact differential-drive integration, then contacts resolved as
// positional corrections (robots are discs that push each other apart equally, walls clamp).
// Cost is linear in the number of robots: neighbours come from a uniform grid.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>

#include "arena/physics.hpp"
#include "arena/spatial_grid.hpp"

namespace forage {
namespace {

class KinematicEngine final : public PhysicsEngine {
 public:
  explicit KinematicEngine(const WorldConfig& c)
      : radius_(c.robot_radius_m),
        wall_(c.arena_half_m - c.robot_radius_m),
        separation_(c.wheel_separation_m),
        dt_(c.dt_s()),
        reach_(contact_reach_m(c)) {}

  void step(std::vector<RobotPose>& poses, std::span<const WheelSpeeds> wheels,
            const NeighbourLists& near) override {
    if (near.half_width() < reach_)
      throw std::logic_error("neighbour lists too short for contacts");
    for (std::size_t i = 0; i < poses.size(); ++i) {
      poses[i] = drive(poses[i], wheels[i], separation_, dt_);
      clamp_to_walls(poses[i].position);
    }
    find_contacts(poses, near);
    // A robot moves at most a few millimetres a tick, so contacts are shallow: a few relaxation
    // passes over this tick's contacts settle even a crowd at the nest. A contact that a push
    // creates is found next tick. A pair pushed exactly apart is often left a rounding error
    // inside contact distance, and the pushes that follow are too small to move a coordinate:
    // a pass that moves nothing is a fixed point (the next would compute the same), so the
    // passes stop there, with the result the full count would give.
    constexpr int kPasses = 12;
    for (int pass = 0; pass < kPasses && relax_contacts(poses); ++pass) {
    }
  }

 private:
  void clamp_to_walls(Vec2& p) const {
    p.x = std::clamp(p.x, -wall_, wall_);
    p.y = std::clamp(p.y, -wall_, wall_);
  }

  // Every pair of robots closer than two radii, each pair once (i < j). The lists hold the
  // neighbours before this tick's motion, in which each robot moved at most one step, so every
  // contact is among them (within contact_reach_m).
  void find_contacts(const std::vector<RobotPose>& poses, const NeighbourLists& before) {
    const double contact2 = 4 * radius_ * radius_;
    contacts_.clear();
    for (std::size_t i = 0; i < poses.size(); ++i) {
      for (const int j : before.of(i)) {
        if (static_cast<std::size_t>(j) > i &&
            distance2(poses[i].position, poses[j].position) < contact2) {
          contacts_.push_back({static_cast<int>(i), j});
        }
      }
    }
  }

  // One pass pushing each overlapping pair apart equally; returns whether it moved any robot
  // (bit for bit: even the sign of a zero counts, since later arithmetic could see it).
  bool relax_contacts(std::vector<RobotPose>& poses) {
    const double contact = 2 * radius_;
    bool moved = false;
    for (const auto& [i, j] : contacts_) {
      Vec2 d = poses[j].position - poses[i].position;
      const double d2 = d.norm2();
      if (d2 >= contact * contact) continue;
      const Vec2 before_i = poses[i].position, before_j = poses[j].position;
      double dist = std::sqrt(d2);
      const double depth = contact - dist;
      if (dist < 1e-12) {  // coincident centres: separate along x, deterministically
        d = {1.0, 0.0};
        dist = 1.0;
      }
      const double push = 0.5 * depth / dist;
      poses[i].position = poses[i].position - push * d;
      poses[j].position = poses[j].position + push * d;
      clamp_to_walls(poses[i].position);
      clamp_to_walls(poses[j].position);
      moved = moved || !same_bits(before_i, poses[i].position) ||
              !same_bits(before_j, poses[j].position);
    }
    return moved;
  }

  static bool same_bits(Vec2 a, Vec2 b) {
    return std::bit_cast<uint64_t>(a.x) == std::bit_cast<uint64_t>(b.x) &&
           std::bit_cast<uint64_t>(a.y) == std::bit_cast<uint64_t>(b.y);
  }

  double radius_, wall_, separation_, dt_, reach_;
  std::vector<std::pair<int, int>> contacts_;
};

}  // namespace

std::unique_ptr<PhysicsEngine> make_kinematic_engine(const WorldConfig& config) {
  return std::make_unique<KinematicEngine>(config);
}

}  // namespace forage
