#pragma once
// A synthetic trace in the format of docs/trace-format.md, for the viz tests: robots drive in
// circles; robots 2 and 3 lift load 1 at t = 3 s, carry it east and lower it in the nest at
// t = 7 s (delivered); load 2 stays at rest. Numbers have 4 decimals, as the simulator writes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "bt/vec2.h"

namespace swarmbt::viz::testing {

struct FixtureSpec {
  int robots = 4;
  int loads = 2;  ///< load 1 is carried and delivered; loads 2.. stay at rest
  double duration_s = 10.0;  ///< steps at 0.1, 0.2, ..., duration
  double t_explore_s = 1.0;
  bool summary = true;
  std::string scenario = "fixture";
};

inline std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", v);
  std::string s = b;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

/// Robot i's pose at time t in the fixture (also what the tests expect to see drawn).
struct FixturePose {
  double x, y, heading;
  int platform, group;
};

inline double carryProgress(double t) { return std::clamp((t - 3.0) / 4.0, 0.0, 1.0); }

/// Load 1 moves from (0, 0) to (1.8, 0) while carried (3 s .. 7 s).
inline bt::Vec2 load1Position(double t) { return {1.8 * carryProgress(t), 0.0}; }

inline FixturePose fixturePose(int i, double t) {
  if (i == 2 || i == 3) {  // porters: under the lifting points of load 1 (+-0.325 m along y)
    const bt::Vec2 c = load1Position(t);
    const bool carrying = t >= 3.0 && t < 7.0;
    const double heading = carrying ? 0.0 : (i == 2 ? 1.0 : -1.0);
    return {c.x, c.y + (i == 2 ? 0.325 : -0.325), heading, carrying ? 1 : 0, t >= 2.0 && t < 7.0 ? 1 : 0};
  }
  // The others on circles of 0.3 m radius, four to a row, west of the nest.
  const double w = 0.4, phase = 1.3 * i;
  const double cx = -1.8 + 0.9 * (i % 4), cy = 1.8 - 0.9 * (i / 4);
  const double a = w * t + phase;
  return {cx + 0.3 * std::cos(a), cy + 0.3 * std::sin(a), bt::wrapAngle(a + std::numbers::pi / 2), 0, 0};
}

inline int fixtureSteps(const FixtureSpec& spec) { return static_cast<int>(std::lround(spec.duration_s / 0.1)); }

inline double fixtureTime(int k) { return std::round((k + 1) * 1000.0) / 10000.0; }  // 0.1 * (k + 1), 4 decimals

inline std::string loadsJson(int loads) {
  std::string out;
  for (int id = 1; id <= loads; ++id)
    out += std::string(id > 1 ? "," : "") + "{\"id\":" + std::to_string(id) +
           ",\"porters\":2,\"outline\":[[-0.1,-0.4],[0.1,-0.4],[0.1,0.4],[-0.1,0.4]],"
           "\"lifting_points\":[[0,-0.325],[0,0.325]]}";
  return out;
}

inline std::string fixtureTrace(const FixtureSpec& spec = {}) {
  std::string out =
      "{\"type\":\"header\",\"version\":1,\"scenario\":\"" + spec.scenario +
      "\",\"seed\":7,"
      "\"arena\":{\"xmin\":-2.5,\"xmax\":2.5,\"ymin\":-2.5,\"ymax\":2.5},"
      "\"nest_markers\":[[2.5,-2],[2.5,-1],[2.5,0],[2.5,1],[2.5,2]],\"r_nest\":1.0,"
      "\"robot_radius\":0.125,\"robots\":" +
      std::to_string(spec.robots) +
      ",\"loads\":[" +
      loadsJson(spec.loads) +
      "],\"control_period\":0.1,\"t_explore\":" +
      num(spec.t_explore_s) + ",\"t_sim\":" + num(spec.duration_s - spec.t_explore_s) + "}\n";
  const int steps = fixtureSteps(spec);
  for (int k = 0; k < steps; ++k) {
    const double t = fixtureTime(k);
    out += "{\"type\":\"step\",\"t\":" + num(t) + ",\"phase\":\"" + (t <= spec.t_explore_s + 1e-9 ? "explore" : "control") +
           "\",\"robots\":[";
    for (int i = 0; i < spec.robots; ++i) {
      const FixturePose p = fixturePose(i, t);
      out += std::string(i ? "," : "") + "[" + num(p.x) + "," + num(p.y) + "," + num(0.5) + "," + num(p.heading) + "," +
             std::to_string(p.platform) + "," + std::to_string(p.group) + "," + (p.group ? "1" : "0") + ",0," +
             num(p.platform ? 0.2 : 0) + "," + num(0) + "]";
    }
    const bt::Vec2 l1 = load1Position(t);
    const int state1 = t < 3.0 ? 0 : t < 7.0 ? 1 : 2;
    out += "],\"loads\":[[" + num(l1.x) + "," + num(l1.y) + ",0," + std::to_string(state1) + "]";
    for (int id = 2; id <= spec.loads; ++id) out += ",[-1.5," + num(-1.5 + 1.5 * (id - 2)) + ",0.7854,0]";
    out += "]}\n";
  }
  if (spec.summary)
    out +=
        "{\"type\":\"summary\",\"fitness\":0.8,\"normalised\":0.4667,\"lifted\":1,\"delivered\":1,"
        "\"loads\":[{\"id\":1,\"porters\":2,\"f1\":0.5,\"f2\":0,\"f3\":0.3,\"lifted\":true,\"delivered\":true,"
        "\"delivered_at\":7.0},{\"id\":2,\"porters\":2,\"f1\":0,\"f2\":-1,\"f3\":0,\"lifted\":false,"
        "\"delivered\":false,\"delivered_at\":null}]}\n";
  return out;
}

}  // namespace swarmbt::viz::testing
