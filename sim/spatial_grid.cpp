#include "sim/spatial_grid.h"

#include <algorithm>
#include <cmath>

namespace swarmbt::sim {

void SpatialGrid::reset(const Region& region, double cell_m) {
  x0_m_ = region.xmin_m;
  y0_m_ = region.ymin_m;
  invCell_ = 1.0 / cell_m;
  columns_ = std::max(1, static_cast<int>(std::ceil((region.xmax_m - region.xmin_m) * invCell_)));
  rows_ = std::max(1, static_cast<int>(std::ceil((region.ymax_m - region.ymin_m) * invCell_)));
  start_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_) + 1, 0);
  items_.clear();
}

void SpatialGrid::fill(std::size_t count) {
  // Counting sort: offsets from the counts, then every item in ascending order into its cells.
  const std::size_t cells = start_.size() - 1;
  std::uint32_t sum = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    start_[c] = sum;
    sum += counts_[c];
  }
  start_[cells] = sum;
  items_.resize(sum);
  std::copy(start_.begin(), start_.end() - 1, counts_.begin());  // next free slot per cell
  for (std::size_t i = 0; i < count; ++i) {
    const auto& s = spans_[i];
    for (int r = s[2]; r <= s[3]; ++r)
      for (int c = s[0]; c <= s[1]; ++c)
        items_[counts_[static_cast<std::size_t>(r) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(c)]++] =
            static_cast<std::uint32_t>(i);
  }
}

void SpatialGrid::buildPoints(std::span<const bt::Vec2> points) {
  counts_.assign(start_.size() - 1, 0);
  spans_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int c = column(points[i].x), r = row(points[i].y);
    spans_[i] = {c, c, r, r};
    ++counts_[static_cast<std::size_t>(r) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(c)];
  }
  fill(points.size());
}

void SpatialGrid::buildBoxes(std::span<const Box> boxes) {
  counts_.assign(start_.size() - 1, 0);
  spans_.resize(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Box& b = boxes[i];
    const std::array<int, 4> s = {column(b.xmin_m), column(b.xmax_m), row(b.ymin_m), row(b.ymax_m)};
    spans_[i] = s;
    for (int r = s[2]; r <= s[3]; ++r)
      for (int c = s[0]; c <= s[1]; ++c)
        ++counts_[static_cast<std::size_t>(r) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(c)];
  }
  fill(boxes.size());
}

std::span<const std::uint32_t> SpatialGrid::cellAt(bt::Vec2 p) const {
  const std::size_t cell =
      static_cast<std::size_t>(row(p.y)) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(column(p.x));
  return {items_.data() + start_[cell], items_.data() + start_[cell + 1]};
}

void NeighbourLists::clear(std::size_t n) {
  start_.assign(n + 1, 0);
  list_.clear();
}

void NeighbourLists::build(std::span<const bt::Vec2> positions, double range_m, const SpatialGrid& grid) {
  // Each pair once: the robots of a cell with the later ones of the same cell and with those
  // of the cells east, north-west, north and north-east of it (cells are at least range_m
  // wide, so no pair within range is farther apart than neighbouring cells).
  const double range2 = range_m * range_m;
  const std::size_t n = positions.size();
  count_.assign(n + 1, 0);
  std::size_t pairs = 0;
  const int columns = grid.columns(), rows = grid.rows();
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const std::span<const std::uint32_t> here = grid.cells(r, c, c);
      if (here.empty()) continue;
      const std::span<const std::uint32_t> east =
          c + 1 < columns ? grid.cells(r, c + 1, c + 1) : std::span<const std::uint32_t>();
      const std::span<const std::uint32_t> north =
          r + 1 < rows ? grid.cells(r + 1, std::max(c - 1, 0), std::min(c + 1, columns - 1)) : std::span<const std::uint32_t>();
      const std::size_t most = here.size() * (here.size() + east.size() + north.size());
      if (pairs_.size() < pairs + most) pairs_.resize(2 * (pairs + most));
      for (std::size_t k = 0; k < here.size(); ++k) {
        const std::uint32_t i = here[k];
        const bt::Vec2 p = positions[i];
        // Without branches: whether a candidate is kept is not predictable. (p_j − p_i)² is
        // the same number for either order of the pair.
        const auto test = [&](std::uint32_t j) {
          const bt::Vec2 d = positions[j] - p;
          const std::uint32_t keep = static_cast<std::uint32_t>(d.x * d.x + d.y * d.y <= range2);
          pairs_[pairs] = {i, j};
          pairs += keep;
          count_[i] += keep;
          count_[j] += keep;
        };
        for (std::size_t m = k + 1; m < here.size(); ++m) test(here[m]);
        for (const std::uint32_t j : east) test(j);
        for (const std::uint32_t j : north) test(j);
      }
    }
  start_.resize(n + 1);
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    start_[i] = sum;
    sum += count_[i];
  }
  start_[n] = sum;
  list_.resize(sum);
  std::copy(start_.begin(), start_.end() - 1, count_.begin());  // next free place per robot
  for (std::size_t k = 0; k < pairs; ++k) {
    const auto [i, j] = pairs_[k];
    list_[count_[j]++] = i;
    list_[count_[i]++] = j;
  }
  for (std::size_t i = 0; i < n; ++i) std::sort(list_.begin() + start_[i], list_.begin() + start_[i + 1]);
}

}  // namespace swarmbt::sim
