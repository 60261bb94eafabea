#include "fuzz/cli_arguments.h"

#include <algorithm>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

#include "bt/number_reader.h"

namespace swarmbt::fuzz {
namespace {

// The words, by kind (read off app/cmd_*.cpp and app/limit_options.cpp).
constexpr const char* kSubcommands[] = {"check",   "compact",    "evolve",   "expand",   "extract", "fmt", "groot",
                                        "plot",    "replay",     "robustness", "simulate", "snapshot", "tick"};
constexpr const char* kInputOptions[] = {"--library", "--scenario", "--config", "--seed-tree", "--values-file"};
constexpr const char* kOutputOptions[] = {"-o",    "--output", "--trace", "--replay", "--svg",
                                          "--out", "--tree-log-out"};
constexpr const char* kValueOptions[] = {
    "--max-nodes", "--max-depth", "--max-nesting", "--max-trees", "--max-diagnostics", "--max-attributes",
    "--max-quoted-bytes", "--max-gp-nodes", "--groot", "--behaviours", "--ymin", "--ymax", "--title", "-t", "--time",
    "--axis", "--values", "--runs", "--seed", "--threads", "--trace-every", "--ticks", "--set", "--generations",
    "--population", "--evals", "--mpi-timeout", "--index", "--tree-log", "--tree-log-format", "--tree-log-behaviours",
    "--tree-log-max-mb", "--main-tree"};
// --tree-print is a flag of tick and takes a robot in simulate: what follows it may be a file.
constexpr const char* kFlags[] = {"--help", "-h", "--version",  "--json", "--resume", "--png",
                                  "--palette", "-i", "--in-place", "--", "--tree-print"};
constexpr const char* kValues[] = {
    "leaf", "subtree", "inline", "proximity", "range", "bearing", "miss", "force", "speed", "loss", "delay", "failures",
    "bogus", "0,0.1", "0,0.5,1", "0.2,0.1", "0,1,2,3,4", "0,,1", "vprox=[0.5,0]", "sscr=1.5", "{sn}=2",
    "vattr=[1;0.5]", "pvote=1", "szero=1", "bogus=1", "sscr=[1,0]", "vprox", "sn=nan", "Fitness", "a b", "json",
    "groot1", "groot2", "all", "0,4", "MainTree"};
constexpr const char* kNumbers[] = {"0", "1", "2", "3", "-1", "5", "96", "97", "100", "1000000", "1000001",
                                    "2147483648", "4294967312", "9223372036854775807", "-9223372036854775808",
                                    "18446744073709551615", "18446744073709551616", "1e999", "nan", "inf", "-inf",
                                    "0x10", "+-1", " 5", "+1", "1.5", "-0", "1e-300", "0.5", "1e9", "-1e9", "2e9", ""};
// Copies in the scratch folder (fuzz/cli_sandbox.cpp), under the names of the originals.
constexpr const char* kInputs[] = {
    "examples/trees/exploration.xml", "examples/controllers/transport.xml", "examples/gp/seed.xml",
    "examples/embed/robot_loop/evolved.xml", "examples/scenarios/big.xml", "examples/scenarios/continuous.xml",
    "examples/scenarios/failures.xml", "examples/scenarios/mixed.xml", "examples/scenarios/noisy.xml",
    "examples/scenarios/one_load.xml", "examples/scenarios/robust.xml", "examples/scenarios/thesis.xml",
    "examples/gp/deliver.xml", "examples/gp/deliver_full.xml", "examples/gp/deliver_noisy.xml",
    "examples/gp/deliver_robust.xml", "examples/gp/thesis.xml", "tests/data/gp/tiny.xml",
    "tests/data/gp/tiny_scenario.xml", "tests/data/gp/tiny_behaviours.xml", "tests/data/groot/sample.groot1.leaf.xml",
    "tests/data/groot/sample.groot2.subtree.xml", "tests/data/groot/saved_by_groot1.xml",
    "tests/data/groot/bad_syntax.xml", "tests/data/groot/bad_argument.xml", "tests/data/groot/reserved_id.xml",
    "tests/data/groot/taken_id.xml", "tests/data/xml/messy_compact.xml", "tests/data/xml/explicit_v4.xml",
    "tests/data/sim/bad_porters.xml", "tests/data/sim/overlapping_loads.xml", "tests/data/sim/unknown_parts.xml",
    "tests/data/sim/crowded.xml", "tests/data/viz/minimal.trace", "tests/data/viz/bad_steps.trace",
    "tests/data/viz/run_a", "tests/data/viz/run_b", "tests/data/viz/run_a/generations.csv",
    "tests/data/golden/lift.jsonl", "tests/data/golden/lift_scenario.xml", "fuzz/corpus/library/user.xml",
    "fuzz/regressions/tree/deep-path-of-long-names.xml", "fuzz/regressions/tree/long-tree-id-in-path.xml",
    "values.txt"};
// Outputs: new files and folders in the scratch folder, the standard output, and devices.
constexpr const char* kOutputs[] = {"out.xml", "out.svg", "out.html", "out.jsonl", "run", "run/best.xml",
                                    "run/config.xml", "run/generations.csv", "run/scenario.xml", "run/state.xml",
                                    "run/population/gen-0000.xml", "-", "/dev/null", "/dev/full", ".", "examples",
                                    "tests/data/viz", "missing.xml"};

bool isOneOf(std::string_view word, const auto& list) {
  return std::any_of(std::begin(list), std::end(list), [&](const char* w) { return word == w; });
}

bool isPathOption(std::string_view word) { return isOneOf(word, kInputOptions) || isOneOf(word, kOutputOptions); }

/// Reads the bytes one at a time; past their end every read is 0.
class Bytes {
 public:
  explicit Bytes(std::string_view bytes) : bytes_(bytes) {}
  unsigned char next() { return at_ < bytes_.size() ? static_cast<unsigned char>(bytes_[at_++]) : 0; }
  std::string_view take(std::size_t n) {
    n = std::min(n, bytes_.size() - at_);
    const std::string_view s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool done() const { return at_ >= bytes_.size(); }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
};

/// A word of the input's own that names nothing outside the scratch folder: no '/' (so no
/// absolute path and no folder), no "..".
std::string rawWord(Bytes& in) {
  std::size_t length = in.next();
  if (length == 255) {
    const unsigned high = in.next();
    length = high * 256 + in.next();
  }
  std::string w(in.take(length));
  std::replace(w.begin(), w.end(), '/', '_');
  std::replace(w.begin(), w.end(), '\0', '_');  // an argument ends at a NUL byte
  for (std::size_t at = w.find(".."); at != std::string::npos; at = w.find("..", at)) w[at + 1] = '_';
  return w;
}

std::string numberWord(Bytes& in) {
  const unsigned form = in.next() % 4;
  std::uint64_t v = 0;
  for (int k = 0; k < 8; ++k) v = v << 8 | in.next();
  char text[64];
  if (form == 0) std::snprintf(text, sizeof text, "%" PRIu64, v);
  if (form == 1) std::snprintf(text, sizeof text, "%" PRId64, static_cast<std::int64_t>(v));
  if (form == 2) {
    double d;
    std::memcpy(&d, &v, sizeof d);
    std::snprintf(text, sizeof text, "%.17g", d);
  }
  if (form == 3) std::snprintf(text, sizeof text, "%d", static_cast<int>(v % 2001) - 1000);
  return text;
}

std::string simpleWord(Bytes& in, unsigned char b) {
  if (b == kRaw) return rawWord(in);
  if (b == kNumber) return numberWord(in);
  const auto& words = cliVocabulary();
  return words[b % words.size()];  // kJoin and kEnd inside a join are words too
}

std::string word(Bytes& in, unsigned char b) {
  if (b != kJoin) return simpleWord(in, b);
  std::string option = simpleWord(in, in.next());
  const std::string value = simpleWord(in, in.next());
  // Only an option takes "=VALUE": "/dev/null=x" would be a new file in /dev.
  return option.starts_with("-") ? option + "=" + value : option;
}

/// `value` at most `most` when it is an integer (read as the program reads it).
void cap(std::string& value, std::int64_t most) {
  using Limits = std::numeric_limits<std::int64_t>;
  const auto v = bt::readInteger(value, Limits::min(), Limits::max());
  if (v && *v > most) value = std::to_string(most);
}

/// At most three values of a --values list.
void capValues(std::string& list) {
  std::size_t at = std::string::npos;
  for (int commas = 0; commas < 3; ++commas)
    if ((at = list.find(',', at + 1)) == std::string::npos) return;  // npos + 1 is 0
  list.resize(at);
}

/// Calls `edit` on the value of every `option`, given as "OPTION VALUE" or "OPTION=VALUE".
template <typename Edit>
void forEachValue(CommandLine& c, std::string_view option, Edit edit) {
  const std::string prefix = std::string(option) + "=";
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i] == option && i + 1 < c.size()) {
      edit(c[i + 1]);
    } else if (c[i].starts_with(prefix)) {
      std::string value = c[i].substr(prefix.size());
      edit(value);
      c[i] = prefix + value;
    }
  }
}

/// Adds "OPTION VALUE" after `command` (the subcommand) when no OPTION comes before a "--".
void ensureOption(CommandLine& c, std::string_view command, std::string_view option, const char* value) {
  const auto end = std::find(c.begin(), c.end(), "--");
  const auto at = std::find(c.begin(), end, command);
  if (at == end) return;
  const std::string prefix = std::string(option) + "=";
  if (std::none_of(c.begin(), end, [&](const std::string& w) { return w == option || w.starts_with(prefix); }))
    c.insert(at + 1, {std::string(option), value});
}

void bound(CommandLine& c) {
  struct Cap {
    const char* option;
    std::int64_t most;
  };
  for (const Cap& k : {Cap{"--runs", 2}, Cap{"--evals", 2}, Cap{"--generations", 2}, Cap{"--population", 4},
                       Cap{"--threads", 2}, Cap{"--ticks", 100}})
    forEachValue(c, k.option, [&k](std::string& v) { cap(v, k.most); });
  forEachValue(c, "--values", capValues);
  // The program's defaults are the thesis' 130 s scenario and its 200 generations of 20.
  ensureOption(c, "simulate", "--scenario", "examples/scenarios/thesis.xml");
  ensureOption(c, "robustness", "--scenario", "examples/scenarios/thesis.xml");
  ensureOption(c, "robustness", "--runs", "2");  // 20 by default
  ensureOption(c, "evolve", "--config", "tests/data/gp/tiny.xml");
  // /dev/full reads as an endless stream of zeros, refused only past 512 MiB (seconds): an output
  // alone names it.
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto eq = c[i].find('=');
    if (c[i] == "/dev/full" && (i == 0 || !isOneOf(c[i - 1], kOutputOptions)))
      c[i] = "/dev/null";
    else if (eq != std::string::npos && c[i].substr(eq + 1) == "/dev/full" && !isOneOf(c[i].substr(0, eq), kOutputOptions))
      c[i].replace(eq + 1, std::string::npos, "/dev/null");
  }
  if (std::any_of(c.begin(), c.end(), [](const std::string& w) { return w.find("/dev/") != std::string::npos; }))
    std::erase_if(c, [](const std::string& w) { return w == "--png" || w.starts_with("--png="); });
}

}  // namespace

const std::vector<std::string>& cliVocabulary() {
  static const std::vector<std::string> words = [] {
    std::vector<std::string> all;
    auto add = [&](const auto& list) { all.insert(all.end(), std::begin(list), std::end(list)); };
    add(kSubcommands);
    add(kInputOptions);
    add(kOutputOptions);
    add(kValueOptions);
    add(kFlags);
    add(kValues);
    add(kNumbers);
    add(kInputs);
    add(kOutputs);
    return all;
  }();
  return words;
}

const std::vector<std::string>& cliInputPaths() {
  static const std::vector<std::string> paths(std::begin(kInputs), std::end(kInputs));
  return paths;
}

std::vector<CommandLine> cliCommands(std::string_view bytes) {
  Bytes in(bytes);
  std::vector<CommandLine> commands(1);
  while (!in.done()) {
    const unsigned char b = in.next();
    if (b == kEnd) {
      if (commands.size() == 3) break;
      commands.emplace_back();
      continue;
    }
    std::string w = word(in, b);
    if (commands.back().size() < 24) commands.back().push_back(std::move(w));
  }
  for (CommandLine& c : commands) bound(c);
  return commands;
}

std::string cliBytes(const std::vector<CommandLine>& commands) {
  const auto& words = cliVocabulary();
  std::string bytes;
  for (std::size_t k = 0; k < commands.size(); ++k) {
    if (k > 0) bytes += static_cast<char>(kEnd);
    for (const std::string& w : commands[k]) {
      const auto at = std::find(words.begin(), words.end(), w);
      if (at != words.end()) {
        bytes += static_cast<char>(at - words.begin());
        continue;
      }
      const std::string raw = w.substr(0, 65535);
      bytes += static_cast<char>(kRaw);
      if (raw.size() < 255) {
        bytes += static_cast<char>(w.size());
      } else {
        bytes += static_cast<char>(255);
        bytes += static_cast<char>(raw.size() >> 8);
        bytes += static_cast<char>(raw.size() & 0xFF);
      }
      bytes += raw;
    }
  }
  return bytes;
}

std::vector<std::string> cliFileNames(const CommandLine& c) {
  std::vector<std::string> names;
  bool positionalOnly = false;  // after "--"
  for (std::size_t i = 0; i < c.size(); ++i) {
    const std::string& w = c[i];
    if (!positionalOnly && w == "--") {
      positionalOnly = true;
    } else if (!positionalOnly && w.starts_with("-")) {
      const auto eq = w.find('=');
      if (eq != std::string::npos && isPathOption(w.substr(0, eq))) names.push_back(w.substr(eq + 1));
    } else if (positionalOnly || i == 0 || !isOneOf(c[i - 1], kValueOptions)) {
      names.push_back(w);
    }
  }
  return names;
}

}  // namespace swarmbt::fuzz
