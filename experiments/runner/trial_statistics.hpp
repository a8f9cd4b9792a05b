#pragma once
// What an experiment's trials.csv says, summarised: summary.csv (mean and sd of each group of
// trials) and statistics.csv (each group's 95 % interval, and every pair of controllers
// evaluated side by side compared by Welch's interval of the difference and a Mann-Whitney U
// test, Holm-corrected across the swarm sizes of the pair). Both are computed from the CSV
// alone, so `forage stats DIR` recomputes them for any finished run.
#include <span>
#include <string>
#include <vector>

namespace forage {

// The trials of one group: experiment, label, algorithm, controller, trained_on,
// trained_robots, evaluated_on, robots.
struct TrialGroup {
  std::vector<std::string> key;
  std::vector<double> percent, fitness, fitness_percent;
};

// The groups of a trials.csv in order of first appearance; a damaged row is a UserError
// naming trials.csv and its line.
std::vector<TrialGroup> read_trial_groups(const std::string& trials_csv);

std::string summary_csv(std::span<const TrialGroup> groups);
std::string statistics_csv(std::span<const TrialGroup> groups);
// Every group of one run against every group of another evaluated on the same distribution
// and swarm size (two experiments, so other environments: the interval and the rank test are
// unpaired, as they are within a run). Its experiment and label columns read "A vs B".
std::string statistics_between_csv(std::span<const TrialGroup> groups,
                                   std::span<const TrialGroup> against);

}  // namespace forage
