// The sense stage of World (SPEC §4, §7): distance sensors by Box2D ray casts against the
// few fixtures a direct pre-check finds near the robot; body cameras, nest markers, the
// platform camera and the message-derived counts by direct computation. Candidates come from
// the spatial index (sim/spatial_grid.h), always in ascending index order, so that every sum
// and every tie is taken as a loop over all robots, loads or markers would take it.
#include <box2d/box2d.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/box2d_convert.h"
#include "sim/world.h"

namespace swarmbt::sim {
namespace {

// Whether a circle (centre in the camera's frame) touches the camera rectangle of these half
// extents (SPEC's square unless the model says otherwise).
bool touchesCamera(bt::Vec2 local, double radius, double halfX, double halfY) {
  const double cx = std::max(std::abs(local.x) - halfX, 0.0);
  const double cy = std::max(std::abs(local.y) - halfY, 0.0);
  return cx * cx + cy * cy <= radius * radius;
}

constexpr double kCameraReach_m = kPlatformCameraHalf_m * std::numbers::sqrt2;

// Directions ∠q_j = πj/8 of the distance sensors in the body frame.
const std::array<bt::Vec2, kProxSensors>& sensorAngles() {
  static const std::array<bt::Vec2, kProxSensors> table = [] {
    std::array<bt::Vec2, kProxSensors> t{};
    for (int j = 0; j < kProxSensors; ++j) t[static_cast<std::size_t>(j)] = bt::Vec2::polar(1.0, std::numbers::pi * j / 8.0);
    return t;
  }();
  return table;
}

// Loads are filed in every cell within this reach of their centre beyond their circumradius:
// the platform camera's and the distance sensors' pre-checks never look farther (a <Model>
// camera, at most 0.35 m x 0.35 m, reaches less than the sensors' 0.275 m).
constexpr double kLoadReach_m = std::max(kCameraReach_m, kRobotRadius_m + kProxRange_m);

}  // namespace

void World::buildSpatialIndex() {
  const Region a = scenario_.arena();
  robotGrid_.reset(a, kCameraRange_m);  // neighbours are within one cell in each direction
  loadGrid_.reset(a, kCameraRange_m);
  nestGrid_.reset(a, kCameraRange_m);
  nestGrid_.buildPoints(scenario_.nest_markers);
  positions_.resize(robots_.size());
}

void World::indexLoads() {
  std::vector<SpatialGrid::Box> boxes(loads_.size());
  for (std::size_t k = 0; k < loads_.size(); ++k) {
    const LoadState& l = loads_[k].state;
    const double reach = l.geometry.circumradius_m + kLoadReach_m;
    boxes[k] = {l.position_m.x - reach, l.position_m.y - reach, l.position_m.x + reach, l.position_m.y + reach};
  }
  loadGrid_.buildBoxes(boxes);
}

void World::sense() {
  const std::size_t n = robots_.size();
  if (!failAt_.empty()) updateFailures();
  // Pose and heading ϕ: the direction of the velocity, kept while (nearly) still (SPEC §1).
  for (Robot& r : robots_) {
    RobotState& s = r.state;
    s.position_m = fromB2(r.body->GetPosition());
    const b2Vec2 velocity = bodyVelocity(r);
    s.velocity_mps = fromB2(velocity);
    const bt::Vec2 v = s.velocity_mps;
    // A robot cruising at its target keeps the very same velocity bits for many steps (about
    // two steps in three at 1,024 robots): its heading is then the one already computed.
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(velocity);
    if (model_.command_heading)
      headFromCommand(r);  // world_model.cpp
    else if (v.x * v.x + v.y * v.y >= kStillSpeed_mps * kStillSpeed_mps && !(r.headingKnown && r.headingVelocity == bits)) {
      s.heading_rad = v.angle();
      r.fromHeading = Rotation(s.heading_rad);
      r.headingVelocity = bits;
      r.headingKnown = true;
    }
  }
  const auto& sensorAngle = sensorAngles();
  // Who sees (and hears) whom: centre distance within 1 m.
  for (std::size_t i = 0; i < n; ++i) positions_[i] = robots_[i].state.position_m;
  robotGrid_.buildPoints(positions_);
  if (heardIsNear_) {  // the lists the last messages went by become "heard"; near_ is rebuilt
    std::swap(heard_, near_);
    heardIsNear_ = false;
  }
  near_.build(positions_, kCameraRange_m, robotGrid_);
  sensedAt_ = steps_;
  indexLoads();

  for (std::size_t i = 0; i < n; ++i) {
    Robot& r = robots_[i];
    RobotState& s = r.state;
    Percept& p = r.percept;
    const Rotation toHeading = r.fromHeading.inverse();  // global -> heading frame

    senseProximity(i);
    if (noisySensing_) perturbProximity(i);
    bt::Vec2 prox;
    bool anyObstacle = false;
    for (std::size_t j = 0; j < kProxSensors; ++j) {
      prox = prox + p.proximity[j] * sensorAngle[j];
      anyObstacle = anyObstacle || p.proximity[j] != 0.0;
    }
    p.vprox = anyObstacle ? Rotation(s.theta_rad - s.heading_rad)(prox) : bt::Vec2{};  // body -> heading frame

    // Body cameras (no occlusion) and last step's messages.
    if (noisySensing_ || imperfectMessages_) {
      senseNeighboursNoisy(i, toHeading);  // world_noise.cpp
    } else {
      p.neighbours = 0;
      p.recruiters = 0;
      p.porters = 0;
      bt::Vec2 attr, recr;
      const std::span<const std::uint32_t> heard = heard_.of(i);
      if (s.group > 0)
        for (const std::uint32_t j : heard)
          if (robots_[j].state.group == s.group) ++p.porters;
      auto h = heard.begin();  // both lists ascend: walk them together
      for (const std::uint32_t j : near_.of(i)) {
        const bt::Vec2 d = positions_[j] - s.position_m;  // = robots_[j].state.position_m
        const double range = fastLength(d);
        const bt::Vec2 term = range > 0 ? (1.0 / (1.0 + range)) * (1.0 / range) * d : bt::Vec2{};
        ++p.neighbours;
        attr = attr + term;
        while (h != heard.end() && *h < j) ++h;
        const bool heardJ = h != heard.end() && *h == j;
        if (heardJ && robots_[j].messageLoad != 0 && robots_[j].state.group == 0) {
          ++p.recruiters;
          recr = recr + term;
        }
      }
      p.vattr = p.neighbours > 0 ? toHeading(attr) : bt::Vec2{1.0, 0.0};
      p.vrecr = p.recruiters > 0 ? toHeading(recr) : bt::Vec2{1.0, 0.0};
    }

    // Nest: the nearest marker within r_bcam (of equally near ones the first). The grid
    // gives every marker within 1 m; a farther nearest one would not be seen anyway.
    double best2 = std::numeric_limits<double>::infinity();
    std::uint32_t bestMarker = 0;
    bt::Vec2 toMarker;
    nestGrid_.forEachNear(s.position_m, kCameraRange_m, [&](std::uint32_t k) {
      const bt::Vec2 d = scenario_.nest_markers[k] - s.position_m;
      const double range2 = d.x * d.x + d.y * d.y;
      if (range2 < best2 || (range2 == best2 && k < bestMarker)) {
        best2 = range2;
        bestMarker = k;
        toMarker = d;
      }
    });
    if (noisySensing_ && best2 <= kCameraRange_m * kCameraRange_m) {
      if (perceive(i, toMarker))
        best2 = toMarker.x * toMarker.x + toMarker.y * toMarker.y;
      else
        best2 = std::numeric_limits<double>::infinity();
    }
    const double best = std::sqrt(best2);
    p.nest_seen = best <= kCameraRange_m;
    p.nest_range_m = p.nest_seen ? best : 0.0;
    if (p.nest_seen) {
      // SPEC's d_nest, or the centre distance less the model's home offset (sim/model_settings.h).
      const double dNest = model_.home_offset_m > 0 ? std::max(best - model_.home_offset_m, 0.0)
                                                    : std::max(best - scenario_.nest_radius_m + 2.0 * kRobotRadius_m + 0.1, 0.0);
      const bt::Vec2 dir = best > 0 ? (1.0 / best) * toMarker : bt::Vec2{};
      p.vhome = toHeading(dNest * dir);
    } else {
      p.vhome = toHeading(bt::Vec2{1.0, 0.0});  // east
    }

    senseCamera(i);
    p.group_share = groupShare(i);
  }

  // Coverage of the lifting points (SPEC §10): a robot's camera sees the marker, or the load
  // is carried; until the load's first delivery (the continuous task: of its first life).
  if (scoring_) {
    std::vector<std::size_t> first(loads_.size() + 1, 0);  // load k's points: first[k] ..
    for (std::size_t k = 0; k < loads_.size(); ++k) first[k + 1] = first[k] + loads_[k].state.cover_s.size();
    std::vector<unsigned char> seen(first.back(), 0);
    for (const Robot& r : robots_)
      if (r.percept.seen_load >= 0 && r.percept.lifting_point >= 0)
        seen[first[static_cast<std::size_t>(r.percept.seen_load)] + static_cast<std::size_t>(r.percept.lifting_point)] = 1;
    for (std::size_t k = 0; k < loads_.size(); ++k) {
      Load& l = loads_[k];
      if (l.state.deliveries > 0) continue;
      for (std::size_t q = 0; q < l.state.cover_s.size(); ++q)
        if (l.state.status == LoadStatus::Carried || seen[first[k] + q] != 0)
          l.state.cover_s[q] = static_cast<double>(++l.coverSteps[q]) / kControlRate_hz;
    }
  }
}

void World::senseProximity(std::size_t i) {
  Robot& r = robots_[i];
  const RobotState& s = r.state;
  Percept& p = r.percept;
  p.proximity.fill(0.0);
  // Pre-check: only fixtures within reach of a ray (R + p_max from the centre) are cast against.
  candidates_.clear();
  const double reach = kRobotRadius_m + kProxRange_m;
  const Region a = scenario_.arena();
  if (s.position_m.x - reach < a.xmin_m) candidates_.push_back(wallFixtures_[0]);
  if (s.position_m.x + reach > a.xmax_m) candidates_.push_back(wallFixtures_[1]);
  if (s.position_m.y - reach < a.ymin_m) candidates_.push_back(wallFixtures_[2]);
  if (s.position_m.y + reach > a.ymax_m) candidates_.push_back(wallFixtures_[3]);
  const double robotReach = reach + kRobotRadius_m;  // < r_bcam: every such robot is a neighbour
  for (const std::uint32_t j : near_.of(i)) {
    const bt::Vec2 d = positions_[j] - s.position_m;  // = robots_[j].state.position_m
    if (std::abs(d.x) < robotReach && std::abs(d.y) < robotReach && d.x * d.x + d.y * d.y < robotReach * robotReach)
      candidates_.push_back(robots_[j].fixture);
  }
  if (s.platform_up) {  // loads other than the one carried (SPEC §7)
    for (const std::uint32_t k : loadGrid_.cellAt(s.position_m)) {
      const Load& l = loads_[k];
      if (static_cast<int>(k) == s.carrying || l.state.status == LoadStatus::Delivered) continue;
      double xmin = l.outline[0].x, xmax = xmin, ymin = l.outline[0].y, ymax = ymin;
      for (const bt::Vec2& v : l.outline) {
        xmin = std::min(xmin, v.x);
        xmax = std::max(xmax, v.x);
        ymin = std::min(ymin, v.y);
        ymax = std::max(ymax, v.y);
      }
      if (s.position_m.x + reach >= xmin && s.position_m.x - reach <= xmax && s.position_m.y + reach >= ymin &&
          s.position_m.y - reach <= ymax)
        for (b2Fixture* f = l.body->GetFixtureList(); f; f = f->GetNext()) candidates_.push_back(f);
    }
  }
  if (candidates_.empty()) return;

  for (int j = 0; j < kProxSensors; ++j) {
    const bt::Vec2 u = r.sensorDirection[j];
    b2RayCastInput in;
    in.p1 = toB2(s.position_m + kRobotRadius_m * u);
    in.p2 = toB2(s.position_m + reach * u);
    in.maxFraction = 1.0f;
    float nearest = 1.0f;
    for (b2Fixture* f : candidates_) {
      b2RayCastOutput out;
      if (f->RayCast(&out, in, 0) && out.fraction < nearest) nearest = out.fraction;
    }
    p.proximity[j] = std::clamp(1.0 - static_cast<double>(nearest), 0.0, 1.0);
  }
}

void World::senseCamera(std::size_t i) {
  Robot& r = robots_[i];
  RobotState& s = r.state;
  Percept& p = r.percept;
  p.load_seen = false;
  p.load_id = 0;
  p.multiplicity = 0;
  p.seen_load = -1;
  p.lifting_point = -1;
  p.lift_range_m = 0.0;
  p.vlift = {1.0, 0.0};
  s.load_seen = 0;
  r.multiplicity = 0;
  if (s.platform_up) return;  // the camera is pressed against the load

  // A lifting-point marker touching the camera square wins; otherwise the guiding markers of a
  // load whose body overlaps the square point to its nearest lifting point.
  bool marker = false;
  double bestRange = std::numeric_limits<double>::infinity();
  bt::Vec2 bestDir;
  std::array<bt::Vec2, 4> square;
  for (int c = 0; c < 4; ++c) square[static_cast<std::size_t>(c)] = s.position_m + r.cameraCorner[static_cast<std::size_t>(c)];
  for (const std::uint32_t k : loadGrid_.cellAt(s.position_m)) {  // ascending, as all loads
    const Load& l = loads_[k];
    if (l.state.status == LoadStatus::Delivered) continue;
    const bt::Vec2 toLoad = l.state.position_m - s.position_m;
    const double reach = l.state.geometry.circumradius_m + cameraReach_;
    if (toLoad.x * toLoad.x + toLoad.y * toLoad.y > reach * reach) continue;
    int nearestPoint = -1;
    double nearestRange = std::numeric_limits<double>::infinity();
    bool onMarker = false;
    for (std::size_t q = 0; q < l.liftingPoints.size(); ++q) {
      const bt::Vec2 d = l.liftingPoints[q] - s.position_m;
      const double range = fastLength(d);
      // SPEC's square camera, or the model's lifting-point radius (sim/model_settings.h).
      const bool touches = model_.lift_radius_m > 0
                               ? range < model_.lift_radius_m
                               : touchesCamera(r.toBody(d), kLiftMarkerRadius_m, cameraHalfX_, cameraHalfY_);
      if (touches && (!onMarker || range < nearestRange)) {
        onMarker = true;
        nearestPoint = static_cast<int>(q);
        nearestRange = range;
      } else if (!onMarker && range < nearestRange) {
        nearestPoint = static_cast<int>(q);
        nearestRange = range;
      }
    }
    if (!onMarker) {
      if (marker) continue;  // a marker of another load is already in view
      bool overlaps = false;
      for (const std::vector<bt::Vec2>& part : l.parts) overlaps = overlaps || convexOverlap(square, part);
      if (!overlaps) continue;
    }
    const bool better = (onMarker && !marker) || (onMarker == marker && nearestRange < bestRange);
    if (!better) continue;
    marker = onMarker;
    bestRange = nearestRange;
    bestDir = l.liftingPoints[static_cast<std::size_t>(nearestPoint)] - s.position_m;
    p.seen_load = static_cast<int>(k);
    p.lifting_point = onMarker ? nearestPoint : -1;
    p.load_id = onMarker ? l.state.id : 0;
    p.multiplicity = onMarker ? l.state.geometry.porters : 0;
  }
  if (p.seen_load < 0) return;
  if (noisySensing_) {
    // The camera's view with noise (docs/noise.md): a missed load is not seen at all in this
    // step (seen_load and lifting_point, the ground truth of the coverage, stay).
    if (!perceive(i, bestDir)) {
      p.load_id = 0;
      p.multiplicity = 0;
      return;
    }
    bestRange = fastLength(bestDir);
  }
  p.load_seen = true;
  p.lift_range_m = bestRange;
  s.load_seen = p.load_id;
  r.multiplicity = p.multiplicity;
  const double dLift = std::max(bestRange - kMarkerWidth_m / 2 + 0.1, 0.0);
  const bt::Vec2 dir = bestRange > 0 ? (1.0 / bestRange) * bestDir : bt::Vec2{};
  p.vlift = r.fromHeading.inverse()(dLift * dir);
}

}  // namespace swarmbt::sim
