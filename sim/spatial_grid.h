#pragma once
// The spatial index of the simulator (docs/simulator.md, "Spatial index"): a uniform grid that
// files points or boxes by cell, and per-robot neighbour lists built with it. A query costs
// what the neighbourhood costs, not the swarm. Every list it gives is in ascending item order,
// so sums over neighbours are taken in the same order as a loop over all robots would.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "bt/vec2.h"
#include "sim/scenario.h"

namespace swarmbt::sim {

/// A uniform grid of square cells over a rectangle. Items are filed by index; each cell lists
/// its items in ascending index order. Places outside the rectangle belong to its border cells
/// (a box is filed in the clamped range of cells it touches), so no item is ever lost.
class SpatialGrid {
 public:
  /// An axis-aligned box of the global frame, metres.
  struct Box {
    double xmin_m = 0, ymin_m = 0, xmax_m = 0, ymax_m = 0;
  };

  /// Covers `region` with cells of side `cell_m` (> 0) and empties the grid.
  void reset(const Region& region, double cell_m);
  /// Files item i in the cell of points[i] (replacing what was filed before).
  void buildPoints(std::span<const bt::Vec2> points);
  /// Files item i in every cell that boxes[i] touches (replacing what was filed before).
  void buildBoxes(std::span<const Box> boxes);

  /// The items filed in the cell that holds p, ascending.
  std::span<const std::uint32_t> cellAt(bt::Vec2 p) const;
  /// Calls f(item) for every item filed in a cell touched by the box p ± reach_m: cell by
  /// cell, ascending within a cell. A point item is reported once.
  template <class F>
  void forEachNear(bt::Vec2 p, double reach_m, F&& f) const {
    const int c0 = column(p.x - reach_m), c1 = column(p.x + reach_m);
    const int r0 = row(p.y - reach_m), r1 = row(p.y + reach_m);
    for (int r = r0; r <= r1; ++r)
      for (const std::uint32_t item : cells(r, c0, c1)) f(item);
  }

  int columns() const { return columns_; }
  int rows() const { return rows_; }
  /// The items filed in cells (row, first) .. (row, last) (in the grid), cell by cell.
  std::span<const std::uint32_t> cells(int row, int first, int last) const {
    const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_);
    return {items_.data() + start_[base + static_cast<std::size_t>(first)],
            items_.data() + start_[base + static_cast<std::size_t>(last) + 1]};
  }

 private:
  // The cell column (row) of x (y), clamped to the grid; NaN gives the last one. Truncation
  // is floor here: the value is not negative.
  int column(double x) const {
    const double c = (x - x0_m_) * invCell_;
    return c < 0 ? 0 : !(c < columns_) ? columns_ - 1 : static_cast<int>(c);
  }
  int row(double y) const {
    const double r = (y - y0_m_) * invCell_;
    return r < 0 ? 0 : !(r < rows_) ? rows_ - 1 : static_cast<int>(r);
  }
  void fill(std::size_t count);  // start_ from counts_, then the items in ascending order

  double x0_m_ = 0, y0_m_ = 0, invCell_ = 1;
  int columns_ = 1, rows_ = 1;
  std::vector<std::uint32_t> start_;  // per cell (row-major) and one past: offsets into items_
  std::vector<std::uint32_t> items_;
  std::vector<std::uint32_t> counts_;                 // scratch
  std::vector<std::array<int, 4>> spans_;             // scratch: c0, c1, r0, r1 per item
};

/// For every robot, the other robots whose centres are within a range of its own, in
/// ascending index order (a compressed table: one flat list and offsets).
class NeighbourLists {
 public:
  /// n robots without neighbours.
  void clear(std::size_t n);
  /// Robot j is a neighbour of robot i iff j != i and |p_j − p_i|² <= range_m², computed as
  /// (p_j − p_i).x² + (p_j − p_i).y² (the same number for (i, j) and (j, i)). `grid` must be
  /// built from `positions` with cells of at least range_m.
  void build(std::span<const bt::Vec2> positions, double range_m, const SpatialGrid& grid);

  std::size_t size() const { return start_.empty() ? 0 : start_.size() - 1; }
  /// The neighbours of robot i, ascending.
  std::span<const std::uint32_t> of(std::size_t i) const {
    return {list_.data() + start_[i], list_.data() + start_[i + 1]};
  }

 private:
  std::vector<std::uint32_t> start_{0};
  std::vector<std::uint32_t> list_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs_;  // scratch: (i, j), i < j
  std::vector<std::uint32_t> count_;                             // scratch
};

}  // namespace swarmbt::sim
