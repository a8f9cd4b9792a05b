#pragma once
// Upper bounds on the sizes a configuration may ask for (docs/limits.md). Each lies well above
// the largest case run to completion (1,000 robots, 100,000 seeds, a 100 m arena, a 24-hour
// trial); past them a run would exhaust memory or take absurdly long, so a value beyond one is
// refused with an error naming the key or flag instead.
#include <cstdint>

namespace forage {

inline constexpr int kMaxRobots = 10'000;             // per trial
inline constexpr int kMaxSeeds = 1'000'000;           // per distribution
inline constexpr double kMaxArenaHalfM = 500.0;       // a 1 km square arena
inline constexpr double kMaxDurationS = 7 * 86400.0;  // a week of simulated time per trial
inline constexpr double kMaxTicks = 1e9;              // duration x ticks per second
inline constexpr int kMaxTrials = 1'000'000;          // trials of one command or evaluation
inline constexpr int kMaxPopulation = 100'000;        // genomes or parameter sets held at once
inline constexpr int kMaxGenerations = 1'000'000;
// Robots x trials of one lockstep batch (all trials of a NeatFA genome's evaluation): every
// trial's world is in memory at once.
inline constexpr int64_t kMaxBatchRobots = 1'000'000;
// Files read whole (configurations, genomes, checkpoints): a larger file is not one of ours.
inline constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{1} << 30;

}  // namespace forage
