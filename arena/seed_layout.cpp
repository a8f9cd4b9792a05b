#include "arena/seed_layout.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "common/error.hpp"

namespace forage {
namespace {

// Sparse grid of placed seeds for the spacing test: cells of the separation distance, so a
// conflicting seed is always in one of the 3 x 3 cells around a candidate.
class PlacementGrid {
 public:
  explicit PlacementGrid(double cell) : cell_(cell > 0 ? cell : 1.0) {}

  bool clear_of_all(Vec2 p, double separation) const {
    if (separation <= 0) return true;
    const int64_t cx = cell_of(p.x), cy = cell_of(p.y);
    for (int64_t dx = -1; dx <= 1; ++dx) {
      for (int64_t dy = -1; dy <= 1; ++dy) {
        auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (Vec2 q : it->second) {
          if (distance2(p, q) < separation * separation) return false;
        }
      }
    }
    return true;
  }

  void add(Vec2 p) { cells_[key(cell_of(p.x), cell_of(p.y))].push_back(p); }

 private:
  int64_t cell_of(double v) const { return static_cast<int64_t>(std::floor(v / cell_)); }
  static uint64_t key(int64_t x, int64_t y) {
    return (static_cast<uint64_t>(x) << 32) ^ (static_cast<uint64_t>(y) & 0xffffffffULL);
  }
  double cell_;
  std::unordered_map<uint64_t, std::vector<Vec2>> cells_;
};

// A Poisson cluster process: the centres first (uniform in the bound), then each centre's
// seeds around it in turn.
std::vector<Vec2> place_poisson_clusters(const WorldConfig& config, const Distribution& d,
                                         Rng& rng) {
  const PoissonClusters& pc = d.poisson;
  const double bound = config.seed_bound_m;
  const double separation = config.seed_separation_m;
  const double clearance2 = config.nest_clearance_m * config.nest_clearance_m;
  std::vector<Vec2> centres;
  for (int c = 0; c < pc.centres; ++c)
    centres.push_back({rng.uniform(-bound, bound), rng.uniform(-bound, bound)});
  std::vector<Vec2> seeds;
  seeds.reserve(d.seed_count());
  PlacementGrid grid(separation);
  for (int c = 0; c < pc.centres; ++c) {
    for (int k = 0; k < pc.seeds_per_centre; ++k) {
      bool placed = false;
      for (int attempt = 0; attempt < config.placement_attempts && !placed; ++attempt) {
        const Vec2 p{centres[c].x + rng.normal(0.0, pc.spread_m),
                     centres[c].y + rng.normal(0.0, pc.spread_m)};
        if (std::abs(p.x) > bound || std::abs(p.y) > bound || p.norm2() < clearance2 ||
            !grid.clear_of_all(p, separation)) {
          continue;
        }
        grid.add(p);
        seeds.push_back(p);
        placed = true;
      }
      if (!placed) {
        fail(
            "distribution '{}': could not place seed {} of cluster {} after {} attempts (a "
            "spread too small for its seeds, or a centre near the nest?)",
            d.name, k + 1, c + 1, config.placement_attempts);
      }
    }
  }
  return seeds;
}

}  // namespace

std::vector<Vec2> place_seeds(const WorldConfig& config, const Distribution& distribution,
                              Rng& rng) {
  if (distribution.poisson.centres > 0) return place_poisson_clusters(config, distribution, rng);
  const double bound = config.seed_bound_m;
  const double spacing = config.cluster_spacing_m;
  const double separation = config.seed_separation_m;
  const double clearance2 = config.nest_clearance_m * config.nest_clearance_m;
  std::vector<Vec2> seeds;
  seeds.reserve(distribution.seed_count());
  PlacementGrid grid(separation);
  std::vector<Vec2> candidate;

  for (const ClusterGroup& group : distribution.clusters) {
    const double extent = (group.side - 1) * spacing;
    if (group.side > 1 && spacing < separation) {
      fail("distribution '{}': cluster spacing {} m is below the seed separation {} m",
           distribution.name, spacing, separation);
    }
    if (extent > 2 * bound) {
      fail("distribution '{}': a {}x{} cluster ({} m wide) does not fit inside +/-{} m",
           distribution.name, group.side, group.side, extent, bound);
    }
    for (int c = 0; c < group.count; ++c) {
      bool placed = false;
      for (int attempt = 0; attempt < config.placement_attempts && !placed; ++attempt) {
        const double x0 = rng.uniform(-bound, bound - extent);
        const double y0 = rng.uniform(-bound, bound - extent);
        candidate.clear();
        bool ok = true;
        for (int i = 0; i < group.side && ok; ++i) {
          for (int j = 0; j < group.side && ok; ++j) {
            const Vec2 p{x0 + i * spacing, y0 + j * spacing};
            ok = p.norm2() >= clearance2 && grid.clear_of_all(p, separation);
            candidate.push_back(p);
          }
        }
        if (!ok) continue;
        for (Vec2 p : candidate) {
          grid.add(p);
          seeds.push_back(p);
        }
        placed = true;
      }
      if (!placed) {
        fail(
            "distribution '{}': could not place {}x{} cluster {} of {} after {} attempts "
            "(too many seeds for the arena?)",
            distribution.name, group.side, group.side, c + 1, group.count,
            config.placement_attempts);
      }
    }
  }
  return seeds;
}

}  // namespace forage
