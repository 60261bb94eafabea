// The sense stage of World (SPEC §4, §7): distance sensors by Box2D ray casts against the
// few fixtures a direct pre-check finds near the robot; body cameras, nest markers, the
// platform camera and the message-derived counts by direct computation.
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/world.h"

namespace swarmbt::sim {
namespace {

b2Vec2 toB2(bt::Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }

// Whether a circle (centre in the camera's frame) touches the camera square.
bool touchesCamera(bt::Vec2 local, double radius) {
  const double cx = std::max(std::abs(local.x) - kPlatformCameraHalf_m, 0.0);
  const double cy = std::max(std::abs(local.y) - kPlatformCameraHalf_m, 0.0);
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

}  // namespace

void World::sense() {
  const std::size_t n = robots_.size();
  // Pose and heading ϕ: the direction of the velocity, kept while (nearly) still.
  for (Robot& r : robots_) {
    RobotState& s = r.state;
    s.position_m = {static_cast<double>(r.body->GetPosition().x), static_cast<double>(r.body->GetPosition().y)};
    s.velocity_mps = {static_cast<double>(r.body->GetLinearVelocity().x),
                      static_cast<double>(r.body->GetLinearVelocity().y)};
    const bt::Vec2 v = s.velocity_mps;
    if (v.x * v.x + v.y * v.y >= kStillSpeed_mps * kStillSpeed_mps) {
      s.heading_rad = v.angle();
      r.fromHeading = Rotation(s.heading_rad);
    }
  }
  const auto& sensorAngle = sensorAngles();
  // Who sees (and hears) whom: centre distance within 1 m.
  const double range2 = kCameraRange_m * kCameraRange_m;
  for (std::size_t i = 0; i < n; ++i) {
    near_[i * n + i] = 0;
    for (std::size_t j = i + 1; j < n; ++j) {
      const bt::Vec2 d = robots_[j].state.position_m - robots_[i].state.position_m;
      const unsigned char v = (d.x * d.x + d.y * d.y) <= range2 ? 1 : 0;
      near_[i * n + j] = v;
      near_[j * n + i] = v;
    }
  }

  for (std::size_t i = 0; i < n; ++i) {
    Robot& r = robots_[i];
    RobotState& s = r.state;
    Percept& p = r.percept;
    const Rotation toHeading = r.fromHeading.inverse();  // global -> heading frame

    senseProximity(i);
    bt::Vec2 prox;
    bool anyObstacle = false;
    for (std::size_t j = 0; j < kProxSensors; ++j) {
      prox = prox + p.proximity[j] * sensorAngle[j];
      anyObstacle = anyObstacle || p.proximity[j] != 0.0;
    }
    p.vprox = anyObstacle ? Rotation(s.theta_rad - s.heading_rad)(prox) : bt::Vec2{};  // body -> heading frame

    // Body cameras (no occlusion) and last step's messages.
    p.neighbours = 0;
    p.recruiters = 0;
    p.porters = 0;
    bt::Vec2 attr, recr;
    for (std::size_t j = 0; j < n; ++j) {
      if (heard(i, j) && s.group > 0 && robots_[j].state.group == s.group) ++p.porters;
      if (!near(i, j)) continue;
      const bt::Vec2 d = robots_[j].state.position_m - s.position_m;
      const double range = fastLength(d);
      const bt::Vec2 term = range > 0 ? (1.0 / (1.0 + range)) * (1.0 / range) * d : bt::Vec2{};
      ++p.neighbours;
      attr = attr + term;
      if (heard(i, j) && robots_[j].messageLoad != 0 && robots_[j].state.group == 0) {
        ++p.recruiters;
        recr = recr + term;
      }
    }
    p.vattr = p.neighbours > 0 ? toHeading(attr) : bt::Vec2{1.0, 0.0};
    p.vrecr = p.recruiters > 0 ? toHeading(recr) : bt::Vec2{1.0, 0.0};

    // Nest: the nearest marker within r_bcam.
    double best2 = std::numeric_limits<double>::infinity();
    bt::Vec2 toMarker;
    for (const bt::Vec2& m : scenario_.nest_markers) {
      const bt::Vec2 d = m - s.position_m;
      const double range2 = d.x * d.x + d.y * d.y;
      if (range2 < best2) {
        best2 = range2;
        toMarker = d;
      }
    }
    const double best = std::sqrt(best2);
    p.nest_seen = best <= kCameraRange_m;
    p.nest_range_m = p.nest_seen ? best : 0.0;
    if (p.nest_seen) {
      const double dNest = std::max(best - scenario_.nest_radius_m + 2.0 * kRobotRadius_m + 0.1, 0.0);
      const bt::Vec2 dir = best > 0 ? (1.0 / best) * toMarker : bt::Vec2{};
      p.vhome = toHeading(dNest * dir);
    } else {
      p.vhome = toHeading(bt::Vec2{1.0, 0.0});  // east
    }

    senseCamera(i);
    p.group_share = groupShare(i);
  }

  // Coverage of the lifting points (SPEC §10): a robot's camera sees the marker, or the load
  // is carried.
  if (scoring_) {
    for (std::size_t k = 0; k < loads_.size(); ++k) {
      Load& l = loads_[k];
      if (l.state.status == LoadStatus::Delivered) continue;
      const std::size_t points = l.state.cover_s.size();
      for (std::size_t q = 0; q < points; ++q) {
        bool covered = l.state.status == LoadStatus::Carried;
        for (std::size_t i = 0; i < n && !covered; ++i) {
          const Percept& p = robots_[i].percept;
          covered = p.seen_load == static_cast<int>(k) && p.lifting_point == static_cast<int>(q);
        }
        if (covered) l.state.cover_s[q] = static_cast<double>(++l.coverSteps[q]) / kControlRate_hz;
      }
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
  const double robotReach = reach + kRobotRadius_m;
  for (std::size_t j = 0; j < robots_.size(); ++j) {
    if (j == i) continue;
    const bt::Vec2 d = robots_[j].state.position_m - s.position_m;
    if (std::abs(d.x) < robotReach && std::abs(d.y) < robotReach && d.x * d.x + d.y * d.y < robotReach * robotReach)
      candidates_.push_back(robots_[j].fixture);
  }
  if (s.platform_up) {  // loads other than the one carried (SPEC §7)
    for (std::size_t k = 0; k < loads_.size(); ++k) {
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
  for (std::size_t k = 0; k < loads_.size(); ++k) {
    const Load& l = loads_[k];
    if (l.state.status == LoadStatus::Delivered) continue;
    const bt::Vec2 toLoad = l.state.position_m - s.position_m;
    const double reach = l.state.geometry.circumradius_m + kCameraReach_m;
    if (toLoad.x * toLoad.x + toLoad.y * toLoad.y > reach * reach) continue;
    int nearestPoint = -1;
    double nearestRange = std::numeric_limits<double>::infinity();
    bool onMarker = false;
    for (std::size_t q = 0; q < l.liftingPoints.size(); ++q) {
      const bt::Vec2 d = l.liftingPoints[q] - s.position_m;
      const double range = fastLength(d);
      const bool touches = touchesCamera(r.toBody(d), kLiftMarkerRadius_m);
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
  p.load_seen = true;
  p.lift_range_m = bestRange;
  s.load_seen = p.load_id;
  r.multiplicity = p.multiplicity;
  const double dLift = std::max(bestRange - kMarkerWidth_m / 2 + 0.1, 0.0);
  const bt::Vec2 dir = bestRange > 0 ? (1.0 / bestRange) * bestDir : bt::Vec2{};
  p.vlift = r.fromHeading.inverse()(dLift * dir);
}

}  // namespace swarmbt::sim
