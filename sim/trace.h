#pragma once
#include <cstdint>
#include <string>

namespace swarmbt::sim {

class World;
struct Evaluation;

/// Receives a run as it happens: once before the first step, after every control step, and
/// once at the end.
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void begin(const World& world, std::uint64_t seed) = 0;
  virtual void step(const World& world) = 0;
  virtual void end(const Evaluation& result) = 0;
};

/// The JSON Lines trace of docs/trace-format.md, held in memory: a header line, one line per
/// control step, a summary line. Numbers are rounded to 4 decimals. With `every` = K > 1 it
/// keeps the steps 0, K, 2K, ... and the last one (counted from the first step), and says so in
/// the header (`"trace_every":K`): a thousand robots' trace a K-th of the size.
class JsonLinesTrace final : public TraceSink {
 public:
  explicit JsonLinesTrace(int every = 1) : every_(every < 1 ? 1 : every) {}
  void begin(const World& world, std::uint64_t seed) override;
  void step(const World& world) override;
  void end(const Evaluation& result) override;

  const std::string& text() const { return text_; }
  /// Writes the text atomically (temporary file, then rename); false and `error` on failure.
  bool write(const std::string& path, std::string* error = nullptr) const;

 private:
  int every_;
  long steps_ = 0;       // step lines made so far
  std::string pending_;  // the latest step line not kept (yet): kept if it is the last
  std::string text_;
};

/// FNV-1a, 64 bits: a stable hash of a trace's text (determinism tests, `simulate --json`).
std::uint64_t hashText(const std::string& text);

}  // namespace swarmbt::sim
