#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bt/blackboard.h"
#include "bt/node_state.h"
#include "bt/tree_outline.h"
#include "sim/evaluation.h"
#include "sim/trace.h"

namespace swarmbt::sim {

/// The formats of a tree log (docs/tree-logs.md): swarmbt's JSON Lines, Groot 1's .fbl,
/// Groot 2's .btlog.
enum class TreeLogFormat { Json, Groot1, Groot2 };
std::optional<TreeLogFormat> treeLogFormatFromString(std::string_view text);  // "json", "groot1", "groot2"

/// One robot's control step, as a tree log's writer gets it.
struct TreeLogStep {
  double t_s = 0;             ///< the step's time, as the trace's step line has it
  std::uint64_t time_us = 0;  ///< the same in microseconds (exact: steps x 100,000)
  std::size_t robot = 0;
  const bt::Blackboard* blackboard = nullptr;  ///< after the tick: the inputs it read and the votes
  std::span<const bt::Transition> transitions;  ///< never empty
};

/// Makes a tree log's bytes, held in memory (sim/tree_log_json.h, sim/tree_log_groot.h).
class TreeLogWriter {
 public:
  virtual ~TreeLogWriter() = default;
  /// Before the first step: `robots` are the logged robots, ascending.
  virtual void begin(const World& world, std::uint64_t seed, std::span<const std::size_t> robots) = 0;
  virtual void step(const TreeLogStep& step) = 0;
  const std::string& bytes() const { return bytes_; }

 protected:
  std::string bytes_;
};

/// Records the node transitions of some robots' trees during one run, as a trace sink of
/// sim::evaluate: instrument() makes the factory that gives those robots a probed tree
/// (bt/status_probe.h), and after each control step the recorder hands their transitions to
/// the writer (the logged robots) and to `print` (the printed robot). The other robots' trees,
/// and every number of the run, are as without it. The exploration phase runs another tree and
/// is not recorded. Every call is passed on to `next` (the run's trace), when there is one.
class TreeLogRecorder final : public TraceSink {
 public:
  struct Options {
    std::vector<std::size_t> logged;     ///< robots the writer gets (ascending, no repeats)
    std::optional<std::size_t> printed;  ///< a robot whose transitions go to `print`, one line each
    std::function<void(const std::string&)> print;  ///< "t=12.3 robot 4  Porter: RUNNING -> SUCCESS"
    std::size_t max_bytes = std::numeric_limits<std::size_t>::max();  ///< past this size the writer stops and overCap() holds
  };
  /// `outline` must outlive the recorder; `writer` may be null when nothing is logged.
  TreeLogRecorder(const bt::TreeOutline& outline, std::unique_ptr<TreeLogWriter> writer, Options options,
                  TraceSink* next = nullptr);
  ~TreeLogRecorder() override;

  /// `factory`, with the trees of the watched robots probed. Not thread-safe: for one run.
  ControllerFactory instrument(ControllerFactory factory);

  void begin(const World& world, std::uint64_t seed) override;
  void step(const World& world) override;
  void end(const Evaluation& result) override;

  /// Whether the log grew past max_bytes (it was stopped there).
  bool overCap() const { return overCap_; }
  /// The log: empty without a writer.
  const std::string& bytes() const;

 private:
  struct Watched;
  Watched* watched(std::size_t robot);
  bool logged(std::size_t robot) const;

  const bt::TreeOutline& outline_;
  std::unique_ptr<TreeLogWriter> writer_;
  Options options_;
  TraceSink* next_;
  std::vector<std::unique_ptr<Watched>> watched_;  // ascending robot
  bool overCap_ = false;
};

/// The robots of a --tree-log argument: "all" (0..robots-1), or indices separated by commas
/// ("0,4,7"; sorted, repeats dropped). nullopt, with `error` saying why, for anything else or
/// an index that is not a robot of the run.
std::optional<std::vector<std::size_t>> parseRobotList(std::string_view text, std::size_t robots, std::string* error);

/// "t=12.3 robot 4  Porter: RUNNING -> SUCCESS": one transition as the terminal view prints it.
std::string transitionLine(double t_s, std::size_t robot, const bt::TreeOutline& outline, const bt::Transition& t);

}  // namespace swarmbt::sim
