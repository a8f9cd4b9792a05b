// The statistics a comparison reports: Student's t quantiles, the normal CDF, 95 % intervals,
// Welch's interval, Mann-Whitney U and Holm's correction against published values (R's
// documented examples, tables), and statistics.csv from a trials.csv.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/hypothesis_tests.hpp"
#include "experiments/runner/trial_statistics.hpp"

namespace forage {
namespace {

TEST(Statistics, StudentTQuantilesMatchTheTables) {
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706204736174707, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.7764451051977987, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.2621571627409915, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.975, 29), 2.045229642132703, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.975, 1000), 1.9623390808264078, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.025, 9), -2.2621571627409915, 1e-9);
  EXPECT_NEAR(student_t_cdf(0.0, 7), 0.5, 1e-15);
}

TEST(Statistics, NormalCdfMatchesTheTables) {
  EXPECT_NEAR(normal_cdf(1.96), 0.9750021048517795, 1e-13);
  EXPECT_NEAR(normal_cdf(-1.0), 0.15865525393145707, 1e-13);
  EXPECT_NEAR(normal_cdf(3.0), 0.9986501019683699, 1e-13);
  EXPECT_NEAR(normal_cdf(-5.0) / 2.866515718791939e-07, 1.0, 1e-9);
  EXPECT_EQ(normal_cdf(0.0), 0.5);
}

TEST(Statistics, MeanIntervalIsRsTTest) {
  const std::vector<double> xs = {1, 2, 3, 4, 5};  // R: t.test(1:5)
  const Interval ci = mean_ci95(xs);
  EXPECT_NEAR(ci.low, 1.036757, 5e-7);
  EXPECT_NEAR(ci.high, 4.963243, 5e-7);
  const std::vector<double> one = {7.5};
  EXPECT_EQ(mean_ci95(one).low, 7.5);
}

TEST(Statistics, WelchIntervalIsRsTTest) {
  // R: t.test(1:10, y = c(7:20)): df = 21.982, 95 % CI -11.052802 -4.947198.
  std::vector<double> a, b;
  for (int i = 1; i <= 10; ++i) a.push_back(i);
  for (int i = 7; i <= 20; ++i) b.push_back(i);
  const Interval ci = difference_ci95(a, b);
  EXPECT_NEAR(ci.low, -11.052802, 5e-7);
  EXPECT_NEAR(ci.high, -4.947198, 5e-7);
}

TEST(Statistics, MannWhitneyExactIsRsWilcoxTest) {
  // Hollander & Wolfe's permeability constants (R's wilcox.test example): W = 35, one-sided
  // p = 0.1272; enumerating all 3,003 splits gives two-sided 0.2544122544.
  const std::vector<double> x = {0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
  const std::vector<double> y = {1.15, 0.88, 0.90, 0.74, 1.21};
  const RankTest r = mann_whitney_u(x, y);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.u, 35.0);
  EXPECT_NEAR(r.p, 0.2544122544122544, 1e-12);
  const RankTest swapped = mann_whitney_u(y, x);
  EXPECT_EQ(swapped.u, 15.0);
  EXPECT_NEAR(swapped.p, r.p, 1e-12);
}

TEST(Statistics, MannWhitneyWithTiesUsesTheCorrectedNormalApproximation) {
  // U = 0 between two samples of 10 with one tie group of two: R's formula (continuity
  // correction, sigma with the tie term) evaluated with Python's math.erfc gives
  // p = 0.00018165114609146546.
  const std::vector<double> a = {1, 2, 3, 4, 5, 6, 7, 8, 9, 9};
  const std::vector<double> b = {10, 11, 12, 13, 14, 15, 16, 17, 18, 19};
  const RankTest r = mann_whitney_u(a, b);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.u, 0.0);
  EXPECT_NEAR(r.p, 0.00018165114609146546, 1e-13);
  // No evidence when everything ties.
  const std::vector<double> same = {3, 3, 3};
  EXPECT_EQ(mann_whitney_u(same, same).p, 1.0);
  // Both samples under 50 values and no tie: exact; 50 or more: the approximation.
  std::vector<double> c(50), d(50);
  for (int i = 0; i < 50; ++i) {
    c[i] = i;
    d[i] = i + 0.5;
  }
  EXPECT_FALSE(mann_whitney_u(c, d).exact);
  c.pop_back();
  d.pop_back();
  EXPECT_TRUE(mann_whitney_u(c, d).exact);
}

TEST(Statistics, HolmMatchesRsPAdjust) {
  // R: p.adjust(c(0.01, 0.04, 0.03, 0.005), "holm") = 0.03 0.06 0.06 0.02
  const std::vector<double> p = {0.01, 0.04, 0.03, 0.005};
  const std::vector<double> h = holm_adjust(p);
  const double want[] = {0.03, 0.06, 0.06, 0.02};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(h[i], want[i], 1e-15) << i;
  const std::vector<double> big = {0.6, 0.7};
  EXPECT_EQ(holm_adjust(big)[1], 1.0);  // capped at 1
}

std::string trials_row(const char* controller, int robots, int trial, double percent,
                       const char* experiment = "e") {
  return std::string(experiment) + ",l," + controller + "," + controller + ",-,0,random," +
         std::to_string(robots) + "," + std::to_string(trial) + ",1,1," + std::to_string(percent) +
         ",1,1\n";
}

const char* const kTrialsHeader =
    "experiment,label,algorithm,controller,trained_on,trained_robots,evaluated_on,robots,trial,"
    "trial_seed,seeds_collected,percent,fitness,fitness_percent\n";

TEST(Statistics, StatisticsCsvComparesSideBySideGroupsWithHolmAcrossSizes) {
  std::string csv = kTrialsHeader;
  for (int robots : {2, 4}) {
    for (int t = 0; t < 5; ++t) {
      csv += trials_row("a", robots, t, 10.0 + t);
      csv += trials_row("b", robots, t, 20.0 + t + robots);
    }
  }
  const std::string out = statistics_csv(read_trial_groups(csv));
  // A header and one row per size (a against b), each p Holm-adjusted over the two sizes.
  int rows = 0;
  for (char ch : out) rows += ch == '\n';
  EXPECT_EQ(rows, 3);
  EXPECT_NE(out.find("e,l,random,2,a,-,b,-,5,5,12.0000,"), std::string::npos) << out;
  // a < b everywhere: U = 0, exact two-sided p = 2 / C(10, 5) = 0.007937, Holm x2 = 0.015873.
  EXPECT_NE(out.find(",0.0,0.007937,0.015873,yes"), std::string::npos) << out;
  EXPECT_THROW(read_trial_groups(csv + "e,l,a,a,-,0,random,2,9,1,1,oops,1,1\n"), UserError);
}

// Two runs: each controller of the first against each of the second at the same size and
// distribution, never two of one run, Holm across the sizes; "A vs B" names where they come from.
TEST(Statistics, StatisticsBetweenRunsPairsAcrossThemOnly) {
  std::string one = kTrialsHeader, other = kTrialsHeader;
  for (int robots : {2, 4}) {
    for (int t = 0; t < 5; ++t) {
      one += trials_row("a", robots, t, 10.0 + t, "e1");
      one += trials_row("c", robots, t, 50.0 + t, "e1");
      other += trials_row("b", robots, t, 20.0 + t + robots, "e2");
    }
  }
  other += trials_row("b", 8, 0, 1.0, "e2") + trials_row("b", 8, 1, 2.0, "e2");  // no partner
  const std::string out = statistics_between_csv(read_trial_groups(one), read_trial_groups(other));
  int rows = 0;
  for (char ch : out) rows += ch == '\n';
  EXPECT_EQ(rows, 1 + 4) << out;  // a-b and c-b at 2 and 4 robots; never a-c
  EXPECT_EQ(out.find(",a,-,c,"), std::string::npos) << out;
  EXPECT_NE(out.find("e1 vs e2,l vs l,random,2,a,-,b,-,5,5,12.0000,"), std::string::npos) << out;
  // As within one run: U = 0 each time, p = 0.007937, Holm x2 within each pair's family.
  EXPECT_NE(out.find("e1 vs e2,l vs l,random,4,c,-,b,-,5,5,52.0000,"), std::string::npos) << out;
  int holm = 0;
  for (std::size_t at = out.find(",0.0,0.007937,0.015873,yes"); at != std::string::npos;
       at = out.find(",0.0,0.007937,0.015873,yes", at + 1)) {
    ++holm;
  }
  EXPECT_EQ(holm, 2) << out;  // a-b; c-b has U = 25, the same p
}

}  // namespace
}  // namespace forage
