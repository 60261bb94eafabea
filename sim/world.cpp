#include "sim/world.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "bt/random.h"
#include "nodes/robot_blackboard.h"
#include "nodes/robot_io.h"
#include "sim/box2d_convert.h"
#include "sim/box2d_timer.h"
#include "sim/kinematics.h"
#include "sim/placement.h"

namespace swarmbt::sim {
namespace {

// Collision categories (SPEC §8): robots collide with robots and walls, loads with walls only.
constexpr uint16 kWallBits = 0x0001;
constexpr uint16 kRobotBits = 0x0002;
constexpr uint16 kLoadBits = 0x0004;

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

}  // namespace

World::World(const Scenario& scenario, std::uint64_t seed)
    : scenario_(scenario), model_(scenario.model.settingsOfRun(seed)), waitSteps_(model_.platformWaitSteps()) {
  build(randomPlacement(scenario, seed));
  setUpNoise(seed);
}

World::World(const Scenario& scenario, const std::vector<RobotPlacement>& robots)
    : scenario_(scenario), model_(scenario.model.settingsOfRun(scenario.seed)), waitSteps_(model_.platformWaitSteps()) {
  scenario_.robots = static_cast<int>(robots.size());
  build(robots);
  setUpNoise(scenario_.seed);
}

World::~World() = default;

void World::build(const std::vector<RobotPlacement>& placements) {
  static_cast<void>(box2dClockOff());  // links sim/box2d_timer.cpp: no profiling clock in Step
  setUpPlatformCamera();  // world_model.cpp
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  world_->SetContinuousPhysics(false);  // 0.2 m/s at 30 Hz: no tunnelling through solid walls

  // Walls: four solid boxes just outside the arena.
  const Region a = scenario_.arena();
  b2BodyDef wallDef;
  walls_ = world_->CreateBody(&wallDef);
  const double t = kWallThickness_m;
  const double w = a.xmax_m - a.xmin_m, h = a.ymax_m - a.ymin_m;
  const struct {
    double cx, cy, hx, hy;
  } boxes[4] = {{a.xmin_m - t / 2, 0.0, t / 2, h / 2 + t},
                {a.xmax_m + t / 2, 0.0, t / 2, h / 2 + t},
                {0.0, a.ymin_m - t / 2, w / 2 + t, t / 2},
                {0.0, a.ymax_m + t / 2, w / 2 + t, t / 2}};
  for (int k = 0; k < 4; ++k) {
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(boxes[k].hx), static_cast<float>(boxes[k].hy),
                 b2Vec2(static_cast<float>(boxes[k].cx), static_cast<float>(boxes[k].cy)), 0.0f);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.friction = kFriction;
    fd.restitution = kRestitution;
    fd.filter.categoryBits = kWallBits;
    fd.filter.maskBits = kRobotBits | kLoadBits;
    wallFixtures_[k] = walls_->CreateFixture(&fd);
  }

  // Robots: fixed-rotation discs of 2 kg.
  const std::size_t n = placements.size();
  robots_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Robot& r = robots_[i];
    const RobotPlacement& p = placements[i];
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = toB2({p.x_m, p.y_m});
    bd.fixedRotation = true;
    bd.allowSleep = false;
    bd.userData.pointer = i;
    r.body = world_->CreateBody(&bd);
    b2CircleShape disc;
    disc.m_radius = static_cast<float>(kRobotRadius_m);
    b2FixtureDef fd;
    fd.shape = &disc;
    fd.density = static_cast<float>(kRobotMass_kg / (std::numbers::pi * kRobotRadius_m * kRobotRadius_m));
    fd.friction = kFriction;
    fd.restitution = kRestitution;
    fd.filter.categoryBits = kRobotBits;
    fd.filter.maskBits = kRobotBits | kWallBits;
    fd.userData.pointer = i;
    r.fixture = r.body->CreateFixture(&fd);
    r.state.position_m = fromB2(r.body->GetPosition());
    r.state.theta_rad = p.theta_rad;
    r.state.heading_rad = bt::wrapAngle(p.theta_rad);
    for (int j = 0; j < kProxSensors; ++j)
      r.sensorDirection[j] = bt::Vec2::polar(1.0, p.theta_rad + std::numbers::pi * j / 8.0);
    const double cx = cameraHalfX_, cy = cameraHalfY_;
    const bt::Vec2 corners[4] = {{-cx, -cy}, {cx, -cy}, {cx, cy}, {-cx, cy}};
    for (int k = 0; k < 4; ++k) r.cameraCorner[k] = corners[k].rotated(p.theta_rad);
    r.toBody = Rotation(-p.theta_rad);
    r.fromHeading = Rotation(r.state.heading_rad);
  }
  near_.clear(n);
  heard_.clear(n);
  heardIsNear_ = false;
  agreement_ = FloodedAgreement(n);
  freeFlight_ = scenario_.direct_free_robots;
  buildSpatialIndex();

  // Loads: static while resting, dynamic while carried.
  loads_.resize(scenario_.loads.size());
  for (std::size_t k = 0; k < loads_.size(); ++k) {
    Load& l = loads_[k];
    const LoadSpec& spec = scenario_.loads[k];
    l.state.id = static_cast<int>(k) + 1;
    l.state.geometry = loadGeometry(spec.porters);
    l.state.position_m = {spec.x_m, spec.y_m};
    l.state.angle_rad = startAngle(spec);
    l.state.x_initial_m = spec.x_m;
    l.state.position_initial_m = l.state.position_m;
    l.state.cover_s.assign(static_cast<std::size_t>(spec.porters), 0.0);
    l.coverSteps.assign(static_cast<std::size_t>(spec.porters), 0);
    b2BodyDef bd;
    bd.type = b2_staticBody;
    bd.position = toB2(l.state.position_m);
    bd.angle = static_cast<float>(startAngle(spec));
    bd.userData.pointer = k;
    l.body = world_->CreateBody(&bd);
    for (const std::vector<bt::Vec2>& part : l.state.geometry.parts) {
      b2PolygonShape poly;
      std::vector<b2Vec2> vertices;
      for (const bt::Vec2& v : part) vertices.push_back(toB2(v));
      poly.Set(vertices.data(), static_cast<int32>(vertices.size()));
      b2FixtureDef fd;
      fd.shape = &poly;
      fd.density = static_cast<float>(kLoadDensity_kgpm2);
      fd.friction = kFriction;
      fd.restitution = kRestitution;
      fd.filter.categoryBits = kLoadBits;
      fd.filter.maskBits = kWallBits;
      fd.userData.pointer = k;
      l.body->CreateFixture(&fd);
    }
    anyFloodedLoad_ = anyFloodedLoad_ || scenario_.floods(spec.porters);
    updateLoadShape(l);
  }
}

void World::updateLoadShape(Load& l) {
  l.outline.clear();
  l.liftingPoints.clear();
  for (const bt::Vec2& v : l.state.geometry.outline)
    l.outline.push_back(toGlobal(v, l.state.position_m, l.state.angle_rad));
  for (const bt::Vec2& v : l.state.geometry.lifting_points)
    l.liftingPoints.push_back(toGlobal(v, l.state.position_m, l.state.angle_rad));
  l.parts.resize(l.state.geometry.parts.size());
  for (std::size_t k = 0; k < l.parts.size(); ++k) {
    l.parts[k].clear();
    for (const bt::Vec2& v : l.state.geometry.parts[k]) l.parts[k].push_back(toGlobal(v, l.state.position_m, l.state.angle_rad));
  }
}

void World::step(std::span<bt::Tree* const> controllers) {
  if (!timing_) {
    sense();
    control(controllers);
    communicate();
    act();
    physics();
    return;
  }
  const auto t0 = Clock::now();
  sense();
  const auto t1 = Clock::now();
  control(controllers);
  const auto t2 = Clock::now();
  communicate();
  const auto t3 = Clock::now();
  act();
  const auto t4 = Clock::now();
  physics();
  const auto t5 = Clock::now();
  times_.sense_s += seconds(t0, t1);
  times_.control_s += seconds(t1, t2);
  times_.messaging_s += seconds(t2, t3);
  times_.act_s += seconds(t3, t4);
  times_.physics_s += seconds(t4, t5);
  ++times_.steps;
}

void World::control(std::span<bt::Tree* const> controllers) {
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    bt::Tree* tree = i < controllers.size() ? controllers[i] : nullptr;
    if (i + 1 < controllers.size() && controllers[i + 1] != nullptr) controllers[i + 1]->prefetch();  // a hint
    if (tree == nullptr || failed(i)) {
      setVote(i, 0.0, {});
      continue;
    }
    const Percept& p = r.percept;
    const nodes::RobotVotes votes = nodes::tickRobot(
        *tree, {p.vprox, p.vattr, p.vrecr, p.vhome, p.vlift, static_cast<double>(p.neighbours),
                static_cast<double>(p.recruiters), static_cast<double>(p.porters), p.group_share});
    setVote(i, votes.pvote, votes.vvote);
  }
}

void World::setVote(std::size_t robot, double pvote, bt::Vec2 vvote_heading) {
  Robot& r = robots_[robot];
  RobotState& s = r.state;
  s.pvote = std::isfinite(pvote) ? pvote : 0.0;
  const bool finite = std::isfinite(vvote_heading.x) && std::isfinite(vvote_heading.y);
  s.vvote = finite ? r.fromHeading(vvote_heading) : bt::Vec2{};
}

void World::communicate() {
  if (imperfectMessages_) {
    communicateImperfect();  // world_noise.cpp
    return;
  }
  const std::size_t n = robots_.size();
  // Robots of loads that agree by flooding are decided by agreeByFlooding; the rest by the
  // direct rule below (SPEC §8). No robot of one kind ever shares a group with the other.
  std::vector<unsigned char>& flooded = flooded_;
  flooded.assign(n, 0);
  if (anyFloodedLoad_)
    for (std::size_t i = 0; i < n; ++i) flooded[i] = agreesByFlooding(i) ? 1 : 0;

  // Group ids (SPEC §8, Table 7.3) from this step's messages: with the platform down, a robot
  // under a marker of load l joins group l when at least m distinct robots (itself included)
  // report l; otherwise it has no group (a porter leaving its point breaks the group for all).
  // With the platform up the group is kept.
  std::vector<int> group(n);
  for (std::size_t i = 0; i < n; ++i) {
    const RobotState& s = robots_[i].state;
    group[i] = s.group;
    if (s.platform_up || flooded[i]) continue;
    const int l = s.load_seen;
    int count = 0;
    if (l != 0) {
      count = 1;
      for (const std::uint32_t j : neighbours(i))
        if (robots_[j].state.load_seen == l) ++count;
    }
    group[i] = directGroup(s.group, l, count, robots_[i].multiplicity);
  }
  for (std::size_t i = 0; i < n; ++i) robots_[i].state.group = group[i];
  if (anyFloodedLoad_) agreeByFlooding(flooded, [this](std::size_t i) { return neighbours(i); });

  // Negotiation (eq 7.17, 7.18 as amended in SPEC §8): sum the votes of the neighbours of the
  // same non-zero group; no motion while the group's platform command is non-zero.
  for (std::size_t i = 0; i < n; ++i) {
    if (flooded[i]) continue;
    RobotState& s = robots_[i].state;
    double p = s.pvote;
    bt::Vec2 v = s.vvote;
    if (s.group != 0)
      for (const std::uint32_t j : neighbours(i))
        if (robots_[j].state.group == s.group) {
          p += robots_[j].state.pvote;
          v = v + robots_[j].state.vvote;
        }
    s.pgoal = p;
    s.vgoal = (p != 0.0) ? bt::Vec2{} : v;
  }
  // What the next step's sensing knows of these messages: this step's lists, which sense()
  // moves into heard_ before it builds the next ones (no copy of the lists every step).
  heardIsNear_ = true;
  for (Robot& r : robots_) r.messageLoad = r.state.load_seen;
}

void World::act() {
  // Platforms, a load at a time: its porters move their platforms together or not at all.
  // A resting load's group (platform down, g = its id), counted in one pass over the robots.
  // With a platform wait (world_model.cpp) a porter is ready once its p_goal has held long enough.
  const bool waits = waitSteps_ > 0;
  if (waits) countPlatformHolds();
  std::vector<std::size_t> members(loads_.size(), 0);
  std::vector<unsigned char> allLift(loads_.size(), 1);
  for (const Robot& r : robots_)
    if (!r.state.platform_up && r.state.group > 0 && static_cast<std::size_t>(r.state.group) <= loads_.size()) {
      const std::size_t k = static_cast<std::size_t>(r.state.group) - 1;  // load ids are 1..k in order
      ++members[k];
      allLift[k] = allLift[k] && r.state.pgoal > 0.0 && (!waits || platformReady(r));
    }
  for (std::size_t k = 0; k < loads_.size(); ++k) {
    Load& l = loads_[k];
    if (l.state.status == LoadStatus::Resting) {
      // lift() changes only this load's group, so the counts of the later loads stay right.
      if (members[k] == static_cast<std::size_t>(l.state.geometry.porters) && allLift[k]) lift(k);
    } else if (l.state.status == LoadStatus::Carried) {
      bool allLower = true;
      for (int p : l.state.porters) {
        const Robot& r = robots_[static_cast<std::size_t>(p)];
        allLower = allLower && r.state.pgoal < 0.0 && (!waits || platformReady(r));
      }
      if (allLower) lower(k);
    }
  }
  for (Robot& r : robots_) r.state.target_mps = targetVelocity(r.state.vgoal, r.toBody);
  if (noisyMotors_ || !failed_.empty())
    for (std::size_t i = 0; i < robots_.size(); ++i) robots_[i].state.target_mps = noisyTarget(i, robots_[i].state.target_mps);
}

void World::lift(std::size_t k) {
  Load& l = loads_[k];
  l.body->SetType(b2_dynamicBody);
  l.body->SetSleepingAllowed(false);
  l.state.porters.clear();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    if (r.state.platform_up || r.state.group != l.state.id) continue;
    b2WeldJointDef jd;
    jd.Initialize(r.body, l.body, r.body->GetPosition());
    jd.collideConnected = false;
    l.joints.push_back(world_->CreateJoint(&jd));
    r.state.platform_up = true;
    r.state.carrying = static_cast<int>(k);
    r.platformHold = 0;
    l.state.porters.push_back(static_cast<int>(i));
  }
  l.state.status = LoadStatus::Carried;
  if (scoring_) l.state.lifted = true;
}

void World::lower(std::size_t k) {
  Load& l = loads_[k];
  for (b2Joint* j : l.joints) world_->DestroyJoint(j);
  l.joints.clear();
  l.state.position_m = fromB2(l.body->GetPosition());
  l.state.angle_rad = static_cast<double>(l.body->GetAngle());
  bool atNest = false;
  for (int p : l.state.porters) {
    Robot& r = robots_[static_cast<std::size_t>(p)];
    r.state.platform_up = false;
    r.state.carrying = -1;
    r.platformHold = 0;
    for (const bt::Vec2& m : scenario_.nest_markers)
      atNest = atNest || fastLength(r.state.position_m - m) <= scenario_.nest_radius_m;
  }
  l.state.porters.clear();
  if (atNest) {
    deliver(k);  // world_respawn.cpp
  } else {
    l.body->SetType(b2_staticBody);  // at rest where it was put down
    l.state.status = LoadStatus::Resting;
  }
  updateLoadShape(l);
}

void World::physics() {
  if (freeFlight_) {
    physicsWithFreeFlight();  // world_free_flight.cpp
    return;
  }
  for (int sub = 0; sub < kPhysicsStepsPerControl; ++sub) {
    for (std::size_t i = 0; i < robots_.size(); ++i) robots_[i].body->ApplyForceToCenter(toB2(motorForce(i)), true);
    world_->Step(static_cast<float>(kPhysicsStep_s), kVelocityIterations, kPositionIterations);
  }
  ++steps_;
  readPoses();
}

bt::Vec2 World::motorForce(std::size_t i) {
  const Robot& r = robots_[i];
  double mass = kRobotMass_kg;
  if (r.state.carrying >= 0) {
    const LoadGeometry& g = loads_[static_cast<std::size_t>(r.state.carrying)].state.geometry;
    mass += g.mass_kg / g.porters;
  }
  const bt::Vec2 v = fromB2(bodyVelocity(r));
  const bt::Vec2 force = (mass / kForceTau_s) * (r.state.target_mps - v);
  return noisyMotors_ ? force + forceNoise(i) : force;
}

void World::readPoses() {
  for (Robot& r : robots_) {
    r.state.position_m = fromB2(r.body->GetPosition());
    r.state.velocity_mps = fromB2(bodyVelocity(r));
  }
  for (Load& l : loads_)
    if (l.state.status == LoadStatus::Carried) {
      l.state.position_m = fromB2(l.body->GetPosition());
      l.state.angle_rad = static_cast<double>(l.body->GetAngle());
      updateLoadShape(l);
    }
}

void World::beginScoring() {
  scoring_ = true;
  scoreStart_ = steps_;
  for (Load& l : loads_) {
    l.state.x_initial_m = l.state.position_m.x;
    l.state.position_initial_m = l.state.position_m;
    std::fill(l.state.cover_s.begin(), l.state.cover_s.end(), 0.0);
    std::fill(l.coverSteps.begin(), l.coverSteps.end(), 0);
    l.state.lifted = l.state.status == LoadStatus::Carried;
    if (l.state.status != LoadStatus::Delivered) {  // a load in the arena starts its first life now
      l.state.deliveries = 0;
      l.state.delivered_at_s = -1;
    }
  }
  scheduleFailures();
}

bool World::allDelivered() const {
  return std::all_of(loads_.begin(), loads_.end(),
                     [](const Load& l) { return l.state.status == LoadStatus::Delivered; });
}

}  // namespace swarmbt::sim
