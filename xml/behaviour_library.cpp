#include "xml/behaviour_library.h"

#include <cstring>

#include "bt/diagnostic_cap.h"
#include "bt/file_io.h"
#include "bt/limits.h"
#include "nodes/shipped_behaviours.h"
#include "xml/builder.h"
#include "xml/element_path.h"
#include "xml/inlined_size.h"
#include "xml/xml_errors.h"

namespace swarmbt::xml {

int placeholderIndex(const char* text) {
  if (text[0] != '$' || std::strncmp(text + 1, "arg", 3) != 0 || text[4] == '\0') return -1;
  int k = 0;
  for (const char* p = text + 4; *p; ++p) {
    if (*p < '0' || *p > '9' || k > 100000) return -1;
    k = 10 * k + (*p - '0');
  }
  return k;
}

std::string substitutePlaceholder(const char* text, const std::vector<std::string>* args) {
  const int k = args ? placeholderIndex(text) : -1;
  return (k >= 0 && static_cast<std::size_t>(k) < args->size()) ? (*args)[static_cast<std::size_t>(k)] : text;
}

namespace {
/// Whether a tree can use `name` as an element: [A-Za-z_][A-Za-z0-9_.-]*.
bool isElementName(const std::string& name) {
  auto letter = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (name.empty() || !letter(name[0])) return false;
  for (char c : name)
    if (!(letter(c) || (c >= '0' && c <= '9') || c == '-' || c == '.')) return false;
  return true;
}
}  // namespace

BehaviourLibrary::BehaviourLibrary() = default;
BehaviourLibrary::BehaviourLibrary(BehaviourLibrary&&) noexcept = default;
BehaviourLibrary& BehaviourLibrary::operator=(BehaviourLibrary&&) noexcept = default;
BehaviourLibrary::~BehaviourLibrary() = default;

BehaviourLibrary BehaviourLibrary::shipped() {
  BehaviourLibrary library;
  bt::Diagnostics ignored;  // the shipped file is checked by a unit test
  library.load(nodes::shippedBehavioursXml(), std::string(nodes::kShippedBehavioursName), ignored);
  return library;
}

const Behaviour* BehaviourLibrary::find(std::string_view name) const {
  const auto it = index_.find(std::string(name));
  return it == index_.end() ? nullptr : it->second;
}

bool BehaviourLibrary::loadFile(const std::string& path, bt::Diagnostics& out) {
  std::string why;
  const auto text = bt::readTextFile(path, &why);
  if (!text) {
    out.push_back({path, 0, "", "cannot read the behaviour library: " + why});
    return false;
  }
  return load(*text, path, out);
}

bool BehaviourLibrary::load(std::string_view text, const std::string& file, bt::Diagnostics& out) {
  if (int line = 0; !prescanProblem(text, line).empty()) {
    out.push_back({file, line, "", prescanProblem(text, line)});
    return false;
  }
  auto doc = std::make_unique<tinyxml2::XMLDocument>(true, tinyxml2::COLLAPSE_WHITESPACE);
  if (doc->Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    out.push_back({file, doc->ErrorLineNum(), "", describeXmlError(*doc)});
    return false;
  }
  const std::size_t before = out.size();
  bt::DiagnosticCap cap(out);
  auto report = [&](const tinyxml2::XMLElement& e, std::string message) {
    if (cap.full()) return cap.drop();
    cap.add({file, e.GetLineNum(), elementPath(e), std::move(message)});
  };
  auto failed = [&] {
    cap.finish(file);
    return false;
  };
  const tinyxml2::XMLElement* root = doc->RootElement();
  if (!root) {  // only comments or a declaration
    out.push_back(
        {file, 0, "", "no element in the file: a behaviour library is a <root> of <BehaviorTree ID=...> elements"});
    return false;
  }
  if (std::strcmp(root->Name(), "root") != 0) {
    report(*root, "a behaviour library is a <root> of <BehaviorTree ID=...> elements");
    return false;
  }
  std::vector<Behaviour> added;
  std::unordered_map<std::string, std::size_t> addedIndex;
  std::size_t trees = 0;
  for (const tinyxml2::XMLElement* t = root->FirstChildElement(); t; t = t->NextSiblingElement()) {
    if (std::strcmp(t->Name(), "BehaviorTree") != 0) {
      report(*t, "unexpected element <" + bt::quoted(t->Name()) + "> in a behaviour library");
      continue;
    }
    if (++trees > bt::limits().max_trees) {
      report(*t, "more than " + std::to_string(bt::limits().max_trees) +
                     " behaviours in one file (--max-trees raises the limit)");
      return failed();
    }
    Behaviour b;
    b.file = file;
    b.line = t->GetLineNum();
    const char* id = t->Attribute("ID");
    if (!id || !*id) {
      report(*t, "a behaviour needs an ID");
      continue;
    }
    b.name = id;
    if (!isElementName(b.name)) {  // found by fuzz_library: a behaviour no tree could ever use
      report(*t, "a behaviour's ID is its element name in trees: letters, digits, '_', '-' and '.', starting with a "
                 "letter or '_', got \"" + bt::quoted(b.name) + "\"");
      continue;
    }
    if (nodes::findNode(b.name) || b.name == "SubTree") {
      report(*t, "behaviour " + bt::quoted(b.name) + " has the name of a primitive node");
      continue;
    }
    // Names the tree reader gives a meaning of its own (explicit syntax, Groot's forms): a
    // behaviour so named could never be called.
    for (const char* reserved : {"SubTreePlus", "Action", "Condition", "Control", "Decorator",
                                 "BehaviorTree", "root", "TreeNodesModel", "Parallel", "ParallelAll"})
      if (b.name == reserved) {
        report(*t, "behaviour " + bt::quoted(b.name) + " has a name the tree reader reserves");
        b.name.clear();
      }
    if (b.name.empty()) continue;
    const Behaviour* earlier = find(b.name);
    if (const auto it = addedIndex.find(b.name); it != addedIndex.end()) earlier = &added[it->second];
    if (earlier) {
      report(*t, "behaviour " + bt::quoted(b.name) + " is already defined at " + earlier->file + ":" + std::to_string(earlier->line));
      continue;
    }
    const char* kind = t->Attribute("kind");
    if (!kind || std::strcmp(kind, "Action") == 0) {
      b.kind = nodes::NodeKind::Action;
    } else if (std::strcmp(kind, "Condition") == 0) {
      b.kind = nodes::NodeKind::Condition;
    } else {
      report(*t, "kind must be Action or Condition, got \"" + bt::quoted(kind) + "\"");
    }
    if (const char* gp = t->Attribute("gp")) {
      if (std::strcmp(gp, "never") == 0) b.gp = GpUse::Never;
      else if (std::strcmp(gp, "optional") == 0) b.gp = GpUse::Optional;
      else report(*t, "gp must be \"never\" or \"optional\", got \"" + bt::quoted(gp) + "\"");
    }
    if (const char* d = t->Attribute("description")) b.description = d;
    for (std::size_t i = 0;; ++i) {
      const char* spec = t->Attribute(("arg" + std::to_string(i)).c_str());
      if (!spec) break;
      std::string s = spec;
      const auto colon = s.find(':');
      const std::string code = s.substr(0, colon);
      const auto type = nodes::argTypeFromCode(code);
      if (!type || nodes::info(*type).entry) {
        report(*t, "arg" + std::to_string(i) + " must start with a literal type (i8, angle8, fx53, f32, f5, n100), got \"" +
                       bt::quoted(code) + "\"");
        break;
      }
      b.params.push_back(*type);
      std::string description = colon == std::string::npos ? "" : s.substr(colon + 1);
      while (!description.empty() && description.front() == ' ') description.erase(0, 1);
      b.param_descriptions.push_back(description);
    }
    // arg0..arg(declared-1) are declared (a bad type code among them is reported above, once);
    // any other attribute, "arg01" or "arg99999999999999999999" too, is unknown.
    std::size_t declared = 0;
    while (t->Attribute(("arg" + std::to_string(declared)).c_str())) ++declared;
    auto isDeclaredArg = [&](const std::string& n) {  // "argK", K < declared, no leading zero
      if (n.size() < 4 || n.compare(0, 3, "arg") != 0 || (n[3] == '0' && n.size() > 4) || n.size() > 12) return false;
      std::size_t k = 0;
      for (std::size_t i = 3; i < n.size(); ++i) {
        if (n[i] < '0' || n[i] > '9') return false;
        k = 10 * k + static_cast<std::size_t>(n[i] - '0');
      }
      return k < declared;
    };
    for (const tinyxml2::XMLAttribute* a = t->FirstAttribute(); a; a = a->Next()) {
      const std::string n = a->Name();
      const bool known = n == "ID" || n == "kind" || n == "gp" || n == "description" || isDeclaredArg(n);
      if (!known) report(*t, "unknown attribute " + bt::quoted(n) + " on a behaviour");
    }
    int children = 0;
    for (const tinyxml2::XMLElement* c = t->FirstChildElement(); c; c = c->NextSiblingElement()) ++children;
    if (children != 1) {
      report(*t, "behaviour " + bt::quoted(b.name) + " must have exactly one child (its body), has " + std::to_string(children));
      continue;
    }
    b.body = t->FirstChildElement();
    addedIndex.emplace(b.name, added.size());
    added.push_back(std::move(b));
  }
  if (out.size() != before) return failed();
  // Bodies may use behaviours of this file, so they are checked with all of them known.
  const std::size_t old = behaviours_.size();
  for (Behaviour& b : added) {
    behaviours_.push_back(std::move(b));
    index_.emplace(behaviours_.back().name, &behaviours_.back());
  }
  auto rollBack = [&] {
    for (std::size_t i = old; i < behaviours_.size(); ++i) index_.erase(behaviours_[i].name);
    behaviours_.resize(old);
    return failed();
  };
  // A body is checked only if its size once inlined is within the limits: a file in which each
  // behaviour uses the next twice is one diagnostic, not 2^depth steps.
  InlinedSizes sizes(*this);
  for (std::size_t i = old; i < behaviours_.size(); ++i) {
    const Behaviour& b = behaviours_[i];
    if (const auto problem = inlinedSizeProblem(sizes.ofBehaviour(b), "behaviour " + bt::quoted(b.name)))
      report(*b.body->Parent()->ToElement(), *problem);
  }
  if (out.size() != before) return rollBack();
  for (std::size_t i = old; i < behaviours_.size(); ++i) checkBehaviourBody(behaviours_[i], *this, cap);
  if (out.size() != before || cap.problems() != 0) return rollBack();
  documents_.push_back(std::move(doc));
  return true;
}

}  // namespace swarmbt::xml
