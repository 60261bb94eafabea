#pragma once
// What the command-line tests share: running the built program (SWARMBT_EXE) in a temporary
// directory of each test's own and capturing its exit status, stdout and stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace swarmbt::test_support {

namespace fs = std::filesystem;
using Lines = std::vector<std::string>;

struct Result {
  int status = -1;  // exit status; -1 if the program did not exit normally
  std::string out, err;
};

/// `s` quoted for the shell.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline Lines lines(const std::string& text) {
  Lines out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// A test whose work directory is DIR/work, DIR = the temporary directory
/// swarmbt-PREFIX-PID-TEST; its captured output goes to DIR/run, apart from the files under test.
class CommandTest : public ::testing::Test {
 protected:
  explicit CommandTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("swarmbt-" + prefix_ + "-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "run");
    fs::create_directories(work());
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `swarmbt ARGS...` in the work directory.
  Result run(const std::vector<std::string>& args) {
    std::string command = "cd " + quote(work().string()) + " && " + quote(SWARMBT_EXE);
    for (const auto& a : args) command += " " + quote(a);
    command += " >" + quote((dir_ / "run/out").string()) + " 2>" + quote((dir_ / "run/err").string());
    const int raw = std::system(command.c_str());
    Result r;
    r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(dir_ / "run/out");
    r.err = slurp(dir_ / "run/err");
    return r;
  }
  /// Writes a file in the work directory.
  void write(const std::string& name, const std::string& text) { std::ofstream(work() / name, std::ios::binary) << text; }
  fs::path work() const { return dir_ / "work"; }

 private:
  std::string prefix_;
  fs::path dir_;
};

}  // namespace swarmbt::test_support
