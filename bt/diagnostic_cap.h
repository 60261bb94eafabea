#pragma once
#include <cstddef>

#include "bt/diagnostic.h"

namespace swarmbt::bt {

/// Appends the diagnostics of one input file to `out`, at most limits().max_diagnostics of
/// them; the others are only counted, and finish() reports them in one line
/// ("FILE: 1073741724 more problems not shown (...)"). A producer may ask full() before it
/// builds an expensive message and call drop() instead.
class DiagnosticCap {
 public:
  explicit DiagnosticCap(Diagnostics& out);
  DiagnosticCap(const DiagnosticCap&) = delete;
  DiagnosticCap& operator=(const DiagnosticCap&) = delete;

  bool full() const;
  void add(Diagnostic d);
  void drop() { ++dropped_; }
  /// The producer stops looking for more problems (counting them would be the unbounded work
  /// the cap exists to avoid): finish() then says "more problems", without a number.
  void stopCounting() { stopped_ = true; }
  /// Problems seen since construction, kept or not.
  std::size_t problems() const { return out_.size() - first_ + dropped_; }
  /// Appends the line that counts the dropped problems, if any, naming `file`; once.
  void finish(const std::string& file);
  Diagnostics& out() { return out_; }

 private:
  Diagnostics& out_;
  std::size_t first_;
  std::size_t dropped_ = 0;
  bool stopped_ = false;
};

}  // namespace swarmbt::bt
