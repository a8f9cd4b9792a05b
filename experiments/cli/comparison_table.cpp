#include "experiments/cli/comparison_table.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/hypothesis_tests.hpp"
#include "experiments/runner/experiment_runner.hpp"

namespace forage::cli {
namespace {

std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& file) {
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);  // the header
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (!line.empty()) rows.push_back(split_csv_row(line));
  }
  return rows;
}

// Each group's mean, sd and the 95 % interval of its mean (Student's t).
void print_groups(const std::vector<std::vector<std::string>>& summary) {
  std::printf("%-13s %-26s %-15s %6s %10s %8s  %s\n", "label", "controller", "distribution",
              "robots", "percent", "sd", "95 % interval");
  for (const auto& f : summary) {
    if (f.size() < 11) continue;
    const Summary s{.mean = std::stod(f[9]), .stddev = std::stod(f[10]), .n = std::stoul(f[8])};
    std::printf("%-13s %-26s %-15s %6s %9.2f%% %8.2f  ", f[1].c_str(), f[3].c_str(), f[6].c_str(),
                f[7].c_str(), s.mean, s.stddev);
    if (s.n < 2) {
      std::printf("- (one trial)\n");
    } else {
      const Interval ci = mean_ci95(s);
      std::printf("[%.1f, %.1f]\n", ci.low, ci.high);
    }
  }
}

// Who leads each label, distribution and size, and by how much over the runner-up: the
// difference's 95 % interval and its Holm-corrected Mann-Whitney p (statistics.csv; groups of
// one trial have none, and are left out).
void print_leaders(const std::vector<std::vector<std::string>>& summary,
                   const std::vector<std::vector<std::string>>& statistics) {
  std::vector<std::vector<std::string>> keys;  // label, distribution, size: in table order
  std::map<std::vector<std::string>, std::vector<std::pair<double, std::string>>> means;
  for (const auto& f : summary) {
    if (f.size() < 11) continue;
    const std::vector<std::string> key{f[1], f[6], f[7]};
    if (!means.contains(key)) keys.push_back(key);
    means[key].push_back({std::stod(f[9]), f[3]});
  }
  bool header = false;
  for (const auto& key : keys) {
    auto ranked = means[key];
    if (ranked.size() < 2) continue;
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& x, const auto& y) { return x.first > y.first; });
    const std::string &first = ranked[0].second, &second = ranked[1].second;
    for (const auto& r : statistics) {
      if (r.size() < 22 || r[1] != key[0] || r[2] != key[1] || r[3] != key[2]) continue;
      const bool ahead = r[4] == first && r[6] == second;
      if (!ahead && !(r[4] == second && r[6] == first)) continue;
      if (!header) {
        std::printf(
            "\nthe leader of each group against the runner-up (difference, its 95 %% "
            "interval, Holm-corrected Mann-Whitney p):\n");
        header = true;
      }
      const double d = std::stod(r[16]), low = std::stod(r[17]), high = std::stod(r[18]);
      std::printf("%-13s %-15s %6s  %s %.1f%% leads %s %.1f%%: %+.1f [%.1f, %.1f], p %.2g\n",
                  key[0].c_str(), key[1].c_str(), key[2].c_str(), first.c_str(), ranked[0].first,
                  second.c_str(), ranked[1].first, ahead ? d : -d, ahead ? low : -high,
                  ahead ? high : -low, std::stod(r[21]));
      break;
    }
  }
}

}  // namespace

void print_comparison(const std::filesystem::path& dir) {
  const auto summary = csv_rows(dir / "summary.csv");
  print_groups(summary);
  print_leaders(summary, csv_rows(dir / "statistics.csv"));
}

}  // namespace forage::cli
