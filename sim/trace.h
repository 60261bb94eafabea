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
/// control step, a summary line. Numbers are rounded to 4 decimals.
class JsonLinesTrace final : public TraceSink {
 public:
  void begin(const World& world, std::uint64_t seed) override;
  void step(const World& world) override;
  void end(const Evaluation& result) override;

  const std::string& text() const { return text_; }
  /// Writes the text atomically (temporary file, then rename); false and `error` on failure.
  bool write(const std::string& path, std::string* error = nullptr) const;

 private:
  std::string text_;
};

/// FNV-1a, 64 bits: a stable hash of a trace's text (determinism tests, `simulate --json`).
std::uint64_t hashText(const std::string& text);

}  // namespace swarmbt::sim
