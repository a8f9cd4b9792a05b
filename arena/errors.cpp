#include "arena/errors.hpp"

#include <cmath>

namespace forage {

int64_t failure_tick(const ErrorModels& errors, uint64_t trial_seed, int robot,
                     int ticks_per_second) {
  if (!(errors.failure_mean_s > 0)) return kNeverFails;
  Rng rng = error_stream(trial_seed, ErrorKind::failure, robot, 0);
  const double ticks = std::ceil(rng.exponential(1.0 / errors.failure_mean_s) * ticks_per_second);
  return ticks < 1e15 ? static_cast<int64_t>(ticks) : kNeverFails;
}

}  // namespace forage
