#include "gp/stored_individual.h"

#include <cstring>
#include <string_view>

#include <tinyxml2.h>

#include "bt/file_io.h"
#include "bt/limits.h"
#include "gp/frame.h"
#include "xml/builder.h"
#include "xml/writer.h"
#include "xml/xml_errors.h"

namespace swarmbt::gp {

using tinyxml2::XMLElement;

namespace {

bool isStoreRoot(const XMLElement& root) {
  return std::strcmp(root.Name(), "population") == 0 || std::strcmp(root.Name(), "evolution_state") == 0;
}

std::string attributeText(const XMLElement& e, const char* name) {
  const char* value = e.Attribute(name);
  return value ? value : "";
}

}  // namespace

std::optional<StoredIndividual> readStoredIndividual(const std::string& file, int index,
                                                     const xml::BehaviourLibrary& library, bt::Diagnostics& out) {
  auto fail = [&](int line, std::string path, std::string message) {
    out.push_back({file, line, std::move(path), std::move(message)});
    return std::nullopt;
  };
  std::string why;
  const auto text = bt::readTextFile(file, &why);
  if (!text) return fail(0, "", why);
  if (int line = 0; !xml::prescanProblem(*text, line).empty()) return fail(line, "", xml::prescanProblem(*text, line));
  tinyxml2::XMLDocument doc(true, tinyxml2::COLLAPSE_WHITESPACE);
  if (doc.Parse(text->data(), text->size()) != tinyxml2::XML_SUCCESS)
    return fail(doc.ErrorLineNum(), "", xml::describeXmlError(doc));
  const XMLElement* root = doc.RootElement();
  if (!root) return fail(0, "", "no element: not a population file (population/gen-NNNN.xml) or a state.xml");
  if (!isStoreRoot(*root))
    return fail(root->GetLineNum(), "/" + std::string(root->Name()),
                "not a population file (population/gen-NNNN.xml) or a state.xml: its root is <" +
                    bt::quoted(root->Name()) + ">, not <population> or <evolution_state>");
  int count = 0;
  int lowest = 0, highest = 0;
  for (const XMLElement* e = root->FirstChildElement("individual"); e; e = e->NextSiblingElement("individual")) {
    const int i = e->IntAttribute("index", -1);
    if (count == 0 || i < lowest) lowest = i;
    if (count == 0 || i > highest) highest = i;
    ++count;
    if (i != index) continue;
    const std::string path = "/" + std::string(root->Name()) + "/individual[index=" + std::to_string(index) + "]";
    const XMLElement* top = e->FirstChildElement();
    if (!top) return fail(e->GetLineNum(), path, "the individual holds no tree");
    if (top->NextSiblingElement())
      return fail(top->NextSiblingElement()->GetLineNum(), path, "the individual holds more than one tree");
    if (!xml::checkElement(*top, library, out, file)) return std::nullopt;
    StoredIndividual stored;
    stored.file = file;
    stored.line = e->GetLineNum();
    stored.generation = root->IntAttribute("generation", -1);
    stored.index = index;
    stored.origin = attributeText(*e, "origin");
    stored.fitness = attributeText(*e, "fitness");
    stored.normalised = attributeText(*e, "normalised");
    stored.genome = Genome(*top);
    return stored;
  }
  const std::string held = count == 0 ? "it holds no individual"
                                      : "it holds " + std::to_string(count) + " individuals, indices " +
                                            std::to_string(lowest) + ".." + std::to_string(highest);
  return fail(root->GetLineNum(), "/" + std::string(root->Name()),
              "no individual with index " + std::to_string(index) + ": " + held);
}

std::string storedIndividualXml(const StoredIndividual& individual, const xml::BehaviourLibrary& library) {
  xml::TreeDocument doc = framedDocument(individual.genome);
  std::string note = " swarmbt extract: individual " + std::to_string(individual.index);
  if (individual.generation >= 0) note += " of generation " + std::to_string(individual.generation);
  note += " (" + individual.file + ")";
  if (!individual.origin.empty()) note += ", origin " + individual.origin;
  if (!individual.fitness.empty()) note += ", mean fitness " + individual.fitness;
  if (!individual.normalised.empty()) note += " (normalised " + individual.normalised + ")";
  note += " over the generation's evaluations, in the frame ReactiveFallback(Avoidance, evolved) ";
  // A comment may not hold "--" (a file name or an origin could).
  for (std::size_t at = note.find("--"); at != std::string::npos; at = note.find("--", at)) note.replace(at, 2, "-_");
  doc.dom().InsertFirstChild(doc.dom().NewComment(note.c_str()));
  return xml::writeCanonical(doc, library);
}

}  // namespace swarmbt::gp
