#include "viz/png_export.h"

#include <spawn.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

extern char** environ;

namespace swarmbt::viz {

bool svgToPng(const std::string& svg_path, const std::string& png_path, double zoom, std::string* error) {
  const std::string tmp = png_path + ".tmp." + std::to_string(::getpid());
  char zoom_text[32];
  std::snprintf(zoom_text, sizeof zoom_text, "%g", zoom > 0 ? zoom : 1.0);
  std::vector<std::string> args = {"rsvg-convert", "--zoom", zoom_text, "--format", "png", "--output", tmp, svg_path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // Keep rsvg-convert quiet on our stdout; its stderr goes through (it names the problem).
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "rsvg-convert", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    if (error)
      *error = rc == ENOENT ? "--png needs the program rsvg-convert (Debian package librsvg2-bin)"
                            : std::string("cannot run rsvg-convert: ") + std::strerror(rc);
    return false;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      if (error) *error = std::string("waiting for rsvg-convert: ") + std::strerror(errno);
      return false;
    }
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    ::unlink(tmp.c_str());
    if (error) *error = "rsvg-convert failed on " + svg_path;
    return false;
  }
  if (std::rename(tmp.c_str(), png_path.c_str()) != 0) {
    if (error) *error = "cannot rename the PNG to " + png_path + ": " + std::strerror(errno);
    ::unlink(tmp.c_str());
    return false;
  }
  return true;
}

}  // namespace swarmbt::viz
