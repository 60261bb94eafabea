#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace swarmbt::bt {

/// Reads a whole file; nullopt (and `error` set to the system's reason) when it cannot.
std::optional<std::string> readTextFile(const std::string& path, std::string* error = nullptr);

/// Writes `content` to `path` atomically: to a temporary file beside it, flushed to disk, then
/// renamed over `path`. An interrupted write leaves the old file (or none) in place. A symbolic
/// link is followed (its target is replaced, the link kept), and a replaced file keeps its mode
/// (and owner and group where permitted). Returns
/// false and sets `error` on failure.
bool writeFileAtomic(const std::string& path, std::string_view content, std::string* error = nullptr);

}  // namespace swarmbt::bt
