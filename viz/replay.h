#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "viz/trace.h"

namespace swarmbt::viz {

/// The replay page of a run: one self-contained HTML file (inline SVG, CSS and script, no
/// network access) that animates the trace to scale, with play/pause, a time slider and speeds
/// 1x to 32x. The page draws frame 0 exactly as sceneSvg() does and then moves the same
/// elements; the trace is embedded with positions and angles rounded to 3 decimals, at the
/// steps replaySteps() keeps.
/// `title` names the run in the page's title (e.g. the trace's file name). The trace must have
/// at least one step (readTrace() guarantees it).
std::string replayHtml(const Trace& trace, const std::string& title);

/// A replay page holds at most this many robot samples (robots x steps kept), about 10 MB of
/// trace data: a longer run (e.g. 1,024 robots for 130 s) keeps every k-th step.
inline constexpr std::size_t kReplayMaxRobotSteps = 400000;

/// The steps of `trace` that its replay page shows: every step while robots x steps is at most
/// kReplayMaxRobotSteps, else steps 0, k, 2k, ... and the last, with k the smallest stride
/// that keeps robots x steps kept within the limit.
std::vector<std::size_t> replaySteps(const Trace& trace);

/// Writes replayHtml() to `path` atomically, titled with the file's name. Returns false and
/// sets `error` on failure (a trace without steps included).
bool writeReplay(const Trace& trace, const std::string& path, std::string* error);

/// The page's template (viz/replay_template.html, compiled in).
std::string_view replayTemplate();

}  // namespace swarmbt::viz
