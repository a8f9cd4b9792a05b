// The arena's look-up structures: neighbour lists (grid and all-pairs builders), and the
// pheromone field's look-up hint. Each fast path is checked against a plain scan.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "arena/pheromones.hpp"
#include "arena/spatial_grid.hpp"
#include "arena/square_mask.hpp"
#include "arena/world.hpp"
#include "common/rng.hpp"
#include "tests/simd_levels.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

// Points uniform in the arena, plus a crowd packed around the origin (many per cell), plus a
// few outside it (clamped into the border cells).
std::vector<Vec2> test_points(uint64_t seed, int uniform, int crowd) {
  Rng rng(seed);
  std::vector<Vec2> p;
  for (int i = 0; i < uniform; ++i) p.push_back({rng.uniform(-5, 5), rng.uniform(-5, 5)});
  for (int i = 0; i < crowd; ++i) p.push_back({rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4)});
  p.push_back({5.3, -5.2});
  p.push_back({-5.01, 4.99});
  return p;
}

std::vector<std::vector<int>> lists_of(const NeighbourLists& n, std::size_t count) {
  std::vector<std::vector<int>> out;
  for (std::size_t i = 0; i < count; ++i) out.emplace_back(n.of(i).begin(), n.of(i).end());
  return out;
}

TEST(NeighbourLists, HoldExactlyThePointsWithinTheSquare) {
  const double half = 0.27;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const auto points = test_points(seed, 40, 25);
    DynamicGrid grid(5.0, 2 * half);
    grid.rebuild(points);
    NeighbourLists near;
    near.build(grid, points.size(), half);
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::vector<int> expected;
      for (std::size_t j = 0; j < points.size(); ++j) {
        if (j != i && std::abs(points[j].x - points[i].x) <= half &&
            std::abs(points[j].y - points[i].y) <= half) {
          expected.push_back(static_cast<int>(j));
        }
      }
      std::vector<int> got(near.of(i).begin(), near.of(i).end());
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, expected) << "point " << i << ", seed " << seed;
    }
  }
}

TEST(NeighbourLists, PairBuilderGivesTheGridsListsInTheGridsOrder) {
  const double half = 0.27;
  Rng jitter(17);
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    // Swarms up to the pair builder's limit, some all in one crowd, where the order within a
    // list matters; each moved a little between builds, as robots are between ticks (the
    // builder keeps its x order from one build to the next).
    auto points = test_points(seed, static_cast<int>(seed * 7 % 40), static_cast<int>(seed % 23));
    ASSERT_LE(points.size(), NeighbourLists::kMaxPairPoints);
    NeighbourLists by_pairs;
    for (int build = 0; build < 4; ++build) {
      DynamicGrid grid(5.0, 2 * half);
      grid.rebuild(points);
      NeighbourLists by_grid;
      by_grid.build(grid, points.size(), half);
      by_pairs.build_by_pairs(grid.geometry(), points, half);
      EXPECT_EQ(lists_of(by_pairs, points.size()), lists_of(by_grid, points.size()))
          << "seed " << seed << ", build " << build;
      EXPECT_EQ(by_pairs.half_width(), half);
      for (Vec2& p : points) p = {p.x + jitter.uniform(-0.2, 0.2), p.y + jitter.uniform(-0.2, 0.2)};
    }
  }
}

// The vector path against the plain comparisons, with points on the square's edges (where the
// rounding of the difference decides), just beyond them, and the NaN padding (never inside).
void check_square_masks() {
  Rng rng(5);
  const double half = 0.25;
  for (std::size_t count = 1; count <= 64; ++count) {
    const std::size_t padded = square_mask_padded(count);
    std::vector<double> xs(padded, std::nan("")), ys(padded, std::nan(""));
    // Point 0 is the centre the others are placed around.
    const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1);
    xs[0] = x, ys[0] = y;
    for (std::size_t j = 1; j < count; ++j) {
      switch (j % 4) {
        case 0:
          xs[j] = x + half, ys[j] = y - half;
          break;
        case 1:
          xs[j] = std::nextafter(x - half, -9.0), ys[j] = y;
          break;
        default:
          xs[j] = x + rng.uniform(-0.4, 0.4), ys[j] = y + rng.uniform(-0.4, 0.4);
      }
    }
    // Every row of the pair test at once: row i is the square around point i.
    std::vector<uint64_t> rows(count);
    square_masks(xs.data(), ys.data(), count, padded, half, rows.data());
    for (std::size_t i = 0; i < count; ++i) {
      uint64_t row = 0;
      for (std::size_t j = 0; j < count; ++j) {
        row |= uint64_t{std::abs(xs[j] - xs[i]) <= half && std::abs(ys[j] - ys[i]) <= half} << j;
      }
      EXPECT_EQ(rows[i], row) << count << " points, row " << i;
    }
  }
}

TEST(SquareMask, MatchesThePlainTestBitForBitAtEverySimdLevel) {
  at_every_simd_level(check_square_masks);
}

TEST(Pheromones, HintChangesNoAnswer) {
  PheromoneField f(5.0, 0.0382, 0.001, 16);
  Rng rng(3);
  // A trail and scattered markers, laid over time so that some expire.
  int64_t tick = 0;
  for (int k = 0; k < 4000; ++k, tick += 2) {
    f.lay({-3 + 0.0015 * k, std::sin(0.003 * k)}, tick);
    if (k % 3 == 0) f.lay({rng.uniform(-5, 5), rng.uniform(-5, 5)}, tick);
    f.expire(tick);
  }
  ASSERT_GT(f.size(), 100u);
  int64_t hint = -1;
  int found = 0;
  for (int q = 0; q < 5000; ++q) {
    // A walker along the live end of the trail, on it and beside it, so that the hint is often
    // right and often stale.
    const int k = 2700 + q / 4;
    const Vec2 p{-3 + 0.0015 * k + rng.uniform(-0.05, 0.05),
                 std::sin(0.003 * k) + rng.uniform(-0.15, 0.15)};
    for (double radius : {0.05, 0.1}) {
      const bool plain = f.any_within(p, radius);
      EXPECT_EQ(f.any_within(p, radius, &hint), plain) << "query " << q;
      found += plain;
    }
    if (q % 50 == 0) f.expire(tick += 4);  // markers the hint may point at expire
  }
  EXPECT_GT(found, 1000);  // the walk does follow the trail
  EXPECT_LT(found, 9000);  // and leaves it
}

TEST(Sensors, ObstacleAndSectorsAreTheSameAloneOrTogether) {
  const WorldConfig c;
  Rng rng(9);
  std::vector<RobotPose> poses;
  for (int i = 0; i < 40; ++i) {
    // Crowded and near the walls, so robots see robots and walls.
    const double x = i < 20 ? rng.uniform(-0.8, 0.8) : rng.uniform(4.6, 4.9);
    poses.push_back(RobotPose::at({x, rng.uniform(-0.8, 0.8)}, rng.uniform(-kPi, kPi)));
  }
  auto w = testing::scripted_world(c, {}, poses);
  std::vector<RobotObservation> full(poses.size()), alone(poses.size()), sectors(poses.size());
  StepContext context(*w);
  w->observe(kSenseRange | kSenseObstacle, full, context);
  w->observe(kSenseObstacle, alone, context);
  w->observe(kSenseRange, sectors, context);
  int seen = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(alone[i].obstacle_gap_m, full[i].obstacle_gap_m) << i;
    EXPECT_EQ(alone[i].obstacle_direction, full[i].obstacle_direction) << i;
    EXPECT_EQ(sectors[i].obstacle_gap_m, std::numeric_limits<double>::infinity()) << i;
    for (int s = 0; s < 4; ++s) {
      EXPECT_EQ(alone[i].inputs[kInRangeFront + s], 0.0f);
      EXPECT_EQ(sectors[i].inputs[kInRangeFront + s], full[i].inputs[kInRangeFront + s]);
    }
    seen += std::isfinite(full[i].obstacle_gap_m);
  }
  EXPECT_GT(seen, 10);
}

}  // namespace
}  // namespace forage
