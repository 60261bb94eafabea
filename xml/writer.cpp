#include "xml/writer.h"

#include <cstring>
#include <string_view>
#include <vector>

#include "nodes/manifest.h"
#include "xml/values.h"
#include "bt/xml_escape.h"

namespace swarmbt::xml {
namespace {

using tinyxml2::XMLElement;

/// N for an attribute named "argN" (N up to 4 digits), else -1.
long argIndex(std::string_view n) {
  if (n.size() < 4 || n.size() > 7 || n.substr(0, 3) != "arg") return -1;
  long k = 0;
  for (char c : n.substr(3)) {
    if (c < '0' || c > '9') return -1;
    k = 10 * k + (c - '0');
  }
  return k;
}

/// The argument types of a node, when known (primitive or behaviour).
std::vector<nodes::ArgType> argTypes(const XMLElement& e, const BehaviourLibrary& library) {
  std::vector<nodes::ArgType> types;
  if (const nodes::NodeSpec* spec = nodes::findNode(e.Name())) {
    for (const auto& a : spec->args) types.push_back(a.type);
  } else if (const Behaviour* b = library.find(e.Name())) {
    types = b->params;
  }
  return types;
}

/// Canonical text of one argument value: literals re-formatted, entries and placeholders kept.
std::string canonicalValue(const char* text, const nodes::ArgType* type) {
  std::string why;
  const auto parsed = parseArgText(text, &why);
  if (!parsed) return text;  // "$arg0" placeholders, or anything a reader would reject
  if (const auto* ref = std::get_if<EntryRef>(&*parsed)) return "{" + ref->name + "}";
  if (const auto* v = std::get_if<PolarLiteral>(&*parsed)) return formatPolar(*v);
  const double number = std::get<double>(*parsed);
  if (type && !nodes::info(*type).entry) return formatLiteral(*type, number);
  return isIntegerText(text) ? formatInteger(number) : formatReal(number);
}

void writeElement(const XMLElement& e, const BehaviourLibrary& library, int indent, std::string& out);

void writeChildren(const tinyxml2::XMLNode& parent, const BehaviourLibrary& library, int indent, std::string& out) {
  for (const tinyxml2::XMLNode* n = parent.FirstChild(); n; n = n->NextSibling()) {
    if (const XMLElement* c = n->ToElement()) {
      writeElement(*c, library, indent, out);
    } else if (const tinyxml2::XMLComment* comment = n->ToComment()) {
      out += std::string(2 * indent, ' ') + "<!--" + comment->Value() + "-->\n";
    }
  }
}

void writeElement(const XMLElement& e, const BehaviourLibrary& library, int indent, std::string& out) {
  const std::string pad(2 * indent, ' ');
  out += pad + "<" + e.Name();
  const bool isRoot = std::strcmp(e.Name(), "root") == 0;
  if (isRoot) {
    // BTCPP_format and main_tree_to_execute first, then the other attributes as they came.
    if (const char* f = e.Attribute("BTCPP_format")) out += bt::xmlAttribute("BTCPP_format", f);
    if (const char* m = e.Attribute("main_tree_to_execute")) out += bt::xmlAttribute("main_tree_to_execute", m);
    for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next())
      if (std::strcmp(a->Name(), "BTCPP_format") != 0 && std::strcmp(a->Name(), "main_tree_to_execute") != 0)
        out += bt::xmlAttribute(a->Name(), a->Value());
  } else {
    // name, ID, arg0..argN, then anything else in input order.
    if (const char* id = e.Attribute("ID")) out += bt::xmlAttribute("ID", id);
    if (const char* name = e.Attribute("name")) out += bt::xmlAttribute("name", name);
    const auto types = argTypes(e, library);
    std::size_t count = 0;  // arg0..arg(count-1) are present
    for (;; ++count) {
      const std::string key = "arg" + std::to_string(count);
      const char* v = e.Attribute(key.c_str());
      if (!v) break;
      out += bt::xmlAttribute(key, canonicalValue(v, count < types.size() ? &types[count] : nullptr));
    }
    for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
      const std::string_view n = a->Name();
      const bool written = n == "ID" || n == "name" || argIndex(n) < static_cast<long>(count);
      if (!written) out += bt::xmlAttribute(n, a->Value());
    }
  }
  bool hasChildren = false;
  for (const tinyxml2::XMLNode* n = e.FirstChild(); n; n = n->NextSibling())
    if (n->ToElement() || n->ToComment()) hasChildren = true;
  if (!hasChildren) {
    out += "/>\n";
    return;
  }
  out += ">\n";
  writeChildren(e, library, indent + 1, out);
  out += pad + "</" + e.Name() + ">\n";
}

}  // namespace

std::string writeCanonicalElement(const XMLElement& element, const BehaviourLibrary& library, int indent) {
  std::string out;
  writeElement(element, library, indent, out);
  return out;
}

std::string writeCanonical(const TreeDocument& document, const BehaviourLibrary& library) {
  std::string out;
  const tinyxml2::XMLDocument& dom = document.dom();
  for (const tinyxml2::XMLNode* n = dom.FirstChild(); n; n = n->NextSibling()) {
    if (const tinyxml2::XMLDeclaration* d = n->ToDeclaration()) {
      out += std::string("<?") + d->Value() + "?>\n";
    } else if (const tinyxml2::XMLComment* c = n->ToComment()) {
      out += std::string("<!--") + c->Value() + "-->\n";
    } else if (const XMLElement* e = n->ToElement()) {
      if (std::strcmp(e->Name(), "root") == 0 && !e->Attribute("main_tree_to_execute")) {
        // Always say which tree runs.
        tinyxml2::XMLDocument scratch;
        XMLElement* copy = e->DeepClone(&scratch)->ToElement();
        copy->SetAttribute("main_tree_to_execute", document.mainTreeId().c_str());
        writeElement(*copy, library, 0, out);
      } else {
        writeElement(*e, library, 0, out);
      }
    }
  }
  return out;
}

}  // namespace swarmbt::xml
