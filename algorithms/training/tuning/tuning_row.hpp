#pragma once
// Summarising a batch of fitness values into a generations.csv row (shared by the tuners).
#include <algorithm>
#include <span>

#include "algorithms/training/tuning/tuner.hpp"
#include "common/stats.hpp"

namespace forage {

// `wall_seconds`: since the run started, a resumed run's earlier sessions included.
inline TuningRow summarize_row(int generation, std::span<const double> fitness, long evaluations,
                               double wall_seconds) {
  const Summary s = summarize(fitness);
  TuningRow row;
  row.generation = generation;
  row.best = *std::max_element(fitness.begin(), fitness.end());
  row.mean = s.mean;
  row.stddev = s.stddev;
  row.evaluations = evaluations;
  row.wall_seconds = wall_seconds;
  return row;
}

}  // namespace forage
