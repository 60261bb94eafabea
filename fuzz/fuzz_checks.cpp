#include "fuzz/fuzz_checks.h"

#include "bt/limits.h"
#include "gp/config.h"
#include "sim/scenario.h"
#include "viz/scene_svg.h"
#include "viz/trace.h"
#include "xml/behaviour_library.h"
#include "xml/builder.h"
#include "xml/expand.h"
#include "xml/tree_document.h"
#include "xml/writer.h"

namespace swarmbt::fuzz {
namespace {

const xml::BehaviourLibrary& shipped() {
  static const xml::BehaviourLibrary library = xml::BehaviourLibrary::shipped();
  return library;
}

std::string firstProblem(const bt::Diagnostics& d) { return d.empty() ? "(no diagnostic)" : d.front().format(); }

/// Every diagnostic line stays short whatever the input: each input value in it is quoted by
/// bt::quoted, and an element path keeps 11 of its steps (docs/reliability.md).
Failure shortLines(const bt::Diagnostics& diagnostics) {
  for (const bt::Diagnostic& d : diagnostics) {
    const std::string line = d.format();
    if (line.size() > d.file.size() + kLongestDiagnostic)
      return "a diagnostic line of " + std::to_string(line.size()) + " bytes: " + line.substr(0, 300) + "...";
  }
  return std::nullopt;
}

/// The properties of a document that read without a diagnostic.
Failure checkDocument(const xml::TreeDocument& doc, const xml::BehaviourLibrary& library) {
  bt::Diagnostics out;
  auto tree = xml::buildTree(doc, library, 1, out);
  if (!tree || !out.empty()) return "a tree that checks does not build: " + firstProblem(out);
  for (int k = 0; k < 3; ++k) tree->tick();

  const std::string once = xml::writeCanonical(doc, library);
  const auto again = xml::readTreeText(once, "fmt.xml", library, out);
  if (!again) return "the canonical text does not read back: " + firstProblem(out) + "\n" + once;
  const std::string twice = xml::writeCanonical(*again, library);
  if (twice != once) return "fmt of fmt is not fmt:\n" + once + "---\n" + twice;

  const std::string expanded = xml::writeCanonical(xml::expandDocument(doc, library), library);
  if (!xml::readTreeText(expanded, "expanded.xml", library, out))
    return "the expansion does not read back: " + firstProblem(out) + "\n" + expanded;
  return std::nullopt;
}

}  // namespace

void setFuzzLimits() {
  bt::Limits limits;
  limits.max_nodes = 5000;
  bt::setLimits(limits);
}

Failure checkTreeInput(std::string_view text) {
  bt::Diagnostics out;
  const auto doc = xml::readTreeText(text, "fuzz.xml", shipped(), out);
  if (auto f = shortLines(out)) return f;
  if (doc.has_value() != out.empty()) return "a document and diagnostics disagree: " + firstProblem(out);
  if (out.size() > bt::limits().max_diagnostics + 1) return "more diagnostics than the limit";
  return doc ? checkDocument(*doc, shipped()) : std::nullopt;
}

Failure checkLibraryInput(std::string_view text) {
  xml::BehaviourLibrary library = xml::BehaviourLibrary::shipped();
  const std::size_t before = library.all().size();
  bt::Diagnostics out;
  const bool loaded = library.load(text, "fuzz-library.xml", out);
  if (auto f = shortLines(out)) return f;
  if (loaded != out.empty()) return "load() and its diagnostics disagree: " + firstProblem(out);
  if (!loaded) return library.all().size() == before ? std::nullopt : Failure("a failed load added behaviours");
  // Every new behaviour, called with the sample arguments its body was checked with, builds.
  for (std::size_t i = before; i < library.all().size(); ++i) {
    const xml::Behaviour& b = library.all()[i];
    std::string call = "<BehaviorTree><" + b.name;
    for (std::size_t k = 0; k < b.params.size(); ++k) {
      const nodes::ArgType t = b.params[k];
      call += " arg" + std::to_string(k) + "=\"" +
              (t == nodes::ArgType::N100 ? "1" : nodes::info(t).integer ? "0" : "0.000") + "\"";
    }
    call += "/></BehaviorTree>";
    const auto doc = xml::readTreeText(call, "call.xml", library, out);
    if (!doc) return "a loaded behaviour cannot be used: " + firstProblem(out);
    if (auto f = checkDocument(*doc, library)) return f;
  }
  return std::nullopt;
}

Failure checkScenarioInput(std::string_view text) {
  bt::Diagnostics out;
  const auto s = sim::readScenarioText(text, "fuzz-scenario.xml", out);
  if (auto f = shortLines(out)) return f;
  if (s.has_value() != out.empty()) return "a scenario and diagnostics disagree: " + firstProblem(out);
  if (!s) return std::nullopt;
  const std::string once = sim::writeScenarioText(*s);
  const auto back = sim::readScenarioText(once, "written.xml", out);
  if (!back) return "a written scenario does not read back: " + firstProblem(out) + "\n" + once;
  if (sim::writeScenarioText(*back) != once) return "a scenario does not survive writing and reading:\n" + once;
  return std::nullopt;
}

Failure checkConfigInput(std::string_view text) {
  bt::Diagnostics out;
  const auto c = gp::readConfigText(text, "fuzz-config.xml", "", out);
  if (auto f = shortLines(out)) return f;
  if (c.has_value() != out.empty()) return "a configuration and diagnostics disagree: " + firstProblem(out);
  if (!c) return std::nullopt;
  const std::string once = gp::writeConfigText(*c, shipped());
  const auto back = gp::readConfigText(once, "written.xml", "", out);
  if (!back) return "a written configuration does not read back: " + firstProblem(out) + "\n" + once;
  if (gp::writeConfigText(*back, shipped()) != once)
    return "a configuration does not survive writing and reading:\n" + once;
  return std::nullopt;
}

Failure checkTraceInput(std::string_view text) {
  bt::Diagnostics out;
  const auto t = viz::parseTrace(text, "fuzz.jsonl", out);
  if (auto f = shortLines(out)) return f;
  if (t.has_value() != out.empty()) return "a trace and diagnostics disagree: " + firstProblem(out);
  if (t && t->steps.empty()) return "a trace without steps was accepted";
  // Every accepted trace can be drawn: its first and last step (a hang or a crash here is
  // what `snapshot` and `replay` would do).
  if (t) {
    const std::string first = viz::sceneSvg(*t, 0, true);
    const std::string last = viz::sceneSvg(*t, t->steps.size() - 1, true);
    if (first.empty() || last.empty()) return "an accepted trace draws an empty scene";
  }
  return std::nullopt;
}

}  // namespace swarmbt::fuzz
