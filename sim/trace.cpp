#include "sim/trace.h"

#include <cstdio>

#include "bt/file_io.h"
#include "sim/constants.h"
#include "sim/evaluation.h"
#include "sim/number_format.h"
#include "sim/world.h"

namespace swarmbt::sim {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

void point(std::string& out, bt::Vec2 p) {
  out += '[';
  appendRounded4(out, p.x);
  out += ',';
  appendRounded4(out, p.y);
  out += ']';
}

}  // namespace

void JsonLinesTrace::begin(const World& world, std::uint64_t seed) {
  const Scenario& s = world.scenario();
  const Region a = s.arena();
  std::string& t = text_;
  t.clear();
  t += "{\"type\":\"header\",\"version\":1,\"scenario\":" + quoted(s.name) + ",\"seed\":" + std::to_string(seed);
  t += ",\"arena\":{\"xmin\":" + formatRounded(a.xmin_m) + ",\"xmax\":" + formatRounded(a.xmax_m) +
       ",\"ymin\":" + formatRounded(a.ymin_m) + ",\"ymax\":" + formatRounded(a.ymax_m) + "}";
  t += ",\"nest_markers\":[";
  for (std::size_t k = 0; k < s.nest_markers.size(); ++k) {
    if (k) t += ',';
    point(t, s.nest_markers[k]);
  }
  t += "],\"r_nest\":" + formatRounded(s.nest_radius_m) + ",\"robot_radius\":" + formatRounded(kRobotRadius_m) +
       ",\"robots\":" + std::to_string(world.robotCount()) + ",\"loads\":[";
  for (std::size_t k = 0; k < world.loadCount(); ++k) {
    const LoadState& l = world.load(k);
    if (k) t += ',';
    t += "{\"id\":" + std::to_string(l.id) + ",\"porters\":" + std::to_string(l.geometry.porters) + ",\"outline\":[";
    for (std::size_t v = 0; v < l.geometry.outline.size(); ++v) {
      if (v) t += ',';
      point(t, l.geometry.outline[v]);
    }
    t += "],\"lifting_points\":[";
    for (std::size_t v = 0; v < l.geometry.lifting_points.size(); ++v) {
      if (v) t += ',';
      point(t, l.geometry.lifting_points[v]);
    }
    t += "]}";
  }
  t += "],\"control_period\":" + formatRounded(kControlPeriod_s) + ",\"t_explore\":" + formatRounded(s.t_explore_s) +
       ",\"t_sim\":" + formatRounded(s.t_sim_s) + "}\n";
}

void JsonLinesTrace::step(const World& world) {
  std::string& t = text_;
  t += "{\"type\":\"step\",\"t\":";
  appendRounded4(t, world.time_s());
  t += world.scoring() ? ",\"phase\":\"control\",\"robots\":[" : ",\"phase\":\"explore\",\"robots\":[";
  for (std::size_t i = 0; i < world.robotCount(); ++i) {
    const RobotState& r = world.robot(i);
    if (i) t += ',';
    t += '[';
    appendRounded4(t, r.position_m.x);
    t += ',';
    appendRounded4(t, r.position_m.y);
    t += ',';
    appendRounded4(t, r.theta_rad);
    t += ',';
    appendRounded4(t, r.heading_rad);
    t += r.platform_up ? ",1," : ",0,";
    t += std::to_string(r.group);
    t += ',';
    t += std::to_string(r.load_seen);
    t += ',';
    appendRounded4(t, r.pvote);
    t += ',';
    appendRounded4(t, r.vvote.length());
    t += ',';
    appendRounded4(t, r.vvote.angle());
    t += ']';
  }
  t += "],\"loads\":[";
  for (std::size_t k = 0; k < world.loadCount(); ++k) {
    const LoadState& l = world.load(k);
    if (k) t += ',';
    t += '[';
    appendRounded4(t, l.position_m.x);
    t += ',';
    appendRounded4(t, l.position_m.y);
    t += ',';
    appendRounded4(t, l.angle_rad);
    t += ',';
    t += std::to_string(static_cast<int>(l.status));
    t += ']';
  }
  t += "]}\n";
}

void JsonLinesTrace::end(const Evaluation& result) {
  const std::string run = toJson(result, 4);  // {"seed":..,"fitness":..,...}
  text_ += "{\"type\":\"summary\"," + run.substr(1) + "\n";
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
