// The DDSA planner (SPEC 4): plans against the recurrence worked out by hand, the interleaving
// of the N robots' rings, coverage of the foraging area, and the circuit limit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "algorithms/ddsa/spiral_plan.hpp"
#include "common/error.hpp"

namespace forage {
namespace {

using Lattice = std::pair<int64_t, int64_t>;

// Waypoints in whole steps of g (the planner keeps them exactly on that lattice).
std::vector<Lattice> steps_of(const std::vector<Vec2>& plan, double g) {
  std::vector<Lattice> out;
  for (Vec2 p : plan) {
    const double x = p.x / g, y = p.y / g;
    EXPECT_NEAR(x, std::round(x), 1e-9);
    EXPECT_NEAR(y, std::round(y), 1e-9);
    out.emplace_back(std::llround(x), std::llround(y));
  }
  return out;
}

std::vector<Lattice> plan_steps(int i, int n, int circuits, double area = 1000.0) {
  return steps_of(plan_spiral({i, n, 1.0, area, circuits}), 1.0);
}

// The waypoints where the path turns (and the last one).
std::vector<Lattice> corners(const std::vector<Lattice>& p) {
  std::vector<Lattice> out;
  for (std::size_t k = 1; k < p.size(); ++k) {
    const bool last = k + 1 == p.size();
    if (last || (p[k].first - p[k - 1].first != p[k + 1].first - p[k].first) ||
        (p[k].second - p[k - 1].second != p[k + 1].second - p[k].second)) {
      out.push_back(p[k]);
    }
  }
  return out;
}

// Ring half-widths (in steps) a plan closes: its north-east corners.
std::set<int64_t> rings_of(const std::vector<Lattice>& p) {
  std::set<int64_t> out;
  for (const Lattice& c : corners(p)) {
    if (c.first == c.second && c.first > 0) out.insert(c.first);
  }
  return out;
}

TEST(DdsaPlanner, OneRobotWalksEveryPointOfTheGridOnce) {
  // N = 1, g = 1, area +/-2.5: legs 1,1,2,2 then 3,3,4,4 then 5 (north, clipped at y = 2).
  const std::vector<Lattice> expected = {
      {0, 0},  {0, 1},   {1, 1},   {1, 0},   {1, -1}, {0, -1}, {-1, -1}, {-1, 0}, {-1, 1},
      {-1, 2}, {0, 2},   {1, 2},   {2, 2},   {2, 1},  {2, 0},  {2, -1},  {2, -2}, {1, -2},
      {0, -2}, {-1, -2}, {-2, -2}, {-2, -1}, {-2, 0}, {-2, 1}, {-2, 2}};
  EXPECT_EQ(plan_steps(1, 1, 0, 2.5), expected);
}

TEST(DdsaPlanner, TwoRobotsFirstCircuitsByHand) {
  // Robot 1 of 2: legs 1,1,2,2; then 2i + N = 4 north and east, 2i + 2N = 6 south and west.
  const std::vector<Lattice> one = {
      {0, 0},  {0, 1},  {1, 1},  {1, 0},  {1, -1}, {0, -1}, {-1, -1}, {-1, 0},  {-1, 1},
      {-1, 2}, {-1, 3}, {0, 3},  {1, 3},  {2, 3},  {3, 3},  {3, 2},   {3, 1},   {3, 0},
      {3, -1}, {3, -2}, {3, -3}, {2, -3}, {1, -3}, {0, -3}, {-1, -3}, {-2, -3}, {-3, -3}};
  EXPECT_EQ(plan_steps(1, 2, 2), one);
  // Robot 2 of 2: legs 2,2,4,4.
  const std::vector<Lattice> two = {{0, 0},  {0, 1},  {0, 2},  {1, 2},  {2, 2},   {2, 1},  {2, 0},
                                    {2, -1}, {2, -2}, {1, -2}, {0, -2}, {-1, -2}, {-2, -2}};
  EXPECT_EQ(plan_steps(2, 2, 1), two);
}

TEST(DdsaPlanner, ThreeRobotsCornersAndLegLengths) {
  // Robot 2 of 3: legs 2,2,4,4, then 2i + N = 7 and 2i + 2N = 10.
  const auto p = plan_steps(2, 3, 2);
  ASSERT_EQ(p.size(), 1u + 2 + 2 + 4 + 4 + 7 + 7 + 10 + 10);
  const std::vector<Lattice> expected = {{0, 2},  {2, 2}, {2, -2}, {-2, -2},
                                         {-2, 5}, {5, 5}, {5, -5}, {-5, -5}};
  EXPECT_EQ(corners(p), expected);
  EXPECT_EQ(p[2], Lattice(0, 2));
  EXPECT_EQ(p[12], Lattice(-2, -2));
  EXPECT_EQ(p[19], Lattice(-2, 5));
  EXPECT_EQ(p[46], Lattice(-5, -5));
  // Robots 1 and 3 of 3.
  EXPECT_EQ(corners(plan_steps(1, 3, 2)),
            (std::vector<Lattice>{
                {0, 1}, {1, 1}, {1, -1}, {-1, -1}, {-1, 4}, {4, 4}, {4, -4}, {-4, -4}}));
  EXPECT_EQ(corners(plan_steps(3, 3, 2)),
            (std::vector<Lattice>{
                {0, 3}, {3, 3}, {3, -3}, {-3, -3}, {-3, 6}, {6, 6}, {6, -6}, {-6, -6}}));
}

TEST(DdsaPlanner, SixRobotsThreeCircuitsByHand) {
  for (int64_t i = 1; i <= 6; ++i) {
    const int64_t a = i + 6, b = i + 12;  // ring half-widths of circuits 1 and 2
    const std::vector<Lattice> expected = {{0, i},  {i, i},   {i, -i}, {-i, -i}, {-i, a}, {a, a},
                                           {a, -a}, {-a, -a}, {-a, b}, {b, b},   {b, -b}, {-b, -b}};
    EXPECT_EQ(corners(plan_steps(static_cast<int>(i), 6, 3)), expected) << "robot " << i;
  }
}

TEST(DdsaPlanner, PlansStartAtTheNestAndStepExactlyOneGap) {
  const double g = 0.16;
  for (int n : {1, 2, 6, 13, 30}) {
    for (int i = 1; i <= n; ++i) {
      const auto plan = plan_spiral({i, n, g, 4.9, 0});
      ASSERT_FALSE(plan.empty());
      EXPECT_EQ(plan.front(), (Vec2{0.0, 0.0}));
      // In a square area only the last circuit is clipped, at its top: no jump in a plan.
      for (std::size_t k = 1; k < plan.size(); ++k) {
        ASSERT_NEAR(distance(plan[k], plan[k - 1]), g, 1e-12) << n << " robots, robot " << i;
      }
    }
  }
}

TEST(DdsaPlanner, RingsInterleaveOneGapApartWithoutSharing) {
  const double g = 0.16;
  const int64_t outermost = static_cast<int64_t>(std::floor(4.9 / g));  // 30 rings inside
  for (int n : {1, 2, 3, 6, 7, 30}) {
    std::set<int64_t> all;
    for (int i = 1; i <= n; ++i) {
      const std::set<int64_t> rings = rings_of(steps_of(plan_spiral({i, n, g, 4.9, 0}), g));
      // Robot i's rings are i, i + N, i + 2N, ... out to the edge.
      int64_t w = i;
      for (int64_t r : rings) {
        EXPECT_EQ(r, w) << n << " robots, robot " << i;
        w += n;
      }
      EXPECT_GT(w, outermost) << "robot " << i << " of " << n << " stops short of the edge";
      for (int64_t r : rings) EXPECT_TRUE(all.insert(r).second) << "ring " << r << " shared";
    }
    // Together: every ring 1..30, each g from the next.
    ASSERT_EQ(all.size(), static_cast<std::size_t>(outermost)) << n << " robots";
    EXPECT_EQ(*all.begin(), 1);
    EXPECT_EQ(*all.rbegin(), outermost);
  }
}

TEST(DdsaPlanner, PlansTogetherVisitEveryLatticePointOfTheArea) {
  const double g = 0.16, area = 4.9;
  const int64_t m = static_cast<int64_t>(std::floor(area / g));
  for (int n : {1, 2, 3, 6, 10, 30}) {
    std::set<Lattice> seen;
    for (int i = 1; i <= n; ++i) {
      const auto plan = plan_spiral({i, n, g, area, 0});
      for (Vec2 p : plan) {
        EXPECT_LE(std::abs(p.x), area);
        EXPECT_LE(std::abs(p.y), area);
      }
      for (const Lattice& q : steps_of(plan, g)) seen.insert(q);
    }
    EXPECT_EQ(seen.size(), static_cast<std::size_t>((2 * m + 1) * (2 * m + 1))) << n << " robots";
  }
}

TEST(DdsaPlanner, CircuitLimitReproducesTheOriginalsFourCircuits) {
  const double g = 0.16;
  for (int i = 1; i <= 6; ++i) {
    const auto p = steps_of(plan_spiral({i, 6, g, 4.9, 4}), g);
    int64_t legs = 2 * i + 2 * 2 * i;  // circuit 0
    for (int64_t j = 1; j < 4; ++j) legs += 2 * (2 * i + (2 * j - 1) * 6) + 2 * (2 * i + 12 * j);
    EXPECT_EQ(p.size(), static_cast<std::size_t>(1 + legs));
    // The outermost ring is (i + 18) g: up to 3.84 m, the outer metre left unsearched.
    EXPECT_EQ(*rings_of(p).rbegin(), i + 18);
  }
}

TEST(DdsaPlanner, ARobotBeyondTheOutermostRingSearchesItsFirstLegOnly) {
  // 40 robots with g = 0.16: robot 35's first ring (5.6 m) is outside; it keeps the part of
  // its first (north) leg that is inside.
  const auto p = steps_of(plan_spiral({35, 40, 0.16, 4.9, 0}), 0.16);
  ASSERT_EQ(p.size(), 31u);
  EXPECT_EQ(p.back(), Lattice(0, 30));
}

TEST(DdsaPlanner, RejectsInvalidArguments) {
  EXPECT_THROW(plan_spiral({0, 6, 0.16, 4.9, 0}), UserError);
  EXPECT_THROW(plan_spiral({7, 6, 0.16, 4.9, 0}), UserError);
  EXPECT_THROW(plan_spiral({1, 6, 0.0, 4.9, 0}), UserError);
  EXPECT_THROW(plan_spiral({1, 6, 0.16, -1.0, 0}), UserError);
  EXPECT_THROW(plan_spiral({1, 6, 0.16, 4.9, -1}), UserError);
}

}  // namespace
}  // namespace forage
