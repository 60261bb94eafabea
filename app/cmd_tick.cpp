// swarmbt tick FILE: build the tree for one robot and tick it N times, printing a JSON line a tick.
#include <iostream>
#include <map>
#include <memory>

#include "app/command.h"
#include "app/number_options.h"
#include "app/common.h"
#include "bt/json.h"
#include "bt/limits.h"
#include "bt/status_probe.h"
#include "bt/status_tracker.h"
#include "nodes/robot_blackboard.h"
#include "xml/builder.h"
#include "xml/tree_outline.h"
#include "xml/values.h"

namespace swarmbt::app {
namespace {

struct TickOptions {
  std::string file;
  int ticks = 1;
  std::uint64_t seed = 1;
  std::vector<std::string> sets;
  std::vector<std::string> libraries;
  bool tree_print = false;
};

/// The terminal view of the tree (docs/tree-logs.md): each node status change on stderr, as
/// "t=3  Porter: RUNNING -> SUCCESS" (t: the tick).
struct TreePrint {
  bt::TreeOutline outline;
  std::unique_ptr<bt::StatusProbe> probe;
  std::unique_ptr<bt::StatusTracker> tracker;

  void afterTick(int tick) {
    for (const bt::Transition& t : tracker->update(probe->states()))
      std::cerr << "t=" << tick << "  " << bt::describe(outline, t) << "\n";
    probe->clear();
  }
};

bt::Json polar(bt::Vec2 v) { return bt::Json::array({bt::jsonNumber(v.length()), bt::jsonNumber(v.angle())}); }

/// An entry value given with --set.
struct Setting {
  std::size_t entry;
  double scalar = 0;
  bt::Vec2 vector;
};

std::optional<Setting> parseSetting(const std::string& text, const bt::Blackboard& bb) {
  auto fail = [&](const std::string& why) -> std::optional<Setting> {
    std::cerr << "swarmbt tick: --set " << bt::quoted(text) << ": " << why << "\n";
    return std::nullopt;
  };
  const auto eq = text.find('=');
  if (eq == std::string::npos) return fail("expected NAME=VALUE");
  std::string name = text.substr(0, eq);
  if (name.size() > 2 && name.front() == '{' && name.back() == '}') name = name.substr(1, name.size() - 2);
  const auto entry = bb.find(name);
  if (!entry) return fail("unknown blackboard entry " + bt::quoted(name));
  const bt::EntrySpec& spec = bb.spec(*entry);
  if (spec.resetEachTick) return fail(name + " is reset before every tick and cannot be set");
  if (name == "szero" || name == "vzero") return fail(name + " is a constant and cannot be set");
  std::string why;
  const auto value = xml::parseArgText(text.substr(eq + 1), &why);
  if (!value) return fail("the value is " + why);
  Setting s{*entry, 0.0, {}};
  if (spec.type == bt::ValueType::Scalar) {
    const double* v = std::get_if<double>(&*value);
    if (!v) return fail(name + " is a scalar: give a number");
    s.scalar = *v;
  } else {
    const auto* v = std::get_if<xml::PolarLiteral>(&*value);
    if (!v) return fail(name + " is a vector: give [r,theta] with theta in radians");
    s.vector = v->cartesian();
  }
  return s;
}

int runTick(const TickOptions& o) {
  const auto library = loadLibrary(o.libraries);
  if (!library) return 1;
  const auto doc = loadTree(o.file, *library);
  if (!doc) return 1;
  bt::Diagnostics problems;
  auto tree = xml::buildTree(*doc, *library, o.seed, problems);
  printDiagnostics(problems);
  if (!tree) return 1;
  std::optional<TreePrint> print;
  if (o.tree_print) {
    auto outline = xml::outlineTree(*doc, *library, xml::BehaviourView::Leaf, xml::OutlineNames::Swarmbt, problems);
    if (!outline) {
      printDiagnostics(problems);
      return 1;
    }
    print.emplace();
    print->outline = std::move(*outline);
    print->probe = std::make_unique<bt::StatusProbe>(*tree);
    print->tracker = std::make_unique<bt::StatusTracker>(print->outline);
  }
  bt::Blackboard& bb = tree->blackboard();
  std::vector<Setting> held;  // read-only entries: set before every tick
  for (const auto& text : o.sets) {
    const auto s = parseSetting(text, bb);
    if (!s) return 1;
    if (bb.spec(s->entry).access == bt::Access::Read) held.push_back(*s);
    if (bb.spec(s->entry).type == bt::ValueType::Scalar)
      bb.scalar(s->entry) = s->scalar;
    else
      bb.vector(s->entry) = s->vector;
  }
  for (int t = 1; t <= o.ticks; ++t) {
    for (const Setting& s : held) {
      if (bb.spec(s.entry).type == bt::ValueType::Scalar)
        bb.scalar(s.entry) = s.scalar;
      else
        bb.vector(s.entry) = s.vector;
    }
    const bt::Status status = tree->tick();
    if (print) print->afterTick(t);
    bt::Json line;
    line["tick"] = t;
    line["status"] = std::string(bt::toString(status));
    line["pvote"] = bt::jsonNumber(bb.scalar(nodes::kPvote));
    line["vvote"] = polar(bb.vector(nodes::kVvote));
    line["sscr"] = bt::jsonNumber(bb.scalar(nodes::kSscr));
    line["vscr"] = polar(bb.vector(nodes::kVscr));
    std::cout << bt::jsonText(line) << "\n";
  }
  return flushStandardOutput() ? 0 : 1;
}

const bool kRegistered = registerCommand(
    {"tick", "Build the tree for one robot and tick it, printing the outputs after each tick as JSON",
     [](CLI::App& sub) -> std::function<int()> {
       auto o = std::make_shared<TickOptions>();
       sub.add_option("FILE", o->file, "Tree file")->required();
       sub.add_option("--ticks", o->ticks, "Number of ticks (default 1)")->check(integerIn(1, 100000000));
       sub.add_option("--seed", o->seed, "Seed of the tree's random generator (default 1)")->check(unsignedInteger());
       sub.add_option("--set", o->sets,
                      "NAME=VALUE: a read-only entry held at VALUE before every tick, or the start value of "
                      "sscr/vscr; VALUE is a number or [r,theta], the form tick prints (quote it for the shell: --set 'vprox=[0.5,0]'). "
                      "Repeat the flag for several entries.")
           ->expected(1)
           ->allow_extra_args(false)
           ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
       sub.add_flag("--tree-print", o->tree_print,
                    "Print every node status change on stderr, one per line: t=3  Porter: RUNNING -> SUCCESS "
                    "(t: the tick; docs/tree-logs.md)");
       addLibraryOption(sub, o->libraries);
       sub.footer("Entries not set hold what a robot sensing nothing reads: vprox=[0,0], vattr=vrecr=vhome=vlift=[1,0], "
                  "sn=sr=sp=sg=0. pvote and vvote are reset to 0 before every tick. Vectors print as [r, theta], "
                  "theta in radians in [-pi, pi).");
       return [o] { return runTick(*o); };
     }});

}  // namespace
}  // namespace swarmbt::app
