#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace swarmbt::bt {

/// The largest file any reader takes in whole: 512 MiB. A longer file, or an endless stream
/// such as /dev/zero, is refused once this much has been read.
inline constexpr std::size_t kMaxInputBytes = std::size_t{512} << 20;

/// Reads a whole file; nullopt (and `error` set to the system's reason, or "larger than the
/// 512 MiB an input may have") when it cannot.
std::optional<std::string> readTextFile(const std::string& path, std::string* error = nullptr);

/// Writes `content` to `path` atomically: to a temporary file beside it, flushed to disk, then
/// renamed over `path`. An interrupted write leaves the old file (or none) in place. A symbolic
/// link is followed (its target is replaced, the link kept), and a replaced file keeps its mode
/// (and owner and group where permitted). A path that is not a regular file (a character
/// device such as /dev/null or /dev/stdout, a FIFO) is written into, never replaced. Returns
/// false and sets `error` on failure (a device's full disk too: "write: No space left on device").
bool writeFileAtomic(const std::string& path, std::string_view content, std::string* error = nullptr);

}  // namespace swarmbt::bt
