#pragma once
// Uniform grids over the arena, so that neighbour look-ups cost O(1) per query whatever the
// number of robots, seeds or pheromones.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "arena/geometry.hpp"

namespace forage {

// Cell geometry shared by the grids: square cells covering [-half, half]^2; points outside are
// clamped into the border cells (they can only be there transiently, or as queries).
class GridGeometry {
 public:
  GridGeometry() = default;
  // The cell count is capped so that a huge arena does not cost memory per square metre.
  GridGeometry(double half_extent, double min_cell, int max_cells_per_side = 2048) {
    dim_ = std::clamp(static_cast<int>(std::floor(2 * half_extent / min_cell)), 1,
                      max_cells_per_side);
    half_ = half_extent;
    inv_cell_ = dim_ / (2 * half_extent);
  }
  int dim() const { return dim_; }
  int cell_count() const { return dim_ * dim_; }
  int coord(double v) const {
    return std::clamp(static_cast<int>((v + half_) * inv_cell_), 0, dim_ - 1);
  }
  int cell_of(Vec2 p) const { return coord(p.y) * dim_ + coord(p.x); }

  // Calls f(cell) for every cell that overlaps the square of half-width r around p.
  template <typename F>
  void for_each_cell_near(Vec2 p, double r, F&& f) const {
    const int x0 = coord(p.x - r), x1 = coord(p.x + r);
    const int y0 = coord(p.y - r), y1 = coord(p.y + r);
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) f(cy * dim_ + cx);
    }
  }

 private:
  int dim_ = 1;
  double half_ = 1.0;
  double inv_cell_ = 0.5;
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

  template <typename F>
  void for_each_near(Vec2 p, double r, F&& f) const {
    geom_.for_each_cell_near(p, r, [&](int c) {
      for (int i = head_[c]; i >= 0; i = next_[i]) f(i);
    });
  }

 private:
  void index() {
    for (int c : used_) head_[c] = -1;
    used_.clear();
    next_.assign(points_.size(), -1);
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

// Points fixed for a whole trial (seeds), stored cell by cell (compressed rows). Removal is the
// caller's business (a flag per point); the grid only answers "which points are near".
class StaticGrid {
 public:
  StaticGrid() = default;
  StaticGrid(double half_extent, double min_cell, const std::vector<Vec2>& points)
      : geom_(half_extent, min_cell), start_(geom_.cell_count() + 1, 0) {
    std::vector<int> cell(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      cell[i] = geom_.cell_of(points[i]);
      ++start_[cell[i] + 1];
    }
    for (int c = 0; c < geom_.cell_count(); ++c) start_[c + 1] += start_[c];
    items_.resize(points.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i) items_[fill[cell[i]]++] = static_cast<int>(i);
  }

  template <typename F>
  void for_each_near(Vec2 p, double r, F&& f) const {
    geom_.for_each_cell_near(p, r, [&](int c) {
      for (int k = start_[c]; k < start_[c + 1]; ++k) f(items_[k]);
    });
  }

 private:
  GridGeometry geom_;
  std::vector<int> start_;
  std::vector<int> items_;
};

}  // namespace forage
