#pragma once
// A test double for behaviour-tree children: returns a programmed sequence of statuses and
// records every tick and every effective halt (onHalt) in a shared, ordered event log.
#include <deque>
#include <initializer_list>
#include <string>
#include <vector>

#include "bt/node.h"
#include "bt/status.h"

namespace swarmbt::test_support {

/// The ordered record of what the scripted nodes saw: "A" for a tick of A, "~A" for a halt.
struct EventLog {
  std::vector<std::string> events;
  void clear() { events.clear(); }
};

class ScriptedNode final : public bt::Node {
 public:
  /// Returns the statuses of `script` one per tick, then `rest` for ever.
  ScriptedNode(std::string name, EventLog& log, std::initializer_list<bt::Status> script = {},
               bt::Status rest = bt::Status::Success)
      : name_(std::move(name)), log_(&log), script_(script), rest_(rest) {}

  /// Appends statuses to the script.
  void then(std::initializer_list<bt::Status> more) { script_.insert(script_.end(), more); }
  /// The status returned once the script is used up.
  void setRest(bt::Status rest) { rest_ = rest; }

  int ticks() const { return ticks_; }
  int halts() const { return halts_; }

 protected:
  bt::Status onTick() override {
    ++ticks_;
    log_->events.push_back(name_);
    if (script_.empty()) return rest_;
    const bt::Status s = script_.front();
    script_.pop_front();
    return s;
  }
  void onHalt() override {
    ++halts_;
    log_->events.push_back("~" + name_);
  }

 private:
  std::string name_;
  EventLog* log_;
  std::deque<bt::Status> script_;
  bt::Status rest_;
  int ticks_ = 0;
  int halts_ = 0;
};

}  // namespace swarmbt::test_support
