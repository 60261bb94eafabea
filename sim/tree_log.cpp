#include "sim/tree_log.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "bt/status_probe.h"
#include "bt/status_tracker.h"
#include "sim/constants.h"
#include "sim/world.h"

namespace swarmbt::sim {

std::optional<TreeLogFormat> treeLogFormatFromString(std::string_view text) {
  if (text == "json") return TreeLogFormat::Json;
  if (text == "groot1") return TreeLogFormat::Groot1;
  if (text == "groot2") return TreeLogFormat::Groot2;
  return std::nullopt;
}

/// A robot whose tree is probed: the probe is made when the factory builds its tree.
struct TreeLogRecorder::Watched {
  Watched(std::size_t r, const bt::TreeOutline& outline) : robot(r), tracker(outline) {}
  std::size_t robot;
  std::unique_ptr<bt::StatusProbe> probe;
  bt::StatusTracker tracker;
};

TreeLogRecorder::TreeLogRecorder(const bt::TreeOutline& outline, std::unique_ptr<TreeLogWriter> writer,
                                 Options options, TraceSink* next)
    : outline_(outline), writer_(std::move(writer)), options_(std::move(options)), next_(next) {
  std::vector<std::size_t> robots = options_.logged;
  if (options_.printed) robots.push_back(*options_.printed);
  std::sort(robots.begin(), robots.end());
  robots.erase(std::unique(robots.begin(), robots.end()), robots.end());
  for (std::size_t r : robots) watched_.push_back(std::make_unique<Watched>(r, outline_));
}

TreeLogRecorder::~TreeLogRecorder() = default;

TreeLogRecorder::Watched* TreeLogRecorder::watched(std::size_t robot) {
  const auto it = std::lower_bound(watched_.begin(), watched_.end(), robot,
                                   [](const std::unique_ptr<Watched>& w, std::size_t r) { return w->robot < r; });
  return it != watched_.end() && (*it)->robot == robot ? it->get() : nullptr;
}

bool TreeLogRecorder::logged(std::size_t robot) const {
  return writer_ && std::binary_search(options_.logged.begin(), options_.logged.end(), robot);
}

ControllerFactory TreeLogRecorder::instrument(ControllerFactory factory) {
  return [this, factory = std::move(factory)](std::size_t robot, std::uint64_t seed) {
    std::unique_ptr<bt::Tree> tree = factory(robot, seed);
    if (Watched* w = watched(robot); w && tree) w->probe = std::make_unique<bt::StatusProbe>(*tree);
    return tree;
  };
}

void TreeLogRecorder::begin(const World& world, std::uint64_t seed) {
  if (next_) next_->begin(world, seed);
  if (writer_) writer_->begin(world, seed, options_.logged);
}

void TreeLogRecorder::step(const World& world) {
  if (next_) next_->step(world);
  if (!world.scoring()) return;  // the exploration phase runs the exploration tree
  const double t = world.time_s();
  // Microseconds from the step count, exactly (a control step is 0.1 s).
  const auto time_us = static_cast<std::uint64_t>(world.steps()) * static_cast<std::uint64_t>(1e6 / kControlRate_hz);
  for (const auto& w : watched_) {
    if (!w->probe) continue;
    const auto transitions = w->tracker.update(w->probe->states());
    w->probe->clear();
    if (transitions.empty()) continue;
    if (logged(w->robot) && !overCap_) {
      writer_->step({t, time_us, w->robot, &w->probe->tree().blackboard(), transitions});
      overCap_ = writer_->bytes().size() > options_.max_bytes;
    }
    if (options_.printed == w->robot && options_.print)
      for (const bt::Transition& tr : transitions) options_.print(transitionLine(t, w->robot, outline_, tr));
  }
}

void TreeLogRecorder::end(const Evaluation& result) {
  if (next_) next_->end(result);
  for (const auto& w : watched_) w->probe.reset();  // the run's trees go with the run
}

const std::string& TreeLogRecorder::bytes() const {
  static const std::string none;
  return writer_ ? writer_->bytes() : none;
}

std::optional<std::vector<std::size_t>> parseRobotList(std::string_view text, std::size_t robots, std::string* error) {
  auto fail = [&](const std::string& why) -> std::optional<std::vector<std::size_t>> {
    if (error) *error = why;
    return std::nullopt;
  };
  std::vector<std::size_t> out;
  if (text == "all") {
    for (std::size_t i = 0; i < robots; ++i) out.push_back(i);
    return out;
  }
  const std::string range = robots == 0 ? "none" : "0.." + std::to_string(robots - 1);
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view item = text.substr(start, comma - start);
    std::size_t index = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), index);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size())
      return fail("expected robot indices separated by commas (e.g. 0,4) or all");
    if (index >= robots)
      return fail("robot " + std::string(item) + " is not a robot of the run: it has " + std::to_string(robots) +
                  " robots (" + range + ")");
    out.push_back(index);
    if (comma == text.size()) break;
    start = comma + 1;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string transitionLine(double t_s, std::size_t robot, const bt::TreeOutline& outline, const bt::Transition& t) {
  char time[32];
  std::snprintf(time, sizeof time, "%.1f", t_s);
  return "t=" + std::string(time) + " robot " + std::to_string(robot) + "  " + bt::describe(outline, t);
}

}  // namespace swarmbt::sim
