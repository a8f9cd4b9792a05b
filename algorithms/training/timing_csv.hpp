#pragma once
// timing.csv, beside a training run's generations.csv: the wall-clock seconds of each
// generation. Wall times are the one output that differs between two runs of the same seed, so
// they live here and never in a checkpoint (which is reproducible byte for byte); a resumed run
// reads back the times of the generations it did not run again.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace forage {

inline constexpr const char* kTimingCsvHeader = "generation,wall_seconds";

// One row (no newline).
std::string timing_csv_line(std::size_t generation, double wall_seconds);

// The seconds of generations 0 .. generations-1 from a timing.csv; a missing file, row or
// malformed line counts as 0 (the times are informative only).
std::vector<double> read_timing_csv(const std::filesystem::path& path, std::size_t generations);

}  // namespace forage
