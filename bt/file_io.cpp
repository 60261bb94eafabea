#include "bt/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace swarmbt::bt {

std::optional<std::string> readTextFile(const std::string& path, std::string* error) {
  // An ifstream opens a directory without complaint and then reads nothing: refuse it here.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    if (error) *error = std::strerror(EISDIR);
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = std::strerror(errno);
    return std::nullopt;
  }
  // In chunks, so that an endless stream (/dev/zero) is refused before it exhausts memory.
  std::string text;
  std::string chunk(std::size_t{1} << 16, '\0');
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (text.size() + got > kMaxInputBytes) {
      if (error) *error = "larger than the 512 MiB an input may have";
      return std::nullopt;
    }
    text.append(chunk.data(), got);
  }
  if (in.bad()) {
    if (error) *error = "read error";
    return std::nullopt;
  }
  return text;
}

namespace {

/// The file a write to `path` must replace: `path` itself, or, through any chain of symbolic
/// links, the file they lead to (so that the link stays a link). A dangling link's target is
/// created.
std::string writeTarget(const std::string& path) {
  std::string target = path;
  for (int hops = 0; hops < 40; ++hops) {  // 40: the kernel's own limit on a chain of links
    struct stat st;
    if (::lstat(target.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return target;
    std::error_code ec;
    const std::filesystem::path link = std::filesystem::read_symlink(target, ec);
    if (ec) return target;
    target = link.is_absolute() ? link.string() : (std::filesystem::path(target).parent_path() / link).string();
  }
  return target;
}

}  // namespace

namespace {

// Writes into an existing file that is not a regular one (a device, a FIFO): it cannot be
// replaced, and must not be (as root, a rename would put a regular file in place of /dev/null).
bool writeInto(const std::string& path, std::string_view content, std::string* error) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) {
    if (error) *error = std::strerror(errno);
    return false;
  }
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (error) *error = std::string("write: ") + std::strerror(errno);
      ::close(fd);
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    if (error) *error = std::string("close: ") + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace

bool writeFileAtomic(const std::string& requested, std::string_view content, std::string* error) {
  const std::string path = writeTarget(requested);
  if (struct stat st; ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode))
    return writeInto(path, content, error);
  // Unique per process and call, so that threads writing the same path never share a temp file.
  static std::atomic<unsigned long> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  auto fail = [&](const char* what) {
    if (error) *error = std::string(what) + ": " + std::strerror(errno);
    ::unlink(tmp.c_str());
    return false;
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (error) *error = std::strerror(errno);
    return false;
  }
  // A replaced file keeps its mode, and its owner and group where the process may set them.
  if (struct stat old; ::stat(path.c_str(), &old) == 0) {
    if (::fchown(fd, old.st_uid, old.st_gid) != 0) {
      // not permitted for another user's file: the write goes on with this process' owner
    }
    if (::fchmod(fd, old.st_mode & 07777) != 0) {
      ::close(fd);
      return fail("chmod");
    }
  }
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      return fail("write");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    return fail("fsync");
  }
  if (::close(fd) != 0) return fail("close");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) return fail("rename");
  return true;
}

}  // namespace swarmbt::bt
