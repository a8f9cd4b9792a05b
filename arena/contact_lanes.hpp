#pragma once
// The motor-held contacts' passes (the kinematic engine's cut_contacts, before its fallback) for
// several worlds at once, one world a lane, in double Highway lanes. A world's passes are a
// chain: each cut moves positions that the next check of the same robot reads. Worlds share no
// robot, so the lanes run the chains of a lockstep batch's worlds side by side, each lane doing
// its world's checks in its order with the scalar code's IEEE operations (branches as masks).
// Every position comes out the scalar passes' bit for bit, at every SIMD level.
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "arena/geometry.hpp"

namespace forage {

struct ContactRules {
  double contact_m;  // two radii: the distance at which two robots touch
  double slop_m;     // an overlap below this is touching
  double wall_m;     // how far from the centre a robot's centre may be, on each axis
  int passes;        // at most this many passes
};

class ContactLanes {
 public:
  // Worlds a vector holds at the SIMD level in use.
  static std::size_t width();
  // A new batch of `worlds` worlds holding `robots` robots in all.
  void reset(std::size_t worlds, std::size_t robots);
  // Robot k of the batch (its worlds' robots numbered in turn) is at `position`.
  void set_robot(std::size_t k, Vec2 position) {
    x_[k] = position.x;
    y_[k] = position.y;
  }
  // World w's contacts in their order, as pairs of its own robot numbers, and where its robots
  // started the tick; its robot 0 is the batch's robot `first`. Set once a world.
  void set_contacts(std::size_t world, std::span<const std::pair<int, int>> contacts,
                    std::span<const Vec2> starts, std::size_t first);
  // Every world's passes; then each robot's position and each world's number of cuts.
  void hold(const ContactRules& rules);
  Vec2 position(std::size_t k) const { return {x_[k], y_[k]}; }
  int cuts(std::size_t world) const { return static_cast<int>(cuts_[world]); }

 private:
  static constexpr std::size_t kWidest = 8;  // doubles in the widest vector (AVX-512)
  std::size_t lanes_ = 0, slots_ = 0, dummy_ = 0;
  // Per robot, and one dummy robot that a lane's unused slots point at.
  std::vector<double> x_, y_;
  // Per contact slot and lane (slot s of lane w at s * lanes_ + w): its two robots, their starts,
  // and whether the lane's world has a contact there (1) or not (0).
  std::vector<int64_t> i_, j_;
  std::vector<double> start_xi_, start_yi_, start_xj_, start_yj_, used_;
  std::vector<double> cuts_;  // per lane
};

// settle_batch's scratch (arena/physics.hpp), kept from tick to tick.
struct SettleBatchScratch {
  ContactLanes lanes;
  std::vector<std::size_t> order;  // the jobs with a contact, the most contacts first
};

}  // namespace forage
