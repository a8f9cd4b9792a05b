#include "experiments/runner/trial_statistics.hpp"

#include <fmt/format.h>

#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "common/error.hpp"
#include "common/hypothesis_tests.hpp"
#include "common/stats.hpp"
#include "experiments/runner/experiment_runner.hpp"

namespace forage {
namespace {

// trials.csv columns: experiment, label, algorithm, controller, trained_on, trained_robots,
// evaluated_on, robots (the group), trial, trial_seed, seeds_collected, percent, fitness,
// fitness_percent.
enum Column {
  kExperiment,
  kLabel,
  kAlgorithm,
  kController,
  kTrainedOn,
  kTrainedRobots,
  kEvaluatedOn,
  kRobots,
  kGroupColumns,
  kPercent = 11,
  kFitness,
  kFitnessPercent,
  kColumns
};

double number(const std::string& field, int line) {
  const std::optional<double> v = finite_number(field);
  if (!v) fail("trials.csv: line {}: '{}' is not a number", line, field);
  return *v;
}

std::string joined(const std::vector<std::string>& fields) {
  return fmt::format("{}", fmt::join(fields, ","));
}

}  // namespace

std::vector<TrialGroup> read_trial_groups(const std::string& trials_csv) {
  std::vector<TrialGroup> groups;
  std::map<std::vector<std::string>, std::size_t> index;
  std::istringstream in(trials_csv);
  std::string line;
  std::getline(in, line);  // the header
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv_row(line);
    if (f.size() != kColumns)
      fail("trials.csv: line {}: {} fields, expected {}", n, f.size(), int(kColumns));
    std::vector<std::string> key(f.begin(), f.begin() + kGroupColumns);
    const auto [at, added] = index.try_emplace(key, groups.size());
    if (added) groups.push_back({std::move(key), {}, {}, {}});
    TrialGroup& g = groups[at->second];
    g.percent.push_back(number(f[kPercent], n));
    g.fitness.push_back(number(f[kFitness], n));
    g.fitness_percent.push_back(number(f[kFitnessPercent], n));
  }
  return groups;
}

std::string summary_csv(std::span<const TrialGroup> groups) {
  std::string out =
      "experiment,label,algorithm,controller,trained_on,trained_robots,evaluated_on,robots,n,"
      "percent_mean,percent_std,fitness_mean,fitness_std,fitness_percent_mean,fitness_percent_"
      "std\n";
  for (const TrialGroup& g : groups) {
    const Summary p = summarize(g.percent), f = summarize(g.fitness),
                  q = summarize(g.fitness_percent);
    out += fmt::format("{},{},{:.4f},{:.4f},{:.2f},{:.2f},{:.4f},{:.4f}\n", joined(g.key), p.n,
                       p.mean, p.stddev, f.mean, f.stddev, q.mean, q.stddev);
  }
  return out;
}

namespace {

// Two groups compared, and where they come from: one run's experiment and label, or "A vs B"
// for two runs.
struct Pair {
  const TrialGroup *a, *b;
  std::string experiment, label;
};

bool evaluated_alike(const TrialGroup& a, const TrialGroup& b) {
  return a.key[kEvaluatedOn] == b.key[kEvaluatedOn] && a.key[kRobots] == b.key[kRobots] &&
         a.percent.size() >= 2 && b.percent.size() >= 2;
}

std::string pairs_csv(const std::vector<Pair>& pairs) {
  std::vector<Interval> difference;
  std::vector<RankTest> test;
  for (const Pair& p : pairs) {
    difference.push_back(difference_ci95(p.a->percent, p.b->percent));
    test.push_back(mann_whitney_u(p.a->percent, p.b->percent));
  }
  // Holm's family: one pair of controllers (by algorithm and training) across the sizes.
  auto family_of = [](const Pair& p) {
    const auto& a = p.a->key;
    const auto& b = p.b->key;
    return std::vector<std::string>{p.experiment,  p.label,       a[kEvaluatedOn], a[kAlgorithm],
                                    a[kTrainedOn], b[kAlgorithm], b[kTrainedOn]};
  };
  std::map<std::vector<std::string>, std::vector<std::size_t>> families;
  for (std::size_t k = 0; k < pairs.size(); ++k) families[family_of(pairs[k])].push_back(k);
  std::vector<double> holm(pairs.size(), 1.0);
  for (const auto& [family, members] : families) {
    std::vector<double> p;
    for (const std::size_t k : members) p.push_back(test[k].p);
    const std::vector<double> adjusted = holm_adjust(p);
    for (std::size_t m = 0; m < members.size(); ++m) holm[members[m]] = adjusted[m];
  }

  std::string out =
      "experiment,label,evaluated_on,robots,controller_a,trained_on_a,controller_b,"
      "trained_on_b,n_a,n_b,percent_mean_a,percent_ci95_low_a,percent_ci95_high_a,"
      "percent_mean_b,percent_ci95_low_b,percent_ci95_high_b,difference,difference_ci95_low,"
      "difference_ci95_high,mann_whitney_u,p,p_holm,exact\n";
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Pair& p = pairs[k];
    const auto& a = p.a->key;
    const auto& b = p.b->key;
    const Interval ia = mean_ci95(p.a->percent), ib = mean_ci95(p.b->percent);
    const double ma = summarize(p.a->percent).mean, mb = summarize(p.b->percent).mean;
    out += fmt::format(
        "{},{},{},{},{},{},{},{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},"
        "{:.4f},{:.1f},{:.6f},{:.6f},{}\n",
        p.experiment, p.label, a[kEvaluatedOn], a[kRobots], a[kController], a[kTrainedOn],
        b[kController], b[kTrainedOn], p.a->percent.size(), p.b->percent.size(), ma, ia.low,
        ia.high, mb, ib.low, ib.high, ma - mb, difference[k].low, difference[k].high, test[k].u,
        test[k].p, holm[k], test[k].exact ? "yes" : "no");
  }
  return out;
}

}  // namespace

std::string statistics_csv(std::span<const TrialGroup> groups) {
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    for (std::size_t j = i + 1; j < groups.size(); ++j) {
      const auto& ka = groups[i].key;
      const auto& kb = groups[j].key;
      if (ka[kExperiment] == kb[kExperiment] && ka[kLabel] == kb[kLabel] &&
          evaluated_alike(groups[i], groups[j])) {
        pairs.push_back({&groups[i], &groups[j], ka[kExperiment], ka[kLabel]});
      }
    }
  }
  return pairs_csv(pairs);
}

std::string statistics_between_csv(std::span<const TrialGroup> groups,
                                   std::span<const TrialGroup> against) {
  std::vector<Pair> pairs;
  for (const TrialGroup& a : groups) {
    for (const TrialGroup& b : against) {
      if (!evaluated_alike(a, b)) continue;
      pairs.push_back({&a, &b, a.key[kExperiment] + " vs " + b.key[kExperiment],
                       a.key[kLabel] + " vs " + b.key[kLabel]});
    }
  }
  return pairs_csv(pairs);
}

}  // namespace forage
