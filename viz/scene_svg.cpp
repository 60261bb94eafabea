#include "viz/scene_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "viz/svg_text.h"

namespace swarmbt::viz {

namespace {

constexpr double kMarginPx = 20.0;
constexpr double kTopBandPx = 30.0;  ///< title and time above the arena
constexpr double kLegendWidthPx = 250.0;
constexpr double kNestMarkerWidthM = 0.1;  ///< SPEC §7, marker width w
constexpr double kLiftingPointRadiusPx = 3.0;  ///< enlarged from 0.01 m so that it can be seen

std::string px(double v) { return formatNumber(v, 2); }

/// Rotation in SVG degrees (clockwise on screen) of a global angle in radians: the same
/// formula as the page's script, on the angle rounded to 3 decimals.
std::string svgDegrees(double angle_rad) { return px(-roundTo(angle_rad, 3) * 180.0 / std::numbers::pi); }

void robotAttributes(const RobotSample& r, std::string& circle, std::string& label_fill) {
  const std::string_view stroke = groupColour(r.group);
  const std::string_view fill = r.failed ? kFailedFill : r.platform ? stroke : "#ffffff";
  circle = "fill=\"" + std::string(fill) + "\" stroke=\"" + std::string(stroke) + "\"";
  label_fill = (r.failed || r.platform) ? "#ffffff" : "#000000";
}

void drawRobot(std::string& out, const SceneLayout& L, double radius_px, std::size_t index, const RobotSample& r) {
  std::string circle, label_fill;
  robotAttributes(r, circle, label_fill);
  out += "<g id=\"robot-" + std::to_string(index) + "\" class=\"robot\" transform=\"translate(" + px(L.xPx(r.x_m)) +
         " " + px(L.yPx(r.y_m)) + ")\">";
  out += "<circle r=\"" + px(radius_px) + "\" stroke-width=\"2\" " + circle + "/>";
  // The heading from half the radius to the rim, leaving the centre to the group id.
  out += "<line x1=\"" + px(radius_px / 2) + "\" y1=\"0\" x2=\"" + px(radius_px) + "\" y2=\"0\" stroke=\"#000000\" stroke-width=\"1.5\" transform=\"rotate(" +
         svgDegrees(r.heading_rad) + ")\"/>";
  out += "<text y=\"4\" text-anchor=\"middle\" font-size=\"11\" font-weight=\"bold\" fill=\"" + label_fill + "\">" +
         (r.group ? std::to_string(r.group) : std::string()) + "</text>";
  out += "</g>\n";
}

void drawLoad(std::string& out, const SceneLayout& L, const TraceLoad& load, const LoadSample& s) {
  const std::string colour(groupColour(load.id));
  const int state = static_cast<int>(s.state);
  out += "<g id=\"load-" + std::to_string(load.id) + "\" class=\"load\" transform=\"translate(" + px(L.xPx(s.x_m)) +
         " " + px(L.yPx(s.y_m)) + ")\" opacity=\"" + (s.state == LoadState::Delivered ? "0.5" : "1") + "\">";
  out += "<g transform=\"rotate(" + svgDegrees(s.angle_rad) + ")\">";
  out += "<polygon points=\"";
  auto vertex = [&](bt::Vec2 v) { out += px(L.scale_px_per_m * v.x) + "," + px(-L.scale_px_per_m * v.y); };
  for (std::size_t i = 0; i < load.outline.size(); ++i) {
    if (i) out += ' ';
    vertex(load.outline[i]);
  }
  // A frame: one polygon that goes round the outline, across to the hole and round it the other
  // way, filled even-odd, so that the page's script styles it like any other load.
  if (!load.hole.empty()) {
    out += ' ';
    vertex(load.outline[0]);
    for (std::size_t i = load.hole.size(); i-- > 0;) {
      out += ' ';
      vertex(load.hole[(i + 1) % load.hole.size()]);
    }
    out += ' ';
    vertex(load.hole[0]);
  }
  out += "\"" + std::string(load.hole.empty() ? "" : " fill-rule=\"evenodd\"") + " fill=\"" + colour + "\" fill-opacity=\"" + formatNumber(kLoadFillOpacity[state], 2) + "\" stroke=\"" +
         colour + "\" stroke-width=\"2\" stroke-dasharray=\"" + (s.state == LoadState::Delivered ? "5 3" : "none") + "\"/>";
  for (const bt::Vec2& p : load.lifting_points)
    out += "<circle cx=\"" + px(L.scale_px_per_m * p.x) + "\" cy=\"" + px(-L.scale_px_per_m * p.y) + "\" r=\"" +
           px(kLiftingPointRadiusPx) + "\" fill=\"#ffffff\" stroke=\"" + colour + "\" stroke-width=\"1.5\"/>";
  out += "</g>";
  out += "<text y=\"4\" text-anchor=\"middle\" font-size=\"11\" fill=\"#000000\">" + std::to_string(load.id) + "</text>";
  out += "</g>\n";
}

void drawLegend(std::string& out, const Trace& trace, const SceneLayout& L) {
  const double x = L.legend_left_px;
  double y = L.arena_top_px + 8;
  const double radius_px = std::min(12.0, L.scale_px_per_m * trace.header.robot_radius_m);
  auto text = [&](double ty, const std::string& s, const char* extra = "") {
    out += "<text x=\"" + px(x + 34) + "\" y=\"" + px(ty + 4) + "\" font-size=\"12\"" + extra + ">" + xmlEscape(s) +
           "</text>\n";
  };
  out += "<g id=\"legend\" font-family=\"sans-serif\">\n";
  out += "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\" font-size=\"13\" font-weight=\"bold\">Legend</text>\n";
  y += 24;
  const std::string c1(groupColour(1));
  // Robots.
  const std::string cx = px(x + 14);
  out += "<circle cx=\"" + cx + "\" cy=\"" + px(y) + "\" r=\"" + px(radius_px) + "\" fill=\"#ffffff\" stroke=\"" +
         std::string(kUngroupedColour) + "\" stroke-width=\"2\"/><line x1=\"" + px(x + 14 + radius_px / 2) + "\" y1=\"" + px(y) + "\" x2=\"" +
         px(x + 14 + radius_px) + "\" y2=\"" + px(y) + "\" stroke=\"#000000\" stroke-width=\"1.5\"/>\n";
  text(y, "robot, platform down, no group");
  y += 28;
  out += "<circle cx=\"" + cx + "\" cy=\"" + px(y) + "\" r=\"" + px(radius_px) + "\" fill=\"#ffffff\" stroke=\"" + c1 +
         "\" stroke-width=\"2\"/><text x=\"" + cx + "\" y=\"" + px(y + 4) +
         "\" text-anchor=\"middle\" font-size=\"11\" font-weight=\"bold\">1</text>\n";
  text(y, "robot in group 1, platform down");
  y += 28;
  out += "<circle cx=\"" + cx + "\" cy=\"" + px(y) + "\" r=\"" + px(radius_px) + "\" fill=\"" + c1 + "\" stroke=\"" + c1 +
         "\" stroke-width=\"2\"/><text x=\"" + cx + "\" y=\"" + px(y + 4) +
         "\" text-anchor=\"middle\" font-size=\"11\" font-weight=\"bold\" fill=\"#ffffff\">1</text>\n";
  text(y, "robot in group 1, platform up");
  if (trace.listsFailures()) {
    y += 28;
    out += "<circle cx=\"" + cx + "\" cy=\"" + px(y) + "\" r=\"" + px(radius_px) + "\" fill=\"" + std::string(kFailedFill) +
           "\" stroke=\"" + std::string(kUngroupedColour) + "\" stroke-width=\"2\"/>\n";
    text(y, "robot, failed");
  }
  y += 20;
  text(y, "line: heading; number: group id", " fill=\"#444444\"");
  y += 16;
  text(y, "colour: group = load id", " fill=\"#444444\"");
  y += 28;
  // Loads.
  const char* states[] = {"load, resting", "load, carried", "load, delivered"};
  for (int s = 0; s < 3; ++s) {
    out += "<rect x=\"" + px(x + 2) + "\" y=\"" + px(y - 7) + "\" width=\"24\" height=\"14\" fill=\"" + c1 +
           "\" fill-opacity=\"" + formatNumber(kLoadFillOpacity[s], 2) + "\" stroke=\"" + c1 + "\" stroke-width=\"2\"" +
           (s == 2 ? " stroke-dasharray=\"5 3\" opacity=\"0.5\"" : "") + "/>\n";
    text(y, states[s]);
    y += 24;
  }
  out += "<circle cx=\"" + cx + "\" cy=\"" + px(y) + "\" r=\"" + px(kLiftingPointRadiusPx) + "\" fill=\"#ffffff\" stroke=\"" +
         c1 + "\" stroke-width=\"1.5\"/>\n";
  text(y, "lifting point (enlarged)");
  y += 28;
  // Nest.
  out += "<rect x=\"" + px(x + 9) + "\" y=\"" + px(y - 5) + "\" width=\"10\" height=\"10\" fill=\"#1b5e20\"/>\n";
  text(y, "nest marker");
  y += 24;
  out += "<rect x=\"" + px(x + 2) + "\" y=\"" + px(y - 7) + "\" width=\"24\" height=\"14\" fill=\"#4caf50\" opacity=\"0.22\"/>\n";
  text(y, "nest region (r_nest = " + formatNumber(trace.header.r_nest_m, 3) + " m)");
  y += 30;
  // Scale bar: one metre.
  out += "<line x1=\"" + px(x + 2) + "\" y1=\"" + px(y) + "\" x2=\"" + px(x + 2 + L.scale_px_per_m) + "\" y2=\"" + px(y) +
         "\" stroke=\"#000000\" stroke-width=\"3\"/>\n";
  out += "<text x=\"" + px(x + 2 + L.scale_px_per_m + 8) + "\" y=\"" + px(y + 4) + "\" font-size=\"12\">1 m</text>\n";
  y += 30;
  if (trace.summary) {
    const TraceSummary& s = *trace.summary;
    out += "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\" font-size=\"12\">fitness " + formatNumber(s.fitness, 3) +
           " (normalised " + formatNumber(s.normalised, 3) + ")</text>\n";
    y += 16;
    out += "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\" font-size=\"12\">loads lifted " + std::to_string(s.lifted) +
           ", delivered " + std::to_string(s.delivered) +
           (s.deliveries >= 0 ? ", deliveries " + std::to_string(s.deliveries) : std::string()) + "</text>\n";
  }
  out += "</g>\n";
}

}  // namespace

double SceneLayout::xPx(double x_m) const { return origin_x_px + scale_px_per_m * roundTo(x_m, 3); }
double SceneLayout::yPx(double y_m) const { return origin_y_px - scale_px_per_m * roundTo(y_m, 3); }

SceneLayout sceneLayout(const TraceHeader& h) {
  SceneLayout L;
  const double w = h.xmax_m - h.xmin_m, hgt = h.ymax_m - h.ymin_m;
  L.scale_px_per_m = std::min(100.0, 600.0 / std::max(w, hgt));
  L.arena_left_px = kMarginPx;
  L.arena_top_px = kTopBandPx + kMarginPx;
  L.arena_width_px = L.scale_px_per_m * w;
  L.arena_height_px = L.scale_px_per_m * hgt;
  L.origin_x_px = L.arena_left_px - L.scale_px_per_m * h.xmin_m;
  L.origin_y_px = L.arena_top_px + L.scale_px_per_m * h.ymax_m;
  L.legend_left_px = L.arena_left_px + L.arena_width_px + kMarginPx + 10;
  L.width_px = std::ceil(L.legend_left_px + kLegendWidthPx);
  L.height_px = std::ceil(std::max(L.arena_top_px + L.arena_height_px + kMarginPx, L.arena_top_px + 420.0));
  return L;
}

std::string_view groupColour(int id) {
  if (id <= 0) return kUngroupedColour;
  return kGroupPalette[static_cast<std::size_t>(id - 1) % kGroupPalette.size()];
}

std::string timeLabel(const TraceStep& step, bool continuous) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "t = %.1f s (%s)", roundTo(step.t_s, 1), step.control ? "control" : "explore");
  std::string label = buffer;
  if (continuous) {
    const int n = deliveriesAt(step);
    label += ", " + std::to_string(n) + (n == 1 ? " delivery" : " deliveries");
  }
  return label;
}

int deliveriesAt(const TraceStep& step) {
  int n = 0;
  for (const LoadSample& l : step.loads) n += l.deliveries;
  return n;
}

std::string statusLine(const Trace& trace) {
  auto count = [](std::size_t n, const char* noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); };
  char duration[32];
  std::snprintf(duration, sizeof duration, "%.1f s", roundTo(trace.duration_s(), 1));
  return count(static_cast<std::size_t>(trace.header.robots), "robot") + ", " +
         count(trace.header.loads.size(), "load") + ", " + duration;
}

std::string sceneSvg(const Trace& trace, std::size_t step_index, bool standalone) {
  const TraceHeader& h = trace.header;
  const SceneLayout L = sceneLayout(h);
  const TraceStep& step = trace.steps.at(std::min(step_index, trace.steps.size() - 1));
  std::string out;
  out.reserve(16384);
  if (standalone) out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg id=\"scene\"";
  if (standalone) out += " xmlns=\"http://www.w3.org/2000/svg\"";
  out += " width=\"" + px(L.width_px) + "\" height=\"" + px(L.height_px) + "\" viewBox=\"0 0 " + px(L.width_px) + " " +
         px(L.height_px) + "\" font-family=\"sans-serif\" data-scale=\"" + px(L.scale_px_per_m) + "\" data-ox=\"" +
         px(L.origin_x_px) + "\" data-oy=\"" + px(L.origin_y_px) + "\" data-step=\"" + std::to_string(step_index) +
         "\" data-time=\"" + formatNumber(step.t_s, 4) + "\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  std::string title = h.scenario.empty() ? "swarmbt run" : h.scenario;
  title += ", seed " + std::to_string(h.seed);
  out += "<text x=\"" + px(L.arena_left_px) + "\" y=\"22\" font-size=\"14\" font-weight=\"bold\">" + xmlEscape(title) +
         "</text>\n";
  out += "<text id=\"time\" x=\"" + px(L.arena_left_px + L.arena_width_px) +
         "\" y=\"22\" font-size=\"14\" text-anchor=\"end\">" + timeLabel(step, h.continuous) + "</text>\n";

  // The nest region: circles of r_nest around the markers, drawn as one translucent shape
  // (group opacity, so overlaps do not darken) and clipped to the arena.
  const std::string ax = px(L.arena_left_px), ay = px(L.arena_top_px), aw = px(L.arena_width_px),
                    ah = px(L.arena_height_px);
  out += "<clipPath id=\"arena-clip\"><rect x=\"" + ax + "\" y=\"" + ay + "\" width=\"" + aw + "\" height=\"" + ah +
         "\"/></clipPath>\n";
  out += "<rect x=\"" + ax + "\" y=\"" + ay + "\" width=\"" + aw + "\" height=\"" + ah + "\" fill=\"#fafafa\"/>\n";
  out += "<g id=\"nest\" clip-path=\"url(#arena-clip)\" opacity=\"0.22\" fill=\"#4caf50\">";
  for (const bt::Vec2& m : h.nest_markers)
    out += "<circle cx=\"" + px(L.xPx(m.x)) + "\" cy=\"" + px(L.yPx(m.y)) + "\" r=\"" + px(L.scale_px_per_m * h.r_nest_m) +
           "\"/>";
  out += "</g>\n";
  // Grid lines every metre, faint.
  out += "<g stroke=\"#e0e0e0\" stroke-width=\"1\">";
  for (double gx = std::ceil(h.xmin_m); gx <= h.xmax_m; gx += 1.0)
    out += "<line x1=\"" + px(L.xPx(gx)) + "\" y1=\"" + ay + "\" x2=\"" + px(L.xPx(gx)) + "\" y2=\"" +
           px(L.arena_top_px + L.arena_height_px) + "\"/>";
  for (double gy = std::ceil(h.ymin_m); gy <= h.ymax_m; gy += 1.0)
    out += "<line x1=\"" + ax + "\" y1=\"" + px(L.yPx(gy)) + "\" x2=\"" + px(L.arena_left_px + L.arena_width_px) +
           "\" y2=\"" + px(L.yPx(gy)) + "\"/>";
  out += "</g>\n";
  out += "<rect id=\"walls\" x=\"" + ax + "\" y=\"" + ay + "\" width=\"" + aw + "\" height=\"" + ah +
         "\" fill=\"none\" stroke=\"#333333\" stroke-width=\"3\"/>\n";
  const double marker_px = L.scale_px_per_m * kNestMarkerWidthM;
  out += "<g id=\"nest-markers\" fill=\"#1b5e20\">";
  for (const bt::Vec2& m : h.nest_markers)
    out += "<rect x=\"" + px(L.xPx(m.x) - marker_px / 2) + "\" y=\"" + px(L.yPx(m.y) - marker_px / 2) + "\" width=\"" +
           px(marker_px) + "\" height=\"" + px(marker_px) + "\"/>";
  out += "</g>\n";

  out += "<g id=\"loads\" font-family=\"sans-serif\">\n";
  // (readTrace() guarantees one sample per robot and load; a Trace built in memory may not.)
  for (std::size_t i = 0; i < std::min(h.loads.size(), step.loads.size()); ++i) drawLoad(out, L, h.loads[i], step.loads[i]);
  out += "</g>\n<g id=\"robots\" font-family=\"sans-serif\">\n";
  const double radius_px = L.scale_px_per_m * h.robot_radius_m;
  for (std::size_t i = 0; i < step.robots.size(); ++i) drawRobot(out, L, radius_px, i, step.robots[i]);
  out += "</g>\n";
  drawLegend(out, trace, L);
  out += "</svg>\n";
  return out;
}

}  // namespace swarmbt::viz
