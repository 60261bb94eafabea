#include "bt/diagnostic_cap.h"

#include "bt/limits.h"

namespace swarmbt::bt {

DiagnosticCap::DiagnosticCap(Diagnostics& out) : out_(out), first_(out.size()) {}

bool DiagnosticCap::full() const { return out_.size() - first_ >= limits().max_diagnostics; }

void DiagnosticCap::add(Diagnostic d) {
  if (full())
    ++dropped_;
  else
    out_.push_back(std::move(d));
}

void DiagnosticCap::finish(const std::string& file) {
  if (dropped_ == 0 && !stopped_) return;
  const std::string counted = std::to_string(dropped_) + " more problem" + (dropped_ == 1 ? "" : "s");
  const std::string what = !stopped_ ? counted : dropped_ ? "at least " + counted : std::string("more problems");
  out_.push_back({file, 0, "",
                  what + " not shown (the first " + std::to_string(limits().max_diagnostics) +
                      " are; --max-diagnostics shows more)"});
  first_ = out_.size();
  dropped_ = 0;
  stopped_ = false;
}

}  // namespace swarmbt::bt
