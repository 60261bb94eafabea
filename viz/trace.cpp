#include "viz/trace.h"

#include <cmath>
#include <cstdio>

#include "bt/file_io.h"
#include "bt/json.h"
#include "bt/limits.h"

namespace swarmbt::viz {

namespace {

constexpr std::size_t kMaxDiagnostics = 20;

/// A number as a person would write it in a message: "4.5", "0.2", "3".
std::string show(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

/// A problem in one line: `path` is where in the line's JSON (e.g. "robots[3][4]").
struct LineError {
  std::string path;
  std::string message;
};

using bt::Json;

/// "null", "a boolean", "a number", "a string", "an array", "an object".
std::string describe(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    default: return "no value";
  }
}

/// The member named `key` of an object; nullptr when absent or not an object.
const Json* find(const Json& object, std::string_view key) {
  if (!object.is_object()) return nullptr;
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const Json& member(const Json& object, std::string_view key) {
  const Json* value = find(object, key);
  if (!value) throw LineError{std::string(key), "missing"};
  return *value;
}

double number(const Json& value, const std::string& path) {
  if (!value.is_number()) throw LineError{path, "expected a number, got " + describe(value)};
  return value.get<double>();
}

int integer(const Json& value, const std::string& path, int lo, int hi) {
  const double v = number(value, path);
  if (v != std::floor(v) || v < lo || v > hi)
    throw LineError{path, "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                              "], got " + show(v)};
  return static_cast<int>(v);
}

const Json& array(const Json& value, const std::string& path) {
  if (!value.is_array()) throw LineError{path, "expected an array, got " + describe(value)};
  return value;
}

bt::Vec2 point(const Json& value, const std::string& path) {
  const Json& xy = array(value, path);
  if (xy.size() != 2) throw LineError{path, "expected [x,y], got " + std::to_string(xy.size()) + " entries"};
  return {number(xy[0], path + "[0]"), number(xy[1], path + "[1]")};
}

std::vector<bt::Vec2> points(const Json& value, const std::string& path) {
  std::vector<bt::Vec2> out;
  const Json& list = array(value, path);
  for (std::size_t i = 0; i < list.size(); ++i) out.push_back(point(list[i], path + "[" + std::to_string(i) + "]"));
  return out;
}

double optionalNumber(const Json& object, std::string_view key, double fallback) {
  const Json* value = find(object, key);
  return value ? number(*value, std::string(key)) : fallback;
}

TraceHeader readHeader(const Json& line) {
  TraceHeader h;
  h.version = integer(member(line, "version"), "version", 0, 1000000);
  if (h.version != 1) throw LineError{"version", "this swarmbt reads trace version 1, got " + std::to_string(h.version)};
  if (const Json* s = find(line, "scenario")) {
    if (!s->is_string()) throw LineError{"scenario", "expected a string"};
    h.scenario = s->get<std::string>();
  }
  if (const Json* s = find(line, "seed")) {
    // Exact for every 64-bit seed; a seed written as a real number must be whole.
    if (s->is_number_unsigned()) {
      h.seed = s->get<std::uint64_t>();
    } else {
      const double seed = number(*s, "seed");
      // 2^64 and above fit no seed (a cast would be undefined: found by fuzz_trace).
      if (!(seed >= 0 && seed < 18446744073709551616.0) || seed != std::floor(seed))
        throw LineError{"seed", "expected a whole number in 0..18446744073709551615"};
      h.seed = static_cast<std::uint64_t>(seed);
    }
  }
  const Json& arena = member(line, "arena");
  h.xmin_m = number(member(arena, "xmin"), "arena.xmin");
  h.xmax_m = number(member(arena, "xmax"), "arena.xmax");
  h.ymin_m = number(member(arena, "ymin"), "arena.ymin");
  h.ymax_m = number(member(arena, "ymax"), "arena.ymax");
  if (!(h.xmin_m < h.xmax_m) || !(h.ymin_m < h.ymax_m))
    throw LineError{"arena", "needs xmin < xmax and ymin < ymax"};
  // As in scenarios (sim/scenario.cpp): at most 100 m a side, centred, so that no side is more
  // than 50 m from the origin. The drawings' loops (a grid line per metre) stay short.
  for (const double side : {h.xmin_m, h.xmax_m, h.ymin_m, h.ymax_m})
    if (!(std::fabs(side) <= kTraceArenaReach_m))
      throw LineError{"arena", "every side must lie within 50 m of the origin, as in a scenario, got " + show(side)};
  h.nest_markers = points(member(line, "nest_markers"), "nest_markers");
  h.r_nest_m = number(member(line, "r_nest"), "r_nest");
  h.robot_radius_m = number(member(line, "robot_radius"), "robot_radius");
  if (!(h.robot_radius_m > 0)) throw LineError{"robot_radius", "must be > 0"};
  h.robots = integer(member(line, "robots"), "robots", 0, 100000);
  const Json& loads = array(member(line, "loads"), "loads");
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const std::string path = "loads[" + std::to_string(i) + "]";
    TraceLoad load;
    load.id = integer(member(loads[i], "id"), path + ".id", 0, 1000000);
    load.porters = integer(member(loads[i], "porters"), path + ".porters", 0, 1000);
    load.outline = points(member(loads[i], "outline"), path + ".outline");
    if (load.outline.size() < 2) throw LineError{path + ".outline", "needs at least 2 points"};
    load.lifting_points = points(member(loads[i], "lifting_points"), path + ".lifting_points");
    if (loads[i].contains("hole")) {
      load.hole = points(loads[i]["hole"], path + ".hole");
      if (load.hole.size() < 3) throw LineError{path + ".hole", "needs at least 3 points"};
    }
    h.loads.push_back(std::move(load));
  }
  h.control_period_s = number(member(line, "control_period"), "control_period");
  if (!(h.control_period_s > 0)) throw LineError{"control_period", "must be > 0"};
  h.t_explore_s = optionalNumber(line, "t_explore", 0.0);
  h.t_sim_s = optionalNumber(line, "t_sim", 0.0);
  if (const Json* c = find(line, "continuous")) {
    if (!c->is_boolean()) throw LineError{"continuous", "expected true or false"};
    h.continuous = c->get<bool>();
  }
  return h;
}

TraceStep readStep(const Json& line, const TraceHeader& header) {
  TraceStep step;
  step.t_s = number(member(line, "t"), "t");
  const Json& phase = member(line, "phase");
  if (!phase.is_string() || (phase != "explore" && phase != "control"))
    throw LineError{"phase", "expected \"explore\" or \"control\""};
  step.control = phase == "control";

  const Json& robots = array(member(line, "robots"), "robots");
  if (robots.size() != static_cast<std::size_t>(header.robots))
    throw LineError{"robots", "has " + std::to_string(robots.size()) + " entries, the header says " +
                                  std::to_string(header.robots)};
  step.robots.reserve(robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string path = "robots[" + std::to_string(i) + "]";
    const Json& f = array(robots[i], path);
    if (f.size() < 6)
      throw LineError{path, "expected [x,y,theta,heading,platform,group,...], got " + std::to_string(f.size()) +
                                " entries"};
    auto at = [&](std::size_t k) { return path + "[" + std::to_string(k) + "]"; };
    RobotSample r;
    r.x_m = number(f[0], at(0));
    r.y_m = number(f[1], at(1));
    r.theta_rad = number(f[2], at(2));
    r.heading_rad = number(f[3], at(3));
    r.platform = integer(f[4], at(4), 0, 1);
    r.group = integer(f[5], at(5), 0, 1000000);
    if (f.size() > 6) r.load_seen = integer(f[6], at(6), 0, 1000000);
    if (f.size() > 7) r.pvote = number(f[7], at(7));
    if (f.size() > 8) r.vvote_r = number(f[8], at(8));
    if (f.size() > 9) r.vvote_a_rad = number(f[9], at(9));
    step.robots.push_back(r);
  }

  const Json& loads = array(member(line, "loads"), "loads");
  if (loads.size() != header.loads.size())
    throw LineError{"loads", "has " + std::to_string(loads.size()) + " entries, the header says " +
                                 std::to_string(header.loads.size())};
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const std::string path = "loads[" + std::to_string(i) + "]";
    const Json& f = array(loads[i], path);
    if (f.size() < 4)
      throw LineError{path, "expected [x,y,angle,state], got " + std::to_string(f.size()) + " entries"};
    LoadSample l;
    l.x_m = number(f[0], path + "[0]");
    l.y_m = number(f[1], path + "[1]");
    l.angle_rad = number(f[2], path + "[2]");
    l.state = static_cast<LoadState>(integer(f[3], path + "[3]", 0, 2));
    if (f.size() > 4) l.deliveries = integer(f[4], path + "[4]", 0, 100000000);
    step.loads.push_back(l);
  }

  if (const Json* failed = find(line, "failed")) {
    const Json& list = array(*failed, "failed");
    int previous = -1;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string path = "failed[" + std::to_string(k) + "]";
      const int i = integer(list[k], path, 0, 100000);
      if (i >= header.robots)
        throw LineError{path, "robot " + std::to_string(i) + " does not exist (the header says " +
                                  std::to_string(header.robots) + " robots)"};
      if (i <= previous) throw LineError{path, "the indices must ascend"};
      previous = i;
      step.robots[static_cast<std::size_t>(i)].failed = true;
    }
    step.lists_failed = true;
  }
  return step;
}

TraceSummary readSummary(const Json& line) {
  TraceSummary s;
  s.fitness = optionalNumber(line, "fitness", 0.0);
  s.normalised = optionalNumber(line, "normalised", 0.0);
  if (const Json* v = find(line, "lifted")) s.lifted = integer(*v, "lifted", 0, 1000000);
  if (const Json* v = find(line, "delivered")) s.delivered = integer(*v, "delivered", 0, 1000000);
  if (const Json* v = find(line, "deliveries")) s.deliveries = integer(*v, "deliveries", 0, 100000000);
  return s;
}

}  // namespace

std::optional<Trace> parseTrace(std::string_view text, const std::string& file, bt::Diagnostics& diagnostics) {
  Trace trace;
  const std::size_t errors_before = diagnostics.size();
  auto report = [&](int line, std::string path, std::string message) {
    if (diagnostics.size() - errors_before < kMaxDiagnostics)
      diagnostics.push_back({file, line, std::move(path), std::move(message)});
  };
  bool have_header = false;
  bool have_summary = false;
  int line_no = 0;
  int summary_line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;  // blank lines are allowed

    std::string json_error;
    const Json value = bt::parseJson(line, &json_error);
    if (value.is_discarded()) {
      report(line_no, "", "not valid JSON: " + json_error);
      if (!have_header) break;
      continue;
    }
    try {
      if (!value.is_object()) throw LineError{"", "expected a JSON object, got " + describe(value)};
      const Json* found = find(value, "type");
      if (!found || !found->is_string()) throw LineError{"type", "missing (\"header\", \"step\" or \"summary\")"};
      const std::string type = found->get<std::string>();
      if (!have_header) {
        if (type != "header")
          throw LineError{"type", "the first line of a trace must be the header, got \"" + bt::quoted(type) + "\""};
        trace.header = readHeader(value);
        have_header = true;
      } else if (have_summary) {
        throw LineError{"", "text after the summary line " + std::to_string(summary_line)};
      } else if (type == "step") {
        TraceStep step = readStep(value, trace.header);
        if (!trace.steps.empty() && !(step.t_s > trace.steps.back().t_s))
          throw LineError{"t", "times must increase: " + show(step.t_s) + " after " + show(trace.steps.back().t_s)};
        trace.steps.push_back(std::move(step));
      } else if (type == "summary") {
        trace.summary = readSummary(value);
        have_summary = true;
        summary_line = line_no;
      } else {
        throw LineError{"type", "expected \"step\" or \"summary\", got \"" + bt::quoted(type) + "\""};
      }
    } catch (const LineError& e) {
      report(line_no, e.path, e.message);
      if (!have_header) break;  // without a header no step line can be checked
    }
  }
  if (diagnostics.size() > errors_before) return std::nullopt;
  if (!have_header) {
    report(0, "", "empty trace: expected a header line");
    return std::nullopt;
  }
  if (trace.steps.empty()) {
    report(line_no, "", "the trace has no step lines");
    return std::nullopt;
  }
  return trace;
}

std::optional<Trace> readTrace(const std::string& path, bt::Diagnostics& diagnostics) {
  std::string error;
  const std::optional<std::string> text = bt::readTextFile(path, &error);
  if (!text) {
    diagnostics.push_back({path, 0, "", "cannot read the trace: " + error});
    return std::nullopt;
  }
  return parseTrace(*text, path, diagnostics);
}

std::size_t stepAt(const Trace& trace, double t_s) {
  // Binary search for the first step later than t_s; the one before it is shown.
  std::size_t lo = 0, hi = trace.steps.size();
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (trace.steps[mid].t_s <= t_s + 1e-9) lo = mid + 1;
    else hi = mid;
  }
  return lo == 0 ? 0 : lo - 1;
}

}  // namespace swarmbt::viz
