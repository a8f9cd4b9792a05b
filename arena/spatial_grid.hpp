#pragma once
// Uniform grids over the arena, so that neighbour look-ups cost O(1) per query whatever the
// number of robots, seeds or pheromones.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

#include "arena/geometry.hpp"
#include "arena/square_mask.hpp"

namespace forage {

// Cell geometry shared by the grids: square cells covering [-half, half]^2; points outside are
// clamped into the border cells (they can only be there transiently, or as queries).
class GridGeometry {
 public:
  GridGeometry() = default;
  // The cell count is capped so that a huge arena does not cost memory per square metre.
  GridGeometry(double half_extent, double min_cell, int max_cells_per_side = 2048) {
    dim_ =
        std::clamp(static_cast<int>(std::floor(2 * half_extent / min_cell)), 1, max_cells_per_side);
    half_ = half_extent;
    inv_cell_ = dim_ / (2 * half_extent);
  }
  int dim() const { return dim_; }
  int cell_count() const { return dim_ * dim_; }
  int coord(double v) const {
    return std::clamp(static_cast<int>((v + half_) * inv_cell_), 0, dim_ - 1);
  }
  int cell_of(Vec2 p) const { return coord(p.y) * dim_ + coord(p.x); }

  // The cells that overlap the square of half-width r around p: columns x0..x1, rows y0..y1.
  struct Range {
    int x0, x1, y0, y1;
  };
  Range cells_near(Vec2 p, double r) const {
    return {coord(p.x - r), coord(p.x + r), coord(p.y - r), coord(p.y + r)};
  }

  // Calls f(cell) for every cell that overlaps the square of half-width r around p.
  template <typename F>
  void for_each_cell_near(Vec2 p, double r, F&& f) const {
    const Range c = cells_near(p, r);
    for (int cy = c.y0; cy <= c.y1; ++cy) {
      for (int cx = c.x0; cx <= c.x1; ++cx) f(cy * dim_ + cx);
    }
  }

 private:
  int dim_ = 1;
  double half_ = 1.0;
  double inv_cell_ = 0.5;
};

// One bit per cell, row by row, set for the cells that hold something: a look-up skips empty
// cells a word at a time (most seed cells are empty: seeds are clustered, then collected).
// Cells are visited row by row, left to right, as a plain double loop would.
class CellBits {
 public:
  CellBits() = default;
  explicit CellBits(int dim)
      : dim_(dim), words_((dim + 63) / 64), bits_(static_cast<std::size_t>(words_) * dim, 0) {}

  void set(int cx, int cy) { word(cx, cy) |= uint64_t{1} << (cx & 63); }
  void clear(int cx, int cy) { word(cx, cy) &= ~(uint64_t{1} << (cx & 63)); }

  // Calls stop(cell) for the set cells of the range until it returns true; returns whether it did.
  template <typename F>
  bool find_set(GridGeometry::Range r, F&& stop) const {
    for (int cy = r.y0; cy <= r.y1; ++cy) {
      const uint64_t* row = bits_.data() + static_cast<std::size_t>(cy) * words_;
      for (int cx = r.x0; cx <= r.x1;) {
        const uint64_t rest = row[cx >> 6] >> (cx & 63);
        if (rest == 0) {
          cx = (cx | 63) + 1;  // nothing more in this word
          continue;
        }
        cx += std::countr_zero(rest);
        if (cx > r.x1) break;
        if (stop(cy * dim_ + cx)) return true;
        ++cx;
      }
    }
    return false;
  }

  template <typename F>
  void for_each_set(GridGeometry::Range r, F&& f) const {
    find_set(r, [&](int cell) {
      f(cell);
      return false;
    });
  }

 private:
  uint64_t& word(int cx, int cy) { return bits_[static_cast<std::size_t>(cy) * words_ + cx / 64]; }

  int dim_ = 1;
  int words_ = 1;
  std::vector<uint64_t> bits_;
};

// Points that move every tick (robots): rebuilt each tick in O(n), clearing only the cells it
// used. Within a cell, points are visited in increasing index order (deterministic).
class DynamicGrid {
 public:
  DynamicGrid() = default;
  DynamicGrid(double half_extent, double min_cell)
      : geom_(half_extent, min_cell), head_(geom_.cell_count(), -1) {}

  // Indexes the points (any type with a .position or a Vec2, via `position_of`).
  template <typename T, typename PositionOf>
  void rebuild(const std::vector<T>& items, PositionOf&& position_of) {
    points_.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) points_[i] = position_of(items[i]);
    index();
  }
  void rebuild(const std::vector<Vec2>& points) {
    points_ = points;
    index();
  }
  // The indexed position of point i (as it was at the last rebuild).
  Vec2 point(std::size_t i) const { return points_[i]; }
  const GridGeometry& geometry() const { return geom_; }

  template <typename F>
  void for_each_near(Vec2 p, double r, F&& f) const {
    // A robot's few neighbour cells are seldom empty enough for CellBits to pay.
    geom_.for_each_cell_near(p, r, [&](int c) {
      for (int i = head_[c]; i >= 0; i = next_[i]) f(i);
    });
  }

 private:
  void index() {
    for (int c : used_) head_[c] = -1;
    used_.clear();
    next_.resize(points_.size());  // every entry is written below
    // Insert in reverse so that each cell's list runs in increasing index order.
    for (int i = static_cast<int>(points_.size()) - 1; i >= 0; --i) {
      const int c = geom_.cell_of(points_[i]);
      if (head_[c] < 0) used_.push_back(c);
      next_[i] = head_[c];
      head_[c] = i;
    }
  }

  GridGeometry geom_;
  std::vector<Vec2> points_;
  std::vector<int> head_;
  std::vector<int> next_;
  std::vector<int> used_;
};

// For every indexed point, the other points within the square of half-width `half_width`
// around it (per-axis distance at most that), in the grid's visiting order. Built once per tick
// and shared by the range sensors and the kinematic engine's contact search, which would
// otherwise each walk the grid. A query over a smaller square finds its points here in the same
// order (its cells are a sub-rectangle of these, visited row by row), among farther ones that
// its distance test drops, so sharing changes no result. The square test keeps the lists short
// in a crowd: the grid's cells are twice the half-width, so they hold four times its area.
class NeighbourLists {
 public:
  void build(const DynamicGrid& grid, std::size_t count, double half_width) {
    half_width_ = half_width;
    start_.resize(count + 1);
    // Every candidate is written and kept only if it passes, without a branch: in a crowd a
    // quarter of them pass, at random, which a branch would mispredict.
    std::size_t n = 0;
    for (std::size_t i = 0; i < count; ++i) {
      start_[i] = static_cast<int>(n);
      const Vec2 p = grid.point(i);
      grid.for_each_near(p, half_width, [&](int j) {
        if (n == items_.size()) items_.resize(2 * n + 64);
        const Vec2 q = grid.point(static_cast<std::size_t>(j));
        items_[n] = j;
        const bool near_x = std::abs(q.x - p.x) <= half_width;
        const bool near_y = std::abs(q.y - p.y) <= half_width;
        n += (static_cast<std::size_t>(j) != i) & near_x & near_y;
      });
    }
    start_[count] = static_cast<int>(n);
  }

  // The same lists as build() over a grid of geometry `cells` holding `points`, for a few
  // points: every pair is tested, and each list sorted into the grid's visiting order (by cell,
  // row by row, then by index), with no grid to fill. Cheaper than build() for a small swarm,
  // whose neighbour cells are almost all empty.
  static constexpr std::size_t kMaxPairPoints = 64;  // build_by_pairs: one bit per point
  void build_by_pairs(const GridGeometry& cells, std::span<const Vec2> points, double half_width) {
    half_width_ = half_width;
    const std::size_t count = points.size();
    if (count > kMaxPairPoints) throw std::logic_error("build_by_pairs: too many points");
    start_.resize(count + 1);
    cell_.resize(count);
    // Padded with NaN, which no square holds, to whole vectors for square_mask.
    const std::size_t padded = square_mask_padded(count);
    xs_.assign(padded, std::numeric_limits<double>::quiet_NaN());
    ys_.assign(padded, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < count; ++i) {
      cell_[i] = cells.cell_of(points[i]);
      xs_[i] = points[i].x;
      ys_[i] = points[i].y;
    }
    // Every pair tested without branches (bit j of hits[i]: j is i's neighbour); then each
    // point's few hits sorted in.
    uint64_t hits[kMaxPairPoints];
    square_masks(xs_.data(), ys_.data(), count, padded, half_width, hits);
    for (std::size_t i = 0; i < count; ++i) hits[i] &= ~(uint64_t{1} << i);
    items_.clear();
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t first = items_.size();
      start_[i] = static_cast<int>(first);
      for (uint64_t h = hits[i]; h != 0; h &= h - 1) {
        const int j = std::countr_zero(h);
        // Insertion by cell; indices arrive in increasing order, so ties stay in that order.
        std::size_t k = items_.size();
        items_.push_back(j);
        for (; k > first && cell_[items_[k - 1]] > cell_[j]; --k) items_[k] = items_[k - 1];
        items_[k] = j;
      }
    }
    start_[count] = static_cast<int>(items_.size());
  }

  double half_width() const { return half_width_; }
  std::span<const int> of(std::size_t i) const {
    return {items_.data() + start_[i], items_.data() + start_[i + 1]};
  }

 private:
  double half_width_ = 0.0;
  std::vector<int> start_;
  std::vector<int> items_;
  // build_by_pairs: each point's cell and coordinates.
  std::vector<int> cell_;
  std::vector<double> xs_, ys_;
};

// Points fixed for a whole trial (seeds), stored cell by cell (compressed rows). A point can be
// retired (a seed picked up): look-ups then skip the cells whose points are all retired, but
// still visit retired points in the other cells, so callers keep their own flag per point.
class StaticGrid {
 public:
  StaticGrid() = default;
  StaticGrid(double half_extent, double min_cell, const std::vector<Vec2>& points)
      : geom_(half_extent, min_cell),
        start_(geom_.cell_count() + 1, 0),
        cell_(points.size()),
        live_(geom_.cell_count(), 0),
        occupied_(geom_.dim()) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      cell_[i] = geom_.cell_of(points[i]);
      ++start_[cell_[i] + 1];
      if (live_[cell_[i]]++ == 0) occupied_.set(cell_[i] % geom_.dim(), cell_[i] / geom_.dim());
    }
    for (int c = 0; c < geom_.cell_count(); ++c) start_[c + 1] += start_[c];
    items_.resize(points.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i) items_[fill[cell_[i]]++] = static_cast<int>(i);
  }

  // Point i no longer needs to be found (call once per point).
  void retire(int i) {
    const int c = cell_[i];
    if (--live_[c] == 0) occupied_.clear(c % geom_.dim(), c / geom_.dim());
  }

  template <typename F>
  void for_each_near(Vec2 p, double r, F&& f) const {
    occupied_.for_each_set(geom_.cells_near(p, r), [&](int c) {
      for (int k = start_[c]; k < start_[c + 1]; ++k) f(items_[k]);
    });
  }
  // Calls stop(i) for the points near p until it returns true; returns whether it did.
  template <typename F>
  bool find_near(Vec2 p, double r, F&& stop) const {
    return occupied_.find_set(geom_.cells_near(p, r), [&](int c) {
      for (int k = start_[c]; k < start_[c + 1]; ++k) {
        if (stop(items_[k])) return true;
      }
      return false;
    });
  }

 private:
  GridGeometry geom_;
  std::vector<int> start_;
  std::vector<int> items_;
  std::vector<int> cell_;  // of each point
  std::vector<int> live_;  // points not retired, per cell
  CellBits occupied_;      // cells with a point not retired
};

}  // namespace forage
