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

namespace {

/// Reads the fuzz bytes one at a time; past their end every read is 0.
class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}
  unsigned next() { return at_ < bytes_.size() ? static_cast<unsigned char>(bytes_[at_++]) : 0u; }
  /// A value in [lo, hi] in steps of (hi - lo) / 255.
  double within(double lo, double hi) { return lo + (hi - lo) * next() / 255.0; }
  bool done() const { return at_ >= bytes_.size(); }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
};

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

}  // namespace

std::string generatorScenario(std::string_view bytes) {
  // Every byte is read into a variable of its own, in order: the operands of one expression
  // could be evaluated in any order.
  ByteReader in(bytes);
  const double half = in.within(2.5, 20.0);  // a square arena of 5..40 m
  const unsigned seed = in.next();
  std::string text = "<Scenario seed=\"" + std::to_string(seed) + "\">\n  <Arena width=\"" + number(2 * half) +
                     "\" height=\"" + number(2 * half) + "\"/>\n  <Robots count=\"4\" xmin=\"" + number(half - 1.5) +
                     "\" xmax=\"" + number(half - 0.5) + "\" ymin=\"-1\" ymax=\"1\"/>\n  <Times explore=\"0\" control=\"1\"/>\n";
  for (int element = 0; element < 4 && !in.done(); ++element) {
    // Porter counts: one of 2..8, or a list of two or three of them.
    std::string porters = std::to_string(2 + in.next() % 7);
    for (unsigned more = in.next() % 3; more > 0; --more) porters += "," + std::to_string(2 + in.next() % 7);
    // A region of the arena's west part, at least 0.5 m a side.
    const double x0 = in.within(-half, half - 3);
    const double y0 = in.within(-half, half - 0.5);
    const double x1 = std::min(half - 2.0, x0 + in.within(0.5, 2 * half));
    const double y1 = std::min(half, y0 + in.within(0.5, 2 * half));
    const std::string region = " xmin=\"" + number(x0) + "\" xmax=\"" + number(std::max(x1, x0 + 0.5)) + "\" ymin=\"" +
                               number(y0) + "\" ymax=\"" + number(std::max(y1, y0 + 0.5)) + "\"";
    if (in.next() % 2 == 0) {
      const unsigned columns = 1 + in.next() % 6;
      const unsigned rows = 1 + in.next() % 6;
      const double angle = in.within(-3.2, 3.2);
      text += "  <LoadGrid porters=\"" + porters + "\" columns=\"" + std::to_string(columns) + "\" rows=\"" +
              std::to_string(rows) + "\"" + region + " angle=\"" + number(angle) + "\"/>\n";
    } else {
      const unsigned count = 1 + in.next() % 12;
      const bool random = in.next() % 2 != 0;
      const double angle = in.within(-3.2, 3.2);
      const double gap = in.within(0, 1);
      const unsigned scatterSeed = in.next();
      text += "  <LoadScatter porters=\"" + porters + "\" count=\"" + std::to_string(count) + "\"" + region + " angle=\"" +
              (random ? std::string("random") : number(angle)) + "\" gap=\"" + number(gap) + "\" seed=\"" +
              std::to_string(scatterSeed) + "\"/>\n";
    }
  }
  return text + "</Scenario>\n";
}

Failure checkGeneratorInput(std::string_view bytes) {
  const std::string text = generatorScenario(bytes);
  if (auto f = checkScenarioInput(text)) return *f + "\n--- scenario:\n" + text;
  bt::Diagnostics out;
  const auto s = sim::readScenarioText(text, "generated.xml", out);
  if (!s) return std::nullopt;
  // Each element made the loads it asked for: a grid C x R, a scatter N.
  std::size_t asked = 0;
  for (std::size_t at = text.find("columns=\""); at != std::string::npos; at = text.find("columns=\"", at + 1)) {
    const std::size_t rows = text.find("rows=\"", at);
    asked += std::stoul(text.substr(at + 9)) * std::stoul(text.substr(rows + 6));
  }
  for (std::size_t at = text.find("count=\"", text.find("<Load")); at != std::string::npos; at = text.find("count=\"", at + 1))
    asked += std::stoul(text.substr(at + 7));
  if (s->loads.size() != asked)
    return "a generated scenario holds " + std::to_string(s->loads.size()) + " loads, not the " + std::to_string(asked) +
           " asked for:\n" + text;
  return std::nullopt;
}

}  // namespace swarmbt::fuzz
