#include "sim/trace.h"

#include "bt/file_io.h"
#include "bt/json.h"
#include "sim/constants.h"
#include "sim/evaluation.h"
#include "sim/world.h"

namespace swarmbt::sim {
namespace {

using bt::Json;

// The trace format's numbers: rounded to 4 decimals (docs/trace-format.md).
Json num(double v) { return bt::jsonRounded(v, 4); }

Json point(bt::Vec2 p) { return Json::array({num(p.x), num(p.y)}); }

Json points(const std::vector<bt::Vec2>& list) {
  Json out = Json::array();
  for (const bt::Vec2& p : list) out.push_back(point(p));
  return out;
}

}  // namespace

void JsonLinesTrace::begin(const World& world, std::uint64_t seed) {
  const Scenario& s = world.scenario();
  const Region a = s.arena();
  Json h;
  h["type"] = "header";
  h["version"] = 1;
  h["scenario"] = s.name;
  h["seed"] = seed;
  h["arena"] = {{"xmin", num(a.xmin_m)}, {"xmax", num(a.xmax_m)}, {"ymin", num(a.ymin_m)}, {"ymax", num(a.ymax_m)}};
  h["nest_markers"] = points(s.nest_markers);
  h["r_nest"] = num(s.nest_radius_m);
  h["robot_radius"] = num(kRobotRadius_m);
  h["robots"] = world.robotCount();
  Json loads = Json::array();
  for (std::size_t k = 0; k < world.loadCount(); ++k) {
    const LoadState& l = world.load(k);
    Json load = {{"id", l.id},
                 {"porters", l.geometry.porters},
                 {"outline", points(l.geometry.outline)},
                 {"lifting_points", points(l.geometry.lifting_points)}};
    if (!l.geometry.hole.empty()) load["hole"] = points(l.geometry.hole);  // frames of 5..8 porters
    loads.push_back(std::move(load));
  }
  h["loads"] = std::move(loads);
  h["control_period"] = num(kControlPeriod_s);
  h["t_explore"] = num(s.t_explore_s);
  h["t_sim"] = num(s.t_sim_s);
  if (s.loads_return) h["continuous"] = true;  // the continuous task: step lines count deliveries
  if (every_ > 1) h["trace_every"] = every_;    // only every K-th step line (and the last)
  text_ = bt::jsonText(h) + "\n";
  steps_ = 0;
  pending_.clear();
}

void JsonLinesTrace::step(const World& world) {
  Json robots = Json::array();
  for (std::size_t i = 0; i < world.robotCount(); ++i) {
    const RobotState& r = world.robot(i);
    robots.push_back({num(r.position_m.x), num(r.position_m.y), num(r.theta_rad), num(r.heading_rad),
                      r.platform_up ? 1 : 0, r.group, r.load_seen, num(r.pvote), num(r.vvote.length()),
                      num(r.vvote.angle())});
  }
  Json loads = Json::array();
  const bool continuous = world.scenario().loads_return;
  for (std::size_t k = 0; k < world.loadCount(); ++k) {
    const LoadState& l = world.load(k);
    Json load = {num(l.position_m.x), num(l.position_m.y), num(l.angle_rad), static_cast<int>(l.status)};
    if (continuous) load.push_back(l.deliveries);
    loads.push_back(std::move(load));
  }
  Json line;
  line["type"] = "step";
  line["t"] = num(world.time_s());
  line["phase"] = world.scoring() ? "control" : "explore";
  line["robots"] = std::move(robots);
  line["loads"] = std::move(loads);
  if (world.scenario().failures.any()) {  // docs/noise.md: only with <Failures>
    Json failed = Json::array();
    for (std::size_t i = 0; i < world.robotCount(); ++i)
      if (world.failed(i)) failed.push_back(i);
    line["failed"] = std::move(failed);
  }
  if (steps_++ % every_ == 0) {
    text_ += bt::jsonText(line) + "\n";
    pending_.clear();
  } else {
    pending_ = bt::jsonText(line) + "\n";
  }
}

void JsonLinesTrace::end(const Evaluation& result) {
  text_ += pending_;  // the last step, if the stride skipped it
  pending_.clear();
  Json summary = {{"type", "summary"}};
  const Json run = toJsonValue(result, 4);
  for (const auto& [key, value] : run.items()) summary[key] = value;
  text_ += bt::jsonText(summary) + "\n";
}

bool JsonLinesTrace::write(const std::string& path, std::string* error) const {
  return bt::writeFileAtomic(path, text_, error);
}

std::uint64_t hashText(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace swarmbt::sim
