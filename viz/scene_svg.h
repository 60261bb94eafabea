#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "viz/trace.h"

namespace swarmbt::viz {

/// Where the arena is drawn, in SVG pixels: a point (x, y) in metres lands at
/// (origin_x_px + scale_px_per_m·x, origin_y_px − scale_px_per_m·y), +Y up as in SPEC §1.
/// Positions are first rounded to 3 decimals (mm), as the replay page stores them.
struct SceneLayout {
  double scale_px_per_m = 100.0;
  double origin_x_px = 0.0;
  double origin_y_px = 0.0;
  double arena_left_px = 0.0, arena_top_px = 0.0, arena_width_px = 0.0, arena_height_px = 0.0;
  double legend_left_px = 0.0;  ///< the legend panel's left edge
  double width_px = 0.0, height_px = 0.0;

  double xPx(double x_m) const;
  double yPx(double y_m) const;
};

/// 100 px per metre, or less so that the arena's longer side fits in 600 px.
SceneLayout sceneLayout(const TraceHeader& header);

/// Colours for group ids / load ids 1, 2, ...: id k gets kGroupPalette[(k − 1) mod 9].
inline constexpr std::array<std::string_view, 9> kGroupPalette = {
    "#1f77b4", "#ff7f0e", "#9467bd", "#d62728", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#2ca02c"};
/// Outline of a robot in no group (g = 0).
inline constexpr std::string_view kUngroupedColour = "#555555";
/// Fill of a failed robot (a scenario with <Failures>, docs/noise.md), whatever its platform.
inline constexpr std::string_view kFailedFill = "#9e9e9e";
/// Fill opacity of a load's body by state: resting, carried, delivered.
inline constexpr std::array<double, 3> kLoadFillOpacity = {0.25, 0.6, 0.0};

/// The colour of group or load id `id` (kUngroupedColour for 0).
std::string_view groupColour(int id);

/// One frame of the run as SVG: arena walls, nest region and markers, every load (outline,
/// lifting points, id, state) and robot (heading, platform state, group id, failed), the time
/// (in the continuous task with the deliveries so far) and a legend (with the failed robot's
/// look only when the trace lists failures). `standalone` gives a complete .svg file (XML declaration, xmlns); otherwise an
/// <svg> element for inline use in HTML. Elements the replay page animates carry ids:
/// robot-I (I from 0), load-ID, and the time text "time".
std::string sceneSvg(const Trace& trace, std::size_t step_index, bool standalone);

/// "t = 50.0 s (control)": the time line of a frame; in the continuous task (`continuous`)
/// with the deliveries of all loads so far: "t = 50.0 s (control), 2 deliveries".
std::string timeLabel(const TraceStep& step, bool continuous = false);
/// The deliveries of all loads so far at a step (the continuous task).
int deliveriesAt(const TraceStep& step);

/// "16 robots, 3 loads, 130.0 s": the status line of the replay page.
std::string statusLine(const Trace& trace);

}  // namespace swarmbt::viz
