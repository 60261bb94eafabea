#include "sim/placement.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bt/random.h"
#include "sim/constants.h"

namespace swarmbt::sim {
namespace {

constexpr double kPlacementGap_m = 0.02;
constexpr int kPlacementAttempts = 10000;

// The robots placed so far, filed in square cells of the minimum distance: a place can only
// be too close to robots of its own or the eight surrounding cells.
class PlacedRobots {
 public:
  PlacedRobots(const Region& r, double cell_m) : x0_(r.xmin_m), y0_(r.ymin_m), cell_(cell_m) {
    columns_ = std::max(1, static_cast<int>(std::ceil((r.xmax_m - r.xmin_m) / cell_m)) + 1);
    rows_ = std::max(1, static_cast<int>(std::ceil((r.ymax_m - r.ymin_m) / cell_m)) + 1);
    head_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), -1);
  }
  void add(const std::vector<RobotPlacement>& placed) {
    const RobotPlacement& p = placed.back();
    const std::size_t cell = index(column(p.x_m), row(p.y_m));
    next_.push_back(head_[cell]);
    head_[cell] = static_cast<int>(placed.size()) - 1;
  }
  bool isFree(const std::vector<RobotPlacement>& placed, double x, double y, double minDistance) const {
    const int c = column(x), r = row(y);
    for (int rr = std::max(r - 1, 0); rr <= std::min(r + 1, rows_ - 1); ++rr)
      for (int cc = std::max(c - 1, 0); cc <= std::min(c + 1, columns_ - 1); ++cc)
        for (int k = head_[index(cc, rr)]; k >= 0; k = next_[static_cast<std::size_t>(k)]) {
          const RobotPlacement& p = placed[static_cast<std::size_t>(k)];
          if ((p.x_m - x) * (p.x_m - x) + (p.y_m - y) * (p.y_m - y) < minDistance * minDistance) return false;
        }
    return true;
  }

 private:
  int column(double x) const { return std::clamp(static_cast<int>(std::floor((x - x0_) / cell_)), 0, columns_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>(std::floor((y - y0_) / cell_)), 0, rows_ - 1); }
  std::size_t index(int c, int r) const {
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(c);
  }
  double x0_, y0_, cell_;
  int columns_ = 1, rows_ = 1;
  std::vector<int> head_;  // per cell: the last robot filed there, or −1
  std::vector<int> next_;  // per robot: the robot filed before it in its cell, or −1
};

}  // namespace

std::vector<RobotPlacement> randomPlacement(const Scenario& s, std::uint64_t seed) {
  bt::Rng rng(bt::Rng::derive(seed, kPlacementStream));
  const double minDistance = 2.0 * kRobotRadius_m + kPlacementGap_m;
  const Region& r = s.start;
  std::vector<RobotPlacement> out;
  out.reserve(static_cast<std::size_t>(std::max(s.robots, 0)));
  PlacedRobots placed(r, minDistance);
  auto isFree = [&](double x, double y) { return placed.isFree(out, x, y, minDistance); };
  for (int i = 0; i < s.robots; ++i) {
    RobotPlacement p;
    bool placedOne = false;
    for (int attempt = 0; attempt < kPlacementAttempts && !placedOne; ++attempt) {
      p.x_m = rng.uniform(r.xmin_m, r.xmax_m);
      p.y_m = rng.uniform(r.ymin_m, r.ymax_m);
      placedOne = isFree(p.x_m, p.y_m);
    }
    // Unlucky draws in a crowded region: the first free place of a scan (never reached for
    // regions that pass checkScenario in practice; it keeps the result defined).
    for (double y = r.ymin_m; !placedOne && y <= r.ymax_m; y += minDistance / 2)
      for (double x = r.xmin_m; !placedOne && x <= r.xmax_m; x += minDistance / 2)
        if (isFree(x, y)) {
          p.x_m = x;
          p.y_m = y;
          placedOne = true;
        }
    p.theta_rad = rng.uniform(-std::numbers::pi, std::numbers::pi);
    out.push_back(p);
    placed.add(out);
  }
  return out;
}

}  // namespace swarmbt::sim
