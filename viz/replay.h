#pragma once
#include <string>
#include <string_view>

#include "viz/trace.h"

namespace swarmbt::viz {

/// The replay page of a run: one self-contained HTML file (inline SVG, CSS and script, no
/// network access) that animates the trace to scale, with play/pause, a time slider and speeds
/// 1x to 32x. The page draws frame 0 exactly as sceneSvg() does and then moves the same
/// elements; the trace is embedded with positions and angles rounded to 3 decimals.
/// `title` names the run in the page's title (e.g. the trace's file name). The trace must have
/// at least one step (readTrace() guarantees it).
std::string replayHtml(const Trace& trace, const std::string& title);

/// Writes replayHtml() to `path` atomically, titled with the file's name. Returns false and
/// sets `error` on failure (a trace without steps included).
bool writeReplay(const Trace& trace, const std::string& path, std::string* error);

/// The page's template (viz/replay_template.html, compiled in).
std::string_view replayTemplate();

}  // namespace swarmbt::viz
