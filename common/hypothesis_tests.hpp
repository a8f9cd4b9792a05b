#pragma once
// What a reviewer expects beside a mean: a 95 % confidence interval (Student's t), the
// Mann-Whitney U rank test between two samples, and Holm's correction across a family of
// tests. Computed with common/portable_math.hpp, so the numbers are the same on every machine.
#include <span>
#include <vector>

#include "common/stats.hpp"

namespace forage {

// The two-sided 95 % interval of a sample's mean, mean -+ t(0.975, n - 1) s / sqrt(n); the
// mean itself for n < 2. From the sample, or from its summary alone (a summary.csv row).
struct Interval {
  double low = 0.0, high = 0.0;
};
Interval mean_ci95(std::span<const double> xs);
Interval mean_ci95(const Summary& s);

// Welch's 95 % interval of mean(a) - mean(b) (unequal variances, Welch-Satterthwaite degrees
// of freedom). Needs two values in each sample.
Interval difference_ci95(std::span<const double> a, std::span<const double> b);

// Mann-Whitney U of a against b (U counts the pairs where a wins, ties one half) and its
// two-sided p-value: exact (the permutation distribution) when both samples have fewer than 50
// values and none tie, else the normal approximation with the tie and continuity corrections,
// as R's wilcox.test does.
struct RankTest {
  double u = 0.0;
  double p = 1.0;
  bool exact = false;
};
RankTest mann_whitney_u(std::span<const double> a, std::span<const double> b);

// Holm's step-down adjustment of p-values (in their given order; each at most 1).
std::vector<double> holm_adjust(std::span<const double> p);

// Building blocks, exposed for tests: Student's t CDF and quantile, the standard normal CDF.
double student_t_cdf(double t, double df);
double student_t_quantile(double probability, double df);
double normal_cdf(double z);

}  // namespace forage
