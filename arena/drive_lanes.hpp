#pragma once
// drive() (arena/physics.hpp) for a whole lockstep batch's robots at once, in double Highway
// lanes: the same IEEE operations in the same order, with the turn's sine and cosine by the same
// polynomials, so every pose is drive()'s bit for bit at every SIMD level. A lane where drive()
// would take a path the lanes do not (a turn of 0.5 rad or more, whose sine needs a reduction;
// a heading leaving [-pi, pi), which needs wrapping) is left to drive() itself. Worth it where
// the turns rarely repeat (NeatFA's, from continuous outputs): drive() remembers its last two
// turns' sines, which serves the navigating controllers better.
#include <cstddef>
#include <vector>

#include "arena/physics.hpp"

namespace forage {

class DriveLanes {
 public:
  // Room for `robots` poses (their lanes padded to whole vectors).
  void resize(std::size_t robots);
  std::size_t size() const { return count_; }
  void set(std::size_t i, const RobotPose& pose, WheelSpeeds wheels) {
    x_[i] = pose.position.x;
    y_[i] = pose.position.y;
    heading_[i] = pose.heading_rad;
    fx_[i] = pose.facing.x;
    fy_[i] = pose.facing.y;
    left_[i] = wheels.left_mps;
    right_[i] = wheels.right_mps;
  }
  // Every robot set moved by drive(pose, wheels, wheel_separation_m, dt_s).
  void drive_all(double wheel_separation_m, double dt_s);
  RobotPose driven(std::size_t i) const {
    return {{out_x_[i], out_y_[i]}, out_heading_[i], {out_fx_[i], out_fy_[i]}};
  }

 private:
  static constexpr std::size_t kWidest = 8;  // doubles in the widest vector (AVX-512)
  std::size_t count_ = 0, padded_ = 0;
  std::vector<double> x_, y_, heading_, fx_, fy_, left_, right_;
  std::vector<double> out_x_, out_y_, out_heading_, out_fx_, out_fy_;
  std::vector<unsigned char> by_drive_;  // the lanes left to drive()
};

}  // namespace forage
