#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bt/diagnostic.h"
#include "bt/vec2.h"

namespace swarmbt::viz {

/// One load as the trace header describes it (docs/trace-format.md).
struct TraceLoad {
  int id = 0;
  int porters = 0;
  std::vector<bt::Vec2> outline;         ///< polygon in the load's frame, metres
  std::vector<bt::Vec2> hole;            ///< inner polygon of a frame load (5..8 porters), else empty
  std::vector<bt::Vec2> lifting_points;  ///< in the load's frame, metres
};

/// Largest distance of an arena side from the origin in a trace: a scenario's arena is
/// centred and at most 100 m a side.
inline constexpr double kTraceArenaReach_m = 50.0;

/// The header line of a trace.
struct TraceHeader {
  int version = 1;
  std::string scenario;
  std::uint64_t seed = 0;
  double xmin_m = 0, xmax_m = 0, ymin_m = 0, ymax_m = 0;  ///< the arena's walls
  std::vector<bt::Vec2> nest_markers;                      ///< metres, global frame
  double r_nest_m = 1.0;
  double robot_radius_m = 0.125;
  int robots = 0;
  std::vector<TraceLoad> loads;  ///< in id order
  double control_period_s = 0.1;
  double t_explore_s = 0;
  double t_sim_s = 0;
  bool continuous = false;  ///< the continuous task: loads count their deliveries
};

/// One robot in one step line.
struct RobotSample {
  double x_m = 0, y_m = 0;
  double theta_rad = 0;    ///< compass orientation θ
  double heading_rad = 0;  ///< heading ϕ, global frame
  int platform = 0;        ///< 0 down, 1 up
  int group = 0;           ///< group id g
  int load_seen = 0;       ///< l; 0 when the step line gives none
  double pvote = 0, vvote_r = 0, vvote_a_rad = 0;
  bool failed = false;     ///< listed in the step's `failed` (a scenario with <Failures>)
};

enum class LoadState { Resting = 0, Carried = 1, Delivered = 2 };

/// One load in one step line.
struct LoadSample {
  double x_m = 0, y_m = 0;
  double angle_rad = 0;
  LoadState state = LoadState::Resting;
  int deliveries = 0;  ///< deliveries so far (the continuous task; else 0)
};

/// One control step.
struct TraceStep {
  double t_s = 0;        ///< seconds since the start of the run
  bool control = false;  ///< phase "control" (true) or "explore" (false)
  std::vector<RobotSample> robots;
  std::vector<LoadSample> loads;
  bool lists_failed = false;  ///< the step line has a `failed` list (a scenario with <Failures>)
};

/// The summary line.
struct TraceSummary {
  double fitness = 0;
  double normalised = 0;
  int lifted = 0;
  int delivered = 0;
  int deliveries = -1;  ///< all deliveries (the continuous task), or −1 when the line has none
};

/// A whole run as read from a `swarmbt simulate --trace` file.
struct Trace {
  TraceHeader header;
  std::vector<TraceStep> steps;         ///< at least one, strictly increasing in time
  std::optional<TraceSummary> summary;  ///< absent if the file has no summary line

  /// Time of the last step, seconds (0 for no steps).
  double duration_s() const { return steps.empty() ? 0.0 : steps.back().t_s; }
  /// Whether the step lines list failed robots (the run's scenario has <Failures>).
  bool listsFailures() const {
    for (const TraceStep& step : steps)
      if (step.lists_failed) return true;
    return false;
  }
};

/// Parses the text of a trace. `file` names it in diagnostics. Every problem gives a
/// diagnostic with the line number (at most 20 are collected); then nullopt is returned.
std::optional<Trace> parseTrace(std::string_view text, const std::string& file, bt::Diagnostics& diagnostics);

/// Reads and parses a trace file; an unreadable file gives one diagnostic.
std::optional<Trace> readTrace(const std::string& path, bt::Diagnostics& diagnostics);

/// Index of the step shown at time `t_s`: the last step with t <= t_s (within 1e-9 s), or the
/// first step when t_s is before it. The replay page and the snapshot both use this rule.
std::size_t stepAt(const Trace& trace, double t_s);

}  // namespace swarmbt::viz
