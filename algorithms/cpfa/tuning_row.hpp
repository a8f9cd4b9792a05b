#pragma once
// Summarising a batch of fitness values into a generations.csv row (shared by the tuners).
#include <algorithm>
#include <chrono>
#include <span>

#include "algorithms/cpfa/tuner.hpp"
#include "common/stats.hpp"

namespace forage {

inline TuningRow summarize_row(int generation, std::span<const double> fitness, long evaluations,
                               std::chrono::steady_clock::time_point start) {
  const Summary s = summarize(fitness);
  TuningRow row;
  row.generation = generation;
  row.best = *std::max_element(fitness.begin(), fitness.end());
  row.mean = s.mean;
  row.stddev = s.stddev;
  row.evaluations = evaluations;
  row.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

}  // namespace forage
