#pragma once
// Helpers for the viz tests: a fresh temporary directory, running the swarmbt program, and
// picking attributes out of SVG/HTML text.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace swarmbt::viz::testing {

/// A new empty directory under the system's temporary directory, removed at destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("swarmbt_viz_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void writeText(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct RunResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs a shell command line, capturing its output (stdout, and stderr too if `with_stderr`).
inline RunResult runCommand(const std::string& command, bool with_stderr = true) {
  RunResult result;
  FILE* pipe = ::popen((with_stderr ? command + " 2>&1" : command).c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer;
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

/// `text` quoted for a POSIX shell.
inline std::string shellQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// The opening tag of the first element whose id is `id` ("" if none).
inline std::string tagWithId(const std::string& text, const std::string& id) {
  const std::size_t at = text.find(" id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  const std::size_t start = text.rfind('<', at);
  const std::size_t end = text.find('>', at);
  return text.substr(start, end - start + 1);
}

/// The text from the opening tag of element `id` to the first "</g>" after it (a leaf group).
inline std::string groupWithId(const std::string& text, const std::string& id) {
  const std::size_t at = text.find(" id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  const std::size_t start = text.rfind('<', at);
  const std::size_t end = text.find("</g>", at);
  return text.substr(start, end == std::string::npos ? std::string::npos : end + 4 - start);
}

/// The first opening tag `<name ...>` in `text` ("" if none).
inline std::string firstTag(const std::string& text, const std::string& name) {
  const std::size_t start = text.find("<" + name + " ");
  if (start == std::string::npos) return "";
  return text.substr(start, text.find('>', start) - start + 1);
}

/// The value of attribute `name` in an opening tag ("" if absent).
inline std::string attribute(const std::string& tag, const std::string& name) {
  const std::size_t at = tag.find(" " + name + "=\"");
  if (at == std::string::npos) return "";
  const std::size_t from = at + name.size() + 3;
  return tag.substr(from, tag.find('"', from) - from);
}

/// The text content of the first `<name ...>...</name>` in `text`; `name` may go on with
/// attributes to match ("text id=\"time\"").
inline std::string firstText(const std::string& text, const std::string& name) {
  const std::size_t start = text.find("<" + name);
  if (start == std::string::npos) return "";
  const std::size_t open_end = text.find('>', start);
  const std::size_t close = text.find("</" + name.substr(0, name.find(' ')) + ">", open_end);
  return text.substr(open_end + 1, close - open_end - 1);
}

}  // namespace swarmbt::viz::testing
