// swarmbt simulate TREE: run a homogeneous swarm with the tree in the collective-transport
// simulator (sim/), K runs with seeds S, S+1, ..., and print their fitness.
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "app/command.h"
#include "app/number_options.h"
#include "app/common.h"
#include "app/run_progress.h"
#include "app/evaluation_bytes.h"
#include "app/mpi_farm.h"
#include "bt/file_io.h"
#include "bt/json.h"
#include "bt/limits.h"
#include "sim/evaluation.h"
#include "sim/scenario.h"
#include "sim/trace.h"
#include "sim/tree_log.h"
#include "sim/tree_log_groot.h"
#include "sim/tree_log_json.h"
#include "viz/replay.h"
#include "viz/trace.h"
#include "xml/builder.h"
#include "xml/tree_outline.h"

namespace swarmbt::app {
namespace {

/// The tree log's size cap in MB, by default and at most (the most a reader of swarmbt takes,
/// bt::kMaxInputBytes: the replay page will read these logs).
constexpr int kTreeLogDefaultMb = 256;
constexpr int kTreeLogMaxMb = 512;

struct SimulateOptions {
  std::string tree;
  std::string scenario;
  std::optional<std::uint64_t> seed;
  int runs = 1;
  unsigned threads = 0;
  bool json = false;
  std::string trace;
  int trace_every = 1;
  std::string replay;
  std::vector<std::string> libraries;
  // The tree log and the terminal view of the first run (docs/tree-logs.md).
  std::string tree_log;  // ROBOTS: "all" or "0,4"
  std::string tree_log_out;
  std::string tree_log_format = "json";
  std::string tree_log_behaviours = "leaf";
  int tree_log_max_mb = kTreeLogDefaultMb;
  std::optional<std::size_t> tree_print;
};

constexpr const char* kExplorationTree = R"(<BehaviorTree ID="MainTree"><Exploration/></BehaviorTree>)";

std::string fixed(double v, int decimals = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  return s == "-0.000" ? "0.000" : s;
}

// A factory that builds the document's tree for each robot. buildTree only reads the document
// and the library, so the factory may run on several threads at once.
sim::ControllerFactory factoryFor(std::shared_ptr<const xml::TreeDocument> doc,
                                  std::shared_ptr<const xml::BehaviourLibrary> library) {
  return [doc, library](std::size_t, std::uint64_t seed) {
    bt::Diagnostics ignored;  // the tree was built once before the runs, without problems
    return xml::buildTree(*doc, *library, seed, ignored);
  };
}

void printText(const sim::Scenario& scenario, const std::vector<sim::Evaluation>& runs) {
  std::ostringstream out;
  const std::size_t n = scenario.loads.size();
  for (const sim::Evaluation& e : runs) {
    out << "seed " << e.seed << ": F " << fixed(e.fitness) << "  normalised " << fixed(e.normalised) << "  lifted "
        << e.lifted << "/" << n << "  delivered " << e.delivered << "/" << n;
    if (e.continuous) out << "  deliveries " << e.deliveries;
    out << "  task " << fixed(e.task) << "\n";
    for (const sim::LoadResult& l : e.loads) {
      out << "  load " << l.id << " (" << l.porters << " porters): f1 " << fixed(l.f1) << "  f2 " << fixed(l.f2)
          << "  f3 " << fixed(l.f3) << "  task " << fixed(l.task) << "  " << (l.lifted ? "lifted" : "not lifted");
      if (l.delivered) out << ", delivered at " << fixed(l.delivered_at_s, 1) << " s";
      if (e.continuous) out << ", deliveries " << l.deliveries;
      out << "\n";
    }
  }
  const sim::MeanEvaluation m = sim::mean(runs);
  out << "mean of " << runs.size() << " run" << (runs.size() == 1 ? "" : "s") << " (" << scenario.name
      << "): F " << fixed(m.fitness) << "  normalised " << fixed(m.normalised) << "  lifted " << fixed(m.lifted, 2)
      << "  delivered " << fixed(m.delivered, 2);
  if (m.continuous) out << "  deliveries " << fixed(m.deliveries, 2);
  out << "  task " << fixed(m.task) << "\n";
  std::cout << out.str();
}

void printJson(const sim::Scenario& scenario, const std::vector<sim::Evaluation>& runs) {
  bt::Json doc;
  doc["scenario"] = scenario.name;
  doc["runs"] = bt::Json::array();
  for (const sim::Evaluation& e : runs) doc["runs"].push_back(sim::toJsonValue(e, -1, true));
  doc["mean"] = sim::toJsonValue(sim::mean(runs));
  std::cout << bt::jsonText(doc) << "\n";
}

// What the runs need: every rank of an MPI job makes it from the same options.
struct Setup {
  std::shared_ptr<xml::BehaviourLibrary> library;
  std::shared_ptr<const xml::TreeDocument> doc;
  sim::Scenario scenario;
  sim::ControllerFactory explore, controller;
  std::vector<std::uint64_t> seeds;
};

std::optional<Setup> prepare(const SimulateOptions& o) {
  auto loaded = loadLibrary(o.libraries);
  if (!loaded) return std::nullopt;
  auto library = std::make_shared<xml::BehaviourLibrary>(std::move(*loaded));

  sim::Scenario scenario = sim::thesisScenario();
  if (!o.scenario.empty()) {
    bt::Diagnostics problems;
    auto s = sim::readScenarioFile(o.scenario, problems);
    printDiagnostics(problems);
    if (!s) return std::nullopt;
    scenario = std::move(*s);
  }

  auto tree = loadTree(o.tree, *library);
  if (!tree) return std::nullopt;
  auto doc = std::make_shared<const xml::TreeDocument>(std::move(*tree));
  {
    bt::Diagnostics problems;
    if (!xml::buildTree(*doc, *library, 1, problems)) {
      printDiagnostics(problems);
      return std::nullopt;
    }
  }
  bt::Diagnostics problems;
  auto exploreDoc = xml::readTreeText(kExplorationTree, "<exploration>", *library, problems);
  if (!exploreDoc || !xml::buildTree(*exploreDoc, *library, 1, problems)) {
    printDiagnostics(problems);
    std::cerr << "swarmbt simulate: the behaviour library has no usable Exploration behaviour\n";
    return std::nullopt;
  }
  const sim::ControllerFactory explore =
      factoryFor(std::make_shared<const xml::TreeDocument>(std::move(*exploreDoc)), library);
  const sim::ControllerFactory controller = factoryFor(doc, library);

  auto seeds = consecutiveSeeds(o.seed.value_or(scenario.seed), o.runs, "simulate");
  if (!seeds) return std::nullopt;
  return Setup{library, doc, std::move(scenario), explore, controller, std::move(*seeds)};
}

// The runs of `seeds`, on this process's threads or, under MPI, over the job's ranks.
std::vector<sim::Evaluation> runMany(const Setup& s, std::span<const std::uint64_t> seeds, unsigned threads,
                                     const sim::Progress& progress, [[maybe_unused]] MpiSession* mpi) {
#ifdef SWARMBT_WITH_MPI
  if (mpi) {
    MpiJobs jobs(*mpi, static_cast<int>(threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency())), 600);
    // The job's payload: its seeds.
    std::vector<char> payload(seeds.size() * sizeof(std::uint64_t));
    std::memcpy(payload.data(), seeds.data(), payload.size());
    const std::vector<std::string> bytes = jobs.run(payload, seeds.size(), [&](std::size_t k) {
      return packEvaluation(sim::evaluate(s.scenario, s.explore, s.controller, seeds[k]));
    });
    jobs.stop();
    const auto runs = unpackEvaluations(bytes);
    if (progress) progress(seeds.size(), seeds.size());
    std::cerr << "simulate: MPI: " << mpi->size() << " ranks, " << jobs.last().remote << " of " << seeds.size()
              << " runs on other ranks\n";
    return runs;
  }
#endif
  return sim::evaluateMany(s.scenario, s.explore, s.controller, seeds, threads, progress);
}

// A worker rank: the runs rank 0 hands out.
int serveRuns(const SimulateOptions& o, [[maybe_unused]] MpiSession* mpi) {
  const auto s = prepare(o);
  if (!s) return 1;
#ifdef SWARMBT_WITH_MPI
  const unsigned threads = o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  serveJobs(*mpi, static_cast<int>(threads), [&](const std::vector<char>& payload) -> TaskFunction {
    auto seeds = std::make_shared<std::vector<std::uint64_t>>(payload.size() / sizeof(std::uint64_t));
    std::memcpy(seeds->data(), payload.data(), seeds->size() * sizeof(std::uint64_t));
    return [&s, seeds](std::size_t k) {
      return packEvaluation(sim::evaluate(s->scenario, s->explore, s->controller, (*seeds)[k]));
    };
  });
#endif
  return 0;
}

// The tree log and the terminal view of the first run: the outline of the tree, and the
// recorder that probes the chosen robots' trees.
struct TreeLogging {
  bt::TreeOutline outline;
  std::unique_ptr<sim::TreeLogRecorder> recorder;
};

bool treeLoggingWanted(const SimulateOptions& o) { return !o.tree_log.empty() || o.tree_print.has_value(); }

// Checks the options against the run and makes the recorder; false after printing why.
bool prepareTreeLogging(const SimulateOptions& o, const Setup& s, sim::TraceSink* next, TreeLogging& out) {
  auto fail = [](const std::string& why) {
    std::cerr << "swarmbt simulate: " << why << "\n";
    return false;
  };
  const auto format = sim::treeLogFormatFromString(o.tree_log_format);
  if (!format)
    return fail("--tree-log-format: \"" + bt::quoted(o.tree_log_format) + "\" is not json, groot1 or groot2");
  const auto view = xml::behaviourViewFromString(o.tree_log_behaviours);
  if (!view)
    return fail("--tree-log-behaviours: \"" + bt::quoted(o.tree_log_behaviours) + "\" is not leaf, subtree or inline");
  const std::size_t robots = static_cast<std::size_t>(s.scenario.robots);
  std::vector<std::size_t> logged;
  if (!o.tree_log.empty()) {
    std::string why;
    const auto list = sim::parseRobotList(o.tree_log, robots, &why);
    if (!list) return fail("--tree-log \"" + bt::quoted(o.tree_log) + "\": " + why);
    logged = *list;
    if (*format != sim::TreeLogFormat::Json && logged.size() != 1)
      return fail("--tree-log-format " + o.tree_log_format +
                  " holds one robot's tree (Groot replays one tree): give one robot, e.g. --tree-log 0");
  }
  if (o.tree_print && *o.tree_print >= robots)
    return fail("--tree-print " + std::to_string(*o.tree_print) + ": not a robot of the run: it has " +
                std::to_string(robots) + " robots (0.." + std::to_string(robots - 1) + ")");
  const xml::OutlineNames names = *format == sim::TreeLogFormat::Groot1   ? xml::OutlineNames::Groot1
                                  : *format == sim::TreeLogFormat::Groot2 ? xml::OutlineNames::Groot2
                                                                          : xml::OutlineNames::Swarmbt;
  bt::Diagnostics problems;
  auto outline = xml::outlineTree(*s.doc, *s.library, *view, logged.empty() ? xml::OutlineNames::Swarmbt : names, problems);
  if (!outline) {
    printDiagnostics(problems);
    return false;
  }
  out.outline = std::move(*outline);
  std::unique_ptr<sim::TreeLogWriter> writer;
  if (!logged.empty()) {
    switch (*format) {
      case sim::TreeLogFormat::Json: writer = sim::makeJsonTreeLog(out.outline, o.tree_log_behaviours); break;
      case sim::TreeLogFormat::Groot1: writer = sim::makeGroot1TreeLog(out.outline); break;
      case sim::TreeLogFormat::Groot2: writer = sim::makeGroot2TreeLog(out.outline); break;
    }
  }
  sim::TreeLogRecorder::Options options;
  options.logged = std::move(logged);
  options.printed = o.tree_print;
  options.print = [](const std::string& line) { std::cerr << line << "\n"; };
  options.max_bytes = static_cast<std::size_t>(o.tree_log_max_mb) << 20;
  out.recorder = std::make_unique<sim::TreeLogRecorder>(out.outline, std::move(writer), std::move(options), next);
  return true;
}

int runSimulate(const SimulateOptions& o, MpiSession* mpi) {
  std::vector<std::string> inputs = withLibraries(o.tree, o.libraries);
  inputs.push_back(o.scenario);
  if (outputIsAnInput(o.trace, inputs, "simulate") || outputIsAnInput(o.replay, inputs, "simulate") ||
      outputIsAnInput(o.tree_log_out, inputs, "simulate"))
    return 1;
  const auto setup = prepare(o);
  if (!setup) return 1;
  const sim::Scenario& scenario = setup->scenario;
  const sim::ControllerFactory& explore = setup->explore;
  const sim::ControllerFactory& controller = setup->controller;
  const std::vector<std::uint64_t>& seeds = setup->seeds;

  const bool tty = isatty(STDERR_FILENO) != 0;
  auto progress = [&](std::size_t done, std::size_t total) {
    if (total < 2) return;
    if (tty)
      std::cerr << "\rsimulate: " << done << "/" << total << " runs" << (done == total ? "\n" : "") << std::flush;
    else if (done == total || done % 10 == 0)
      std::cerr << "simulate: " << done << "/" << total << " runs\n";
  };

  std::vector<sim::Evaluation> runs;
  std::optional<sim::JsonLinesTrace> trace;
  // One long run shows its progress through simulated time (a sink that changes nothing).
  const double robotSteps = static_cast<double>(scenario.robots) * (scenario.exploreSteps() + scenario.controlSteps());
  const bool oneLongRun = seeds.size() == 1 && robotSteps >= kLongRunRobotSteps && !mpi;
  TreeLogging treeLogging;
  if (!o.trace.empty() || !o.replay.empty() || oneLongRun || treeLoggingWanted(o)) {
    // The first run is traced and tree-logged; the others run as usual (neither changes a run).
    if (!o.trace.empty() || !o.replay.empty()) trace.emplace(o.trace_every);
    sim::TraceSink* sink = trace ? &*trace : nullptr;
    sim::ControllerFactory firstController = controller;
    if (treeLoggingWanted(o)) {
      if (!prepareTreeLogging(o, *setup, sink, treeLogging)) return 1;
      sink = treeLogging.recorder.get();
      firstController = treeLogging.recorder->instrument(controller);
    }
    std::optional<RunProgress> shown;
    if (oneLongRun) sink = &shown.emplace("simulate", scenario.t_explore_s + scenario.t_sim_s, sink);
    runs.push_back(sim::evaluate(scenario, explore, firstController, seeds[0], sink));
    progress(1, seeds.size());
    try {
      const auto rest = runMany(*setup, std::span(seeds).subspan(1), o.threads,
                                [&](std::size_t done, std::size_t total) { progress(done + 1, total + 1); }, mpi);
      runs.insert(runs.end(), rest.begin(), rest.end());
    } catch (const std::exception& e) {
      std::cerr << "swarmbt simulate: " << e.what() << "\n";
      return 1;
    }
  } else {
    try {
      runs = runMany(*setup, seeds, o.threads, progress, mpi);
    } catch (const std::exception& e) {
      std::cerr << "swarmbt simulate: " << e.what() << "\n";
      return 1;
    }
  }

  if (!o.trace.empty()) {
    std::string why;
    if (!trace->write(o.trace, &why)) {
      std::cerr << "swarmbt simulate: cannot write " << o.trace << ": " << why << "\n";
      return 1;
    }
  }
  if (!o.replay.empty()) {
    bt::Diagnostics traceProblems;
    const auto parsed = viz::parseTrace(trace->text(), o.replay, traceProblems);
    std::string why;
    if (!parsed || !viz::writeReplay(*parsed, o.replay, &why)) {
      printDiagnostics(traceProblems);
      std::cerr << "swarmbt simulate: cannot write " << o.replay << (why.empty() ? "" : ": " + why) << "\n";
      return 1;
    }
  }
  if (!o.tree_log.empty()) {
    if (treeLogging.recorder->overCap()) {
      std::cerr << "swarmbt simulate: the tree log grew past its cap of " << o.tree_log_max_mb
                << " MB (--tree-log-max-mb, at most " << kTreeLogMaxMb
                << "): log fewer robots or a shorter run; " << o.tree_log_out << " was not written\n";
      return 1;
    }
    std::string why;
    if (!bt::writeFileAtomic(o.tree_log_out, treeLogging.recorder->bytes(), &why)) {
      std::cerr << "swarmbt simulate: cannot write " << o.tree_log_out << ": " << why << "\n";
      return 1;
    }
  }
  if (o.json)
    printJson(scenario, runs);
  else
    printText(scenario, runs);
  return flushStandardOutput() ? 0 : 1;
}

const bool kRegistered = registerCommand(
    {"simulate", "Run a swarm with the tree in the collective-transport simulator and print the fitness",
     [](CLI::App& sub) -> std::function<int()> {
       auto o = std::make_shared<SimulateOptions>();
       sub.add_option("TREE", o->tree, "Controller tree file (every robot runs it)")->required();
       sub.add_option("--scenario", o->scenario, "Scenario file (default: the thesis' evolution scenario)")
           ->check(CLI::ExistingFile);
       sub.add_option("--seed", o->seed, "Seed of the first run (default: the scenario's seed)")
           ->check(unsignedInteger());
       sub.add_option("--runs", o->runs, "Number of runs, with seeds S, S+1, ... (default 1)")
           ->check(integerIn(1, 1000000));
       sub.add_option("--threads", o->threads, "Threads (default 0: one per hardware thread)")
           ->check(integerIn(0, 1024));
       sub.add_flag("--json", o->json, "Print one JSON document instead of text");
       sub.add_option("--trace", o->trace, "Write the first run's trace (JSON Lines, docs/trace-format.md)");
       sub.add_option("--replay", o->replay, "Write the first run as a self-contained HTML replay page");
       sub.add_option("--trace-every", o->trace_every,
                      "With --trace or --replay: keep every K-th control step (and the last) (default 1)")
           ->check(integerIn(1, 1000000));
       sub.add_option("--tree-log", o->tree_log,
                      "ROBOTS: log every node status change of these robots' trees in the first run, with their "
                      "sensed entries and votes (comma-separated indices, e.g. 0,4, or all; docs/tree-logs.md)");
       sub.add_option("--tree-log-out", o->tree_log_out, "With --tree-log: the file the tree log is written to");
       sub.add_option("--tree-log-format", o->tree_log_format,
                      "With --tree-log: json (swarmbt's JSON Lines, default), groot1 (BehaviorTree.CPP 3's .fbl "
                      "for Groot 1's Log Replay) or groot2 (BehaviorTree.CPP 4's .btlog for Groot 2); the Groot "
                      "formats take one robot");
       sub.add_option("--tree-log-behaviours", o->tree_log_behaviours,
                      "With --tree-log or --tree-print: the nodes as `swarmbt groot --behaviours` shows them: leaf "
                      "(default), subtree or inline");
       sub.add_option("--tree-log-max-mb", o->tree_log_max_mb,
                      "With --tree-log: the log's size cap in MB (default 256, at most 512); a run whose log grows "
                      "past it is an error")
           ->check(integerIn(1, kTreeLogMaxMb));
       sub.add_option("--tree-print", o->tree_print,
                      "ROBOT: print the first run's node status changes of this robot's tree on stderr, one per "
                      "line: t=12.3 robot 4  Porter: RUNNING -> SUCCESS")
           ->check(integerIn(0, 1000000));
       sub.parse_complete_callback([o] {
         if (o->trace_every != 1 && o->trace.empty() && o->replay.empty())
           throw CLI::ValidationError("--trace-every", "needs --trace or --replay");
         if (!o->tree_log.empty() && o->tree_log_out.empty())
           throw CLI::ValidationError("--tree-log", "needs --tree-log-out FILE");
         if (o->tree_log.empty() && !o->tree_log_out.empty())
           throw CLI::ValidationError("--tree-log-out", "needs --tree-log ROBOTS");
         if (o->tree_log.empty() && (o->tree_log_format != "json" || o->tree_log_max_mb != kTreeLogDefaultMb))
           throw CLI::ValidationError("--tree-log-format/--tree-log-max-mb", "need --tree-log ROBOTS");
         if (o->tree_log.empty() && !o->tree_print && o->tree_log_behaviours != "leaf")
           throw CLI::ValidationError("--tree-log-behaviours", "needs --tree-log or --tree-print");
       });
       addLibraryOption(sub, o->libraries);
       sub.footer("Each run: the robots explore for the scenario's exploration time (not scored), then run TREE "
                  "for its controller time. Results do not depend on --threads.");
       return [o] {
         if (!launchedByMpi()) return runSimulate(*o, nullptr);
         return runAsMpiRank(
             "simulate", [o](MpiSession* mpi) { return runSimulate(*o, mpi); },
             [o](MpiSession* mpi) { return serveRuns(*o, mpi); },
             "swarmbt simulate: the MPI job was stopped (a rank died, or the launcher was interrupted)");
       };
     }});

}  // namespace
}  // namespace swarmbt::app
