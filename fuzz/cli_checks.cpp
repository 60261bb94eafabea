#include "fuzz/cli_checks.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/program.h"
#include "bt/limits.h"
#include "fuzz/cli_arguments.h"
#include "fuzz/cli_sandbox.h"
#include "xml/reading_options.h"

namespace swarmbt::fuzz {
namespace {

namespace fs = std::filesystem;

CliSandbox& sandbox() {
  static CliSandbox box;
  return box;
}

/// std::cout and std::cerr into strings while it lives.
class Captured {
 public:
  Captured() : out_(std::cout.rdbuf(outText_.rdbuf())), err_(std::cerr.rdbuf(errText_.rdbuf())) {}
  ~Captured() {
    std::cout.rdbuf(out_);
    std::cerr.rdbuf(err_);
    std::cout.clear();
    std::cerr.clear();
  }
  std::string err() const { return errText_.str(); }

 private:
  std::ostringstream outText_, errText_;
  std::streambuf* out_;
  std::streambuf* err_;
};

std::size_t occurrences(std::string_view line, std::string_view name) {
  std::size_t n = 0;
  if (!name.empty())
    for (std::size_t at = line.find(name); at != std::string_view::npos; at = line.find(name, at + name.size())) ++n;
  return n;
}

/// Every line of `err` at most kLongestDiagnostic bytes besides the file names in it (each
/// counted at most three times: "DIR/best.xml ... DIR/best.html"). A name is printed as it is,
/// so each of its lines counts as a name.
Failure shortLines(const std::string& err, const CommandLine& command) {
  std::vector<std::string> names;
  for (const std::string& name : cliFileNames(command)) {
    std::istringstream pieces(name);
    for (std::string piece; std::getline(pieces, piece);) names.push_back(piece);
  }
  std::istringstream lines(err);
  for (std::string line; std::getline(lines, line);) {
    std::size_t allowed = kLongestDiagnostic;
    for (const std::string& name : names) allowed += name.size() * std::min<std::size_t>(3, occurrences(line, name));
    if (line.size() > allowed)
      return "a line of " + std::to_string(line.size()) + " bytes on standard error: " + bt::quoted(line);
  }
  return std::nullopt;
}

Failure runOnce(const CommandLine& command) {
  std::vector<std::string> args{"swarmbt"};
  args.insert(args.end(), command.begin(), command.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int status = 0;
  std::string err;
  {
    Captured captured;
    try {
      status = app::runProgram(static_cast<int>(args.size()), argv.data());
    } catch (const std::exception& e) {
      return std::string("an exception escaped: ") + e.what();
    } catch (...) {
      return "an exception that is not a std::exception escaped";
    }
    err = captured.err();
  }
  if (status != 0 && status != 1) return "exit status " + std::to_string(status);
  if (status == 1 && err.empty()) return "exit status 1 without a message";
  if (!err.empty() && err.back() != '\n') return "standard error does not end with a line break: " + bt::quoted(err);
  // The bound holds with the default --max-quoted-bytes.
  const auto quoting = [](const std::string& w) { return w.find("--max-quoted-bytes") != std::string::npos; };
  if (std::none_of(command.begin(), command.end(), quoting))
    if (auto f = shortLines(err, command)) return f;
  return std::nullopt;
}

/// The command lines for a message, each word quoted (bt::quoted) and in brackets.
std::string describe(const std::vector<CommandLine>& commands) {
  std::string text;
  for (const CommandLine& c : commands) {
    text += "\n  swarmbt";
    for (const std::string& w : c) text += " [" + bt::quoted(w) + "]";
  }
  return text;
}

}  // namespace

void prepareCliSandbox() { sandbox(); }

Failure checkCliInput(std::string_view bytes) {
  const std::vector<CommandLine> commands = cliCommands(bytes);
  CliSandbox& box = sandbox();
  // Into the scratch folder for the runs only: libFuzzer reads and writes its corpus and
  // artifacts by the paths it was given, relative to where it started.
  const fs::path before = fs::current_path();
  fs::current_path(box.work());
  Failure failure;
  for (const CommandLine& c : commands)
    if ((failure = runOnce(c))) break;
  fs::current_path(before);
  const Failure outside = box.restore();
  bt::setLimits({});  // the program's global settings as the runs found them
  xml::setReadingOptions({});
  if (!failure) failure = outside;
  if (failure) *failure += "\nafter the command lines" + describe(commands);
  return failure;
}

}  // namespace swarmbt::fuzz
