#include "bt/limits.h"

namespace swarmbt::bt {
namespace {
Limits& current() {
  static Limits limits;
  return limits;
}
}  // namespace

const Limits& limits() { return current(); }
void setLimits(const Limits& limits) { current() = limits; }

std::string depthHint() {
  return limits().max_depth < kMaxReadableDepth ? " (--max-depth raises it)" : " (no file can hold a deeper tree)";
}

std::string quoted(std::string_view value) {
  const std::size_t most = limits().max_quoted_bytes;
  if (value.size() <= most) return std::string(value);
  std::size_t cut = most;
  while (cut > 0 && (static_cast<unsigned char>(value[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
  return std::string(value.substr(0, cut)) + "... (" + std::to_string(value.size()) + " bytes)";
}

}  // namespace swarmbt::bt
