#pragma once
// The scratch folder the command-line fuzz target runs the program in.
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace swarmbt::fuzz {

/// ROOT/work, ROOT a new folder of its own (mkdtemp), holding copies of the examples and fixtures
/// the vocabulary names (fuzz/cli_arguments.h), under the same relative paths, and nothing else.
/// The copies of scenarios and GP configurations are cut short (0.6 s of simulated
/// time, at most 4 individuals, 1 generation, 2 validation seeds) so that no run takes long;
/// swarm1024.xml is left out. The folder is removed when the object goes.
class CliSandbox {
 public:
  /// Throws std::runtime_error when the folder cannot be made or a fixture cannot be read.
  CliSandbox();
  ~CliSandbox();
  CliSandbox(const CliSandbox&) = delete;
  CliSandbox& operator=(const CliSandbox&) = delete;

  const std::filesystem::path& work() const { return work_; }
  /// Removes whatever the runs wrote in work() and puts back the copies they changed; returns
  /// what they wrote beside it in ROOT (which should stay empty but for work), if anything.
  std::optional<std::string> restore();

 private:
  /// What tells a file from the one it was: a rewrite is a new file renamed over it (a new
  /// inode), also when it has the size and, within the clock's granularity, the time.
  struct Stamp {
    unsigned long long inode = 0, size = 0;
    long long time_ns = 0;
    bool operator==(const Stamp&) const = default;
  };
  static std::optional<Stamp> stamp(const std::filesystem::path& file);
  void put(const std::string& path, const std::string& text);

  std::filesystem::path root_, work_;
  std::map<std::string, std::string> files_;  // relative path -> text
  std::map<std::string, Stamp> stamps_;       // each copy as made
  std::set<std::string> folders_;             // the folders that hold copies
};

}  // namespace swarmbt::fuzz
