#include "viz/replay.h"

#include <charconv>
#include <vector>

#include "bt/file_io.h"
#include "viz/json.h"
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

/// The shortest text that reads back as exactly `v` (JSON allows the exponent form).
std::string exact(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

/// The trace as the page's script reads it: per step, robots as a flat [x,y,heading,platform,
/// group, ...] list and loads as [x,y,angle,state, ...], metres and radians to 3 decimals.
std::string traceData(const Trace& trace) {
  const TraceHeader& h = trace.header;
  const SceneLayout L = sceneLayout(h);
  std::string out;
  out.reserve(trace.steps.size() * (h.robots * 26 + h.loads.size() * 24 + 16) + 1024);
  out += "{\"status\":" + jsonQuote(statusLine(trace));
  out += ",\"robots\":" + std::to_string(h.robots);
  out += ",\"loadIds\":[";
  for (std::size_t i = 0; i < h.loads.size(); ++i) out += (i ? "," : "") + std::to_string(h.loads[i].id);
  // The layout goes in exactly (shortest round-trip text), so that the page computes the same
  // pixels as sceneSvg().
  out += "],\"scale\":" + exact(L.scale_px_per_m) + ",\"ox\":" + exact(L.origin_x_px) + ",\"oy\":" + exact(L.origin_y_px);
  out += ",\"palette\":[";
  for (std::size_t i = 0; i < kGroupPalette.size(); ++i) out += (i ? "," : "") + jsonQuote(kGroupPalette[i]);
  out += "],\"ungrouped\":" + jsonQuote(kUngroupedColour) + ",\"loadFillOpacity\":[";
  for (std::size_t i = 0; i < kLoadFillOpacity.size(); ++i) out += (i ? "," : "") + formatNumber(kLoadFillOpacity[i], 2);
  out += "],\n\"t\":[";
  for (std::size_t k = 0; k < trace.steps.size(); ++k) out += (k ? "," : "") + formatNumber(trace.steps[k].t_s, 4);
  out += "],\n\"control\":[";
  for (std::size_t k = 0; k < trace.steps.size(); ++k) out += k ? (trace.steps[k].control ? ",1" : ",0") : (trace.steps[k].control ? "1" : "0");
  out += "],\n\"R\":[";
  for (std::size_t k = 0; k < trace.steps.size(); ++k) {
    out += k ? ",\n[" : "\n[";
    bool first = true;
    for (const RobotSample& r : trace.steps[k].robots) {
      if (!first) out += ',';
      first = false;
      out += formatNumber(r.x_m, 3) + "," + formatNumber(r.y_m, 3) + "," + formatNumber(r.heading_rad, 3) + "," +
             std::to_string(r.platform) + "," + std::to_string(r.group);
    }
    out += ']';
  }
  out += "],\n\"L\":[";
  for (std::size_t k = 0; k < trace.steps.size(); ++k) {
    out += k ? ",\n[" : "\n[";
    bool first = true;
    for (const LoadSample& l : trace.steps[k].loads) {
      if (!first) out += ',';
      first = false;
      out += formatNumber(l.x_m, 3) + "," + formatNumber(l.y_m, 3) + "," + formatNumber(l.angle_rad, 3) + "," +
             std::to_string(static_cast<int>(l.state));
    }
    out += ']';
  }
  out += "]}";
  return out;
}

std::string infoLine(const Trace& trace) {
  const TraceHeader& h = trace.header;
  std::string info = (h.scenario.empty() ? std::string("run") : "scenario " + h.scenario) + ", seed " +
                     std::to_string(h.seed) + ", control period " + formatNumber(h.control_period_s, 4) + " s";
  if (h.t_explore_s > 0 || h.t_sim_s > 0)
    info += ", exploration " + formatNumber(h.t_explore_s, 1) + " s + controller " + formatNumber(h.t_sim_s, 1) + " s";
  if (trace.summary)
    info += "; fitness " + formatNumber(trace.summary->fitness, 3) + " (normalised " +
            formatNumber(trace.summary->normalised, 3) + "), lifted " + std::to_string(trace.summary->lifted) +
            ", delivered " + std::to_string(trace.summary->delivered);
  return info;
}

}  // namespace

std::string replayHtml(const Trace& trace, const std::string& title) {
  return expand(replayTemplate(), {{"{{TITLE}}", xmlEscape("swarmbt replay: " + title)},
                                    {"{{INFO}}", xmlEscape(infoLine(trace))},
                                    {"{{LAST_STEP}}", std::to_string(trace.steps.size() - 1)},
                                    {"{{SCENE}}", sceneSvg(trace, 0, false)},
                                    {"{{DATA}}", traceData(trace)}});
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
