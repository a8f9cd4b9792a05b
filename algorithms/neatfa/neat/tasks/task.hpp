#pragma once
// A benchmark task scores one genome: its fitness and whether it solves the task. Tasks whose
// solutions must pass a costlier test (the double pole without velocities) judge only each
// generation's champion, with a champion test.
#include <cstdint>
#include <functional>

#include "algorithms/neatfa/neat/genome.hpp"

namespace forage::neat::tasks {

struct Outcome {
  double fitness;
  bool solved;
};

using TaskFunction = std::function<Outcome(const Genome&, uint64_t seed)>;

struct ChampionVerdict {
  bool solved = false;
  int generalisation = 0;  // start states the champion generalised to (0 if never tested)
};

using ChampionTest = std::function<ChampionVerdict(const Genome&)>;

struct Task {
  TaskFunction evaluate;
  // Empty: a generation is solved by its first genome whose Outcome says so. Set: only by its
  // champion passing this test: the best genome of a species, as ChampionPicker
  // (benchmark.hpp) picks it.
  ChampionTest champion_test;
};

}  // namespace forage::neat::tasks
