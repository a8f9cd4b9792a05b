#pragma once
// What an experiment's trials.csv says, summarised: summary.csv (mean and sd of each group of
// trials) and statistics.csv (each group's 95 % interval, and every pair of controllers
// evaluated side by side compared by Welch's interval of the difference and a Mann-Whitney U
// test, Holm-corrected across the swarm sizes of the pair). Both are computed from the CSV
// alone, so `forage stats DIR` recomputes them for any finished run.
#include <string>

namespace forage {

std::string summary_csv(const std::string& trials_csv);
std::string statistics_csv(const std::string& trials_csv);

}  // namespace forage
