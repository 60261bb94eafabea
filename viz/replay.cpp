#include "viz/replay.h"

#include <algorithm>
#include <vector>

#include "bt/file_io.h"
#include "bt/json.h"
#include "viz/scene_svg.h"
#include "viz/svg_text.h"

namespace swarmbt::viz {

namespace {

struct Field {
  std::string_view key;  ///< e.g. "{{SCENE}}"
  std::string value;
};

/// The template with each {{KEY}} replaced; a single pass over the template, so text put in
/// (a scenario's name, the trace) is never searched for keys.
std::string expand(std::string_view page, const std::vector<Field>& fields) {
  std::string out;
  std::size_t pos = 0;
  while (pos < page.size()) {
    const std::size_t at = page.find("{{", pos);
    if (at == std::string_view::npos) break;
    out.append(page.substr(pos, at - pos));
    pos = at;
    bool matched = false;
    for (const Field& f : fields)
      if (page.substr(at, f.key.size()) == f.key) {
        out += f.value;
        pos = at + f.key.size();
        matched = true;
        break;
      }
    if (!matched) {
      out += "{{";
      pos = at + 2;
    }
  }
  out.append(page.substr(pos));
  return out;
}

/// The trace as the page's script reads it: per step, robots as a flat [x,y,heading,platform,
/// group, ...] list and loads as [x,y,angle,state, ...], metres and radians to 3 decimals.
bt::Json traceData(const Trace& trace, const std::vector<std::size_t>& kept) {
  const TraceHeader& h = trace.header;
  const SceneLayout L = sceneLayout(h);
  auto rounded = [](double v, int decimals) { return bt::jsonNumber(roundTo(v, decimals)); };
  bt::Json data;
  data["status"] = statusLine(trace);
  data["robots"] = h.robots;
  data["loadIds"] = bt::Json::array();
  for (const TraceLoad& l : h.loads) data["loadIds"].push_back(l.id);
  // The layout goes in exactly (shortest round-trip text), so that the page computes the same
  // pixels as sceneSvg().
  data["scale"] = bt::jsonNumber(L.scale_px_per_m);
  data["ox"] = bt::jsonNumber(L.origin_x_px);
  data["oy"] = bt::jsonNumber(L.origin_y_px);
  data["palette"] = bt::Json::array();
  for (const auto& colour : kGroupPalette) data["palette"].push_back(std::string(colour));
  data["ungrouped"] = std::string(kUngroupedColour);
  data["loadFillOpacity"] = bt::Json::array();
  for (const double o : kLoadFillOpacity) data["loadFillOpacity"].push_back(rounded(o, 2));
  bt::Json times = bt::Json::array(), control = bt::Json::array(), robots = bt::Json::array(),
           loads = bt::Json::array(), failed = bt::Json::array(), deliveries = bt::Json::array();
  const bool listsFailures = trace.listsFailures();
  for (const std::size_t k : kept) {
    const TraceStep& step = trace.steps[k];
    times.push_back(rounded(step.t_s, 4));
    control.push_back(step.control ? 1 : 0);
    bt::Json r = bt::Json::array();
    for (const RobotSample& robot : step.robots) {
      r.push_back(rounded(robot.x_m, 3));
      r.push_back(rounded(robot.y_m, 3));
      r.push_back(rounded(robot.heading_rad, 3));
      r.push_back(robot.platform);
      r.push_back(robot.group);
    }
    robots.push_back(std::move(r));
    bt::Json l = bt::Json::array();
    for (const LoadSample& load : step.loads) {
      l.push_back(rounded(load.x_m, 3));
      l.push_back(rounded(load.y_m, 3));
      l.push_back(rounded(load.angle_rad, 3));
      l.push_back(static_cast<int>(load.state));
    }
    loads.push_back(std::move(l));
    if (listsFailures) {
      bt::Json f = bt::Json::array();
      for (std::size_t i = 0; i < step.robots.size(); ++i)
        if (step.robots[i].failed) f.push_back(i);
      failed.push_back(std::move(f));
    }
    if (h.continuous) deliveries.push_back(deliveriesAt(step));
  }
  data["t"] = std::move(times);
  data["control"] = std::move(control);
  data["R"] = std::move(robots);
  data["L"] = std::move(loads);
  if (listsFailures) {
    data["failedFill"] = std::string(kFailedFill);
    data["F"] = std::move(failed);  // per step: the failed robots' indices
  }
  if (h.continuous) data["N"] = std::move(deliveries);  // per step: all deliveries so far
  return data;
}

std::string infoLine(const Trace& trace, std::size_t kept) {
  const TraceHeader& h = trace.header;
  std::string info = (h.scenario.empty() ? std::string("run") : "scenario " + h.scenario) + ", seed " +
                     std::to_string(h.seed) + ", control period " + formatNumber(h.control_period_s, 4) + " s";
  if (h.t_explore_s > 0 || h.t_sim_s > 0)
    info += ", exploration " + formatNumber(h.t_explore_s, 1) + " s + controller " + formatNumber(h.t_sim_s, 1) + " s";
  if (trace.summary)
    info += "; fitness " + formatNumber(trace.summary->fitness, 3) + " (normalised " +
            formatNumber(trace.summary->normalised, 3) + "), lifted " + std::to_string(trace.summary->lifted) +
            ", delivered " + std::to_string(trace.summary->delivered);
  if (kept < trace.steps.size())
    info += "; " + std::to_string(kept) + " of the " + std::to_string(trace.steps.size()) + " steps shown";
  return info;
}

}  // namespace

std::vector<std::size_t> replaySteps(const Trace& trace) {
  const std::size_t n = trace.steps.size();
  const std::size_t robots = std::max<std::size_t>(static_cast<std::size_t>(std::max(trace.header.robots, 0)), 1);
  std::size_t stride = 1;
  auto keptWith = [&](std::size_t k) { return n == 0 ? 0 : (n - 1) / k + 1 + ((n - 1) % k != 0 ? 1 : 0); };
  while (keptWith(stride) * robots > kReplayMaxRobotSteps && keptWith(stride) > 2) ++stride;
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < n; k += stride) kept.push_back(k);
  if (n > 0 && kept.back() != n - 1) kept.push_back(n - 1);
  return kept;
}

std::string replayHtml(const Trace& trace, const std::string& title) {
  const std::vector<std::size_t> kept = replaySteps(trace);
  return expand(replayTemplate(), {{"{{TITLE}}", xmlEscape("swarmbt replay: " + title)},
                                    {"{{INFO}}", xmlEscape(infoLine(trace, kept.size()))},
                                    {"{{LAST_STEP}}", std::to_string(kept.size() - 1)},
                                    {"{{SCENE}}", sceneSvg(trace, 0, false)},
                                    {"{{DATA}}", bt::jsonTextForHtml(traceData(trace, kept))}});
}

bool writeReplay(const Trace& trace, const std::string& path, std::string* error) {
  if (trace.steps.empty()) {
    if (error) *error = "the trace has no steps to show";
    return false;
  }
  std::string title = path;
  const std::size_t slash = title.find_last_of('/');
  if (slash != std::string::npos) title.erase(0, slash + 1);
  return bt::writeFileAtomic(path, replayHtml(trace, title), error);
}

}  // namespace swarmbt::viz
