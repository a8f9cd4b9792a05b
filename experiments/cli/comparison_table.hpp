#pragma once
// The table `forage compare` and `forage stats` print for a run's folder: each group's mean,
// sd and 95 % interval, then the leader of each label, distribution and size against the
// runner-up (the difference's 95 % interval and its Holm-corrected Mann-Whitney p), read from
// the folder's summary.csv and statistics.csv.
#include <filesystem>

namespace forage::cli {

void print_comparison(const std::filesystem::path& dir);

}  // namespace forage::cli
