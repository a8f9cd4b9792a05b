#pragma once
// The random draws of the error models (ErrorModels in config.hpp). Each draw comes from a
// stream that is a pure function of (trial, error kind, robot, tick): the noise a robot gets is
// the same whatever the threads, the batching or the order of the calls, an observation stays
// a const query of the world, and one kind switched on never shifts another's draws.
#include <cstdint>
#include <limits>

#include "arena/config.hpp"
#include "arena/geometry.hpp"
#include "common/rng.hpp"

namespace forage {

enum class ErrorKind : uint64_t { position = 1, odometry, detection, wheels, sensors, failure };

inline Rng error_stream(uint64_t trial_seed, ErrorKind kind, int robot, int64_t tick) {
  return Rng(derive_seed(trial_seed, {kTagErrors, static_cast<uint64_t>(kind),
                                      static_cast<uint64_t>(robot), static_cast<uint64_t>(tick)}));
}

// N(0, sd^2) on each axis.
inline Vec2 gaussian_offset(Rng& rng, double sd) {
  const double x = rng.normal(0.0, sd);
  return {x, rng.normal(0.0, sd)};
}

inline constexpr int64_t kNeverFails = std::numeric_limits<int64_t>::max();

// The tick at which `robot` fails for good (kNeverFails without failures): an exponential time
// of mean failure_mean_s, rounded up to a tick.
int64_t failure_tick(const ErrorModels& errors, uint64_t trial_seed, int robot,
                     int ticks_per_second);

}  // namespace forage
