#include "sim/tree_log_groot.h"

#include "bt/groot1_log.h"
#include "bt/groot2_log.h"

namespace swarmbt::sim {
namespace {

/// Both Groot formats: a header, then fixed-size transition records; one robot (the app
/// allows no more: Groot replays one tree).
class GrootTreeLog final : public TreeLogWriter {
 public:
  GrootTreeLog(const bt::TreeOutline& outline, bool groot2) : outline_(outline), groot2_(groot2) {}

  void begin(const World&, std::uint64_t, std::span<const std::size_t>) override {
    bytes_ = groot2_ ? bt::groot2LogHeader(outline_.xml) : bt::groot1LogHeader(outline_);
  }
  void step(const TreeLogStep& s) override {
    for (const bt::Transition& t : s.transitions) {
      if (groot2_)
        bt::appendGroot2Transition(bytes_, s.time_us, t);
      else
        bt::appendGroot1Transition(bytes_, s.time_us, t);
    }
  }

 private:
  const bt::TreeOutline& outline_;
  bool groot2_;
};

}  // namespace

std::unique_ptr<TreeLogWriter> makeGroot1TreeLog(const bt::TreeOutline& outline) {
  return std::make_unique<GrootTreeLog>(outline, false);
}
std::unique_ptr<TreeLogWriter> makeGroot2TreeLog(const bt::TreeOutline& outline) {
  return std::make_unique<GrootTreeLog>(outline, true);
}

}  // namespace swarmbt::sim
