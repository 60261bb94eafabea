#pragma once
// Progress of one long run on stderr, through simulated time ("simulate: 30/130 s simulated"),
// as a trace sink: it sees every control step and changes nothing in the run. It passes every
// call on to another sink (the run's trace) when there is one.
#include <cstdint>
#include <string>

#include "sim/trace.h"

namespace swarmbt::app {

/// Runs of at least this many robot-steps (robots x control steps) show their progress: a
/// 1,024-robot thesis run (1.3 million) does, the thesis' 16 robots (21,000) do not.
inline constexpr double kLongRunRobotSteps = 200000;

class RunProgress final : public sim::TraceSink {
 public:
  /// `total_s`: the run's simulated time; `next`: a sink every call is passed on to, or null.
  RunProgress(std::string command, double total_s, sim::TraceSink* next);
  void begin(const sim::World& world, std::uint64_t seed) override;
  void step(const sim::World& world) override;
  void end(const sim::Evaluation& result) override;

 private:
  void show(double t_s, bool last);
  std::string command_;
  double total_s_;
  sim::TraceSink* next_;
  bool tty_;
  double shown_s_ = 0;  // the last 10 s mark shown
  double last_s_ = 0;   // the time of the last step
};

}  // namespace swarmbt::app
