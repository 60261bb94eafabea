#include "xml/tree_document.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <set>
#include <unordered_map>

#include "bt/diagnostic_cap.h"
#include "bt/file_io.h"
#include "bt/limits.h"
#include "bt/trim.h"
#include "xml/suggestion.h"
#include "nodes/manifest.h"
#include "xml/builder.h"
#include "xml/element_path.h"
#include "xml/inlined_size.h"
#include "xml/reading_options.h"
#include "xml/tree_index.h"
#include "xml/xml_errors.h"

namespace swarmbt::xml {
namespace {

using tinyxml2::XMLElement;

bool is(const XMLElement& e, const char* name) { return std::strcmp(e.Name(), name) == 0; }

/// Rewrites one element, in place, from any accepted input form to compact syntax.
class Normaliser {
 public:
  Normaliser(const std::string& file, const BehaviourLibrary& library, bt::DiagnosticCap& out)
      : file_(file), library_(library), out_(out) {}

  /// Recursion depth: the element depth, at most TINYXML2_MAX_ELEMENT_DEPTH in a parsed file.
  void element(XMLElement& e) {
    textInside(e);
    const std::string tag = e.Name();
    if (tag == "Action" || tag == "Condition" || tag == "Control" || tag == "Decorator") explicitForm(e, tag);
    if (is(e, "SubTreePlus")) e.SetName("SubTree");
    if (is(e, "SubTree")) {
      e.DeleteAttribute("__shared_blackboard");  // written by `swarmbt groot` (SPEC §14)
      e.DeleteAttribute("__autoremap");          // on SubTreePlus
      e.DeleteAttribute("_autoremap");
    }
    if (is(e, "Repeat") && e.Attribute("num_cycles")) {
      // BehaviorTree.CPP's own Repeat: it ticks its child again within the same tick until n
      // successes, where the thesis' Repeat completes its child at most once per tick.
      report(e, "<Repeat num_cycles> is BehaviorTree.CPP's Repeat, which counts differently (it ticks its child up "
                "to num_cycles times within one tick); for the thesis' Repeat, one child completion per tick, "
                "write <Repeat arg0=\"N\"> or <Repeati arg0=\"N\">");
    }
    if (is(e, "Repeati")) {
      e.SetName("Repeat");
      if (e.Attribute("num_cycles") && !e.Attribute("arg0")) {  // Repeati is the thesis' node whatever its port
        e.SetAttribute("arg0", e.Attribute("num_cycles"));
        e.DeleteAttribute("num_cycles");
      }
    }
    // Groot adds name="ID" to every node and may add its own bookkeeping attributes.
    if (const char* n = e.Attribute("name"); n && (std::strcmp(n, e.Name()) == 0 || grootName(e) == n))
      e.DeleteAttribute("name");
    e.DeleteAttribute("_uid");
    e.DeleteAttribute("_fullpath");
    for (XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) element(*c);
  }

 private:
  std::string grootName(const XMLElement& e) const {
    const nodes::NodeSpec* spec = nodes::findNode(e.Name());
    return spec ? std::string(spec->groot_name) : std::string(e.Name());
  }

  void explicitForm(XMLElement& e, const std::string& tag) {
    const char* id = e.Attribute("ID");
    if (!id || !*id) {
      report(e, "<" + tag + "> needs an ID naming the node");
      return;
    }
    const std::string name = id;
    // The category must match: a leaf as Action/Condition, a control node as Control, ...
    std::string expected;
    if (const nodes::NodeSpec* spec = nodes::findNode(name)) {
      expected = spec->leaf() ? "Action or Condition" : std::string(nodes::toString(spec->kind));
    } else if (library_.find(name)) {
      expected = "Action or Condition";
    }
    const bool leafTag = tag == "Action" || tag == "Condition";
    if (!expected.empty() && (leafTag ? expected != "Action or Condition" : expected != tag)) {
      report(e, "<" + tag + " ID=\"" + bt::quoted(name) + "\">: " + bt::quoted(name) + " is a" + (expected[0] == 'A' ? "n " : " ") + expected +
                    " node");
    }
    e.SetName(name.c_str());
    e.DeleteAttribute("ID");
  }


 public:
  /// Text or CDATA in a node would be dropped without a word: it is an error.
  void textInside(const XMLElement& e) {
    if (out_.full()) return;
    for (const tinyxml2::XMLNode* n = e.FirstChild(); n; n = n->NextSibling())
      if (const tinyxml2::XMLText* t = n->ToText();
          t && (t->CData() || std::string_view(t->Value()).find_first_not_of(" \t\r\n") != std::string_view::npos)) {
        report(e, std::string(t->CData() ? "CDATA" : "text") + " \"" + bt::quoted(t->Value()) + "\" inside <" +
                      bt::quoted(e.Name()) + ">: a node has attributes and child elements only");
        return;
      }
  }

 private:
  void report(const XMLElement& e, std::string message) {
    if (out_.full()) return out_.drop();
    out_.add({file_, e.GetLineNum(), elementPath(e), std::move(message)});
  }

  const std::string& file_;
  const BehaviourLibrary& library_;
  bt::DiagnosticCap& out_;
};

/// Tree IDs reached from a tree through SubTree elements.
void subtreeRefs(const XMLElement& e, std::vector<const XMLElement*>& refs) {
  if (is(e, "SubTree")) refs.push_back(&e);
  for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) subtreeRefs(*c, refs);
}

}  // namespace

TreeDocument::TreeDocument() : dom_(std::make_unique<tinyxml2::XMLDocument>(true, tinyxml2::COLLAPSE_WHITESPACE)) {}
TreeDocument::TreeDocument(TreeDocument&&) noexcept = default;
TreeDocument& TreeDocument::operator=(TreeDocument&&) noexcept = default;
TreeDocument::~TreeDocument() = default;

tinyxml2::XMLElement* TreeDocument::rootElement() { return dom_->RootElement(); }
const tinyxml2::XMLElement* TreeDocument::rootElement() const { return dom_->RootElement(); }

std::vector<std::string> TreeDocument::treeIds() const {
  std::vector<std::string> ids;
  if (const XMLElement* root = rootElement())
    for (const XMLElement* t = root->FirstChildElement("BehaviorTree"); t; t = t->NextSiblingElement("BehaviorTree"))
      ids.emplace_back(t->Attribute("ID") ? t->Attribute("ID") : "");
  return ids;
}

const XMLElement* TreeDocument::tree(std::string_view id) const {
  if (const XMLElement* root = rootElement())
    for (const XMLElement* t = root->FirstChildElement("BehaviorTree"); t; t = t->NextSiblingElement("BehaviorTree"))
      if (const char* tid = t->Attribute("ID"); tid && id == tid) return t;
  return nullptr;
}
XMLElement* TreeDocument::tree(std::string_view id) {
  return const_cast<XMLElement*>(static_cast<const TreeDocument*>(this)->tree(id));
}
const XMLElement* TreeDocument::mainBody() const {
  const XMLElement* t = tree(main_);
  return t ? t->FirstChildElement() : nullptr;
}
XMLElement* TreeDocument::mainBody() {
  return const_cast<XMLElement*>(static_cast<const TreeDocument*>(this)->mainBody());
}

TreeDocument TreeDocument::fromElement(const XMLElement& body, std::string file) {
  TreeDocument d;
  d.file_ = std::move(file);
  d.main_ = "MainTree";
  XMLElement* root = d.dom_->NewElement("root");
  root->SetAttribute("main_tree_to_execute", "MainTree");
  d.dom_->InsertEndChild(root);
  XMLElement* tree = d.dom_->NewElement("BehaviorTree");
  tree->SetAttribute("ID", "MainTree");
  root->InsertEndChild(tree);
  tree->InsertEndChild(body.DeepClone(d.dom_.get()));
  return d;
}

std::optional<TreeDocument> readTreeFile(const std::string& path, const BehaviourLibrary& library,
                                         bt::Diagnostics& out) {
  std::string why;
  const auto text = bt::readTextFile(path, &why);
  if (!text) {
    out.push_back({path, 0, "", "cannot read the file: " + why});
    return std::nullopt;
  }
  return readTreeText(*text, path, library, out, {}, readingOptions().main_tree);
}

std::optional<TreeDocument> readTreeText(std::string_view text, const std::string& file,
                                         const BehaviourLibrary& library, bt::Diagnostics& out) {
  return readTreeText(text, file, library, out, {});
}

namespace {

/// The main tree of a file without main_tree_to_execute (Groot 2 drops it when it saves several
/// trees): the one tree that no SubTree of the file names, if exactly one is.
std::optional<std::string> unusedTree(const std::vector<XMLElement*>& trees) {
  std::set<std::string> used;
  std::vector<const XMLElement*> stack(trees.begin(), trees.end());
  while (!stack.empty()) {
    const XMLElement* e = stack.back();
    stack.pop_back();
    if ((std::strcmp(e->Name(), "SubTree") == 0 || std::strcmp(e->Name(), "SubTreePlus") == 0) && e->Attribute("ID"))
      used.insert(e->Attribute("ID"));
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) stack.push_back(c);
  }
  std::optional<std::string> found;
  for (const XMLElement* t : trees) {
    const char* id = t->Attribute("ID");
    if (!id || used.count(id)) continue;
    if (found) return std::nullopt;  // two candidates
    found = id;
  }
  return found;
}

}  // namespace

std::optional<TreeDocument> readTreeText(std::string_view text, const std::string& file,
                                         const BehaviourLibrary& library, bt::Diagnostics& out,
                                         const std::function<void(TreeDocument&)>& beforeChecking,
                                         const std::string& mainTree) {
  TreeDocument doc;
  doc.file_ = file;
  if (int line = 0; !prescanProblem(text, line).empty()) {
    out.push_back({file, line, "", prescanProblem(text, line)});
    return std::nullopt;
  }
  tinyxml2::XMLDocument& dom = *doc.dom_;
  if (dom.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    out.push_back({file, dom.ErrorID() == tinyxml2::XML_ERROR_EMPTY_DOCUMENT ? 0 : dom.ErrorLineNum(), "",
                   describeXmlError(dom)});
    return std::nullopt;
  }
  const std::size_t before = out.size();
  bt::DiagnosticCap cap(out);
  auto report = [&](const XMLElement& e, std::string message) {
    if (cap.full()) return cap.drop();
    cap.add({file, e.GetLineNum(), elementPath(e), std::move(message)});
  };
  auto failed = [&]() -> std::optional<TreeDocument> {
    cap.finish(file);
    return std::nullopt;
  };

  XMLElement* top = dom.RootElement();
  if (!top) {  // only comments or a declaration: tinyxml2 parses it without an element
    out.push_back({file, 0, "", "no element in the file: expected <root> or <BehaviorTree>"});
    return std::nullopt;
  }
  if (const XMLElement* extra = top->NextSiblingElement()) {
    // tinyxml2 accepts several document elements; all but the first would be lost.
    out.push_back({file, extra->GetLineNum(), "",
                   "malformed XML: a second document element <" + bt::quoted(extra->Name()) +
                       "> (a file holds one <root> or one <BehaviorTree>)"});
    return std::nullopt;
  }
  if (is(*top, "BehaviorTree")) {
    // A bare <BehaviorTree> (thesis Figure 7.14): give it a <root>; moving keeps line numbers.
    XMLElement* root = dom.NewElement("root");
    dom.InsertAfterChild(top, root);
    root->InsertEndChild(top);
    if (!top->Attribute("ID")) top->SetAttribute("ID", "MainTree");
    top = root;
  } else if (!is(*top, "root")) {
    report(*top, std::string("expected <root> or <BehaviorTree> as the document element, got <") + bt::quoted(top->Name()) + ">");
    return std::nullopt;
  }

  // Trees, and the elements of <root> that are not trees.
  std::vector<XMLElement*> trees;
  std::set<std::string> ids;
  for (XMLElement* e = top->FirstChildElement(); e;) {
    XMLElement* next = e->NextSiblingElement();
    if (is(*e, "TreeNodesModel")) {
      // A palette for Groot; `swarmbt groot` writes it anew. Groot 2's title comment right
      // before it goes with it; any other comment is the user's and stays.
      if (tinyxml2::XMLNode* before = e->PreviousSibling(); before && before->ToComment() &&
                                                             bt::trim(before->Value()) == "Description of Node Models")
        top->DeleteChild(before);
      top->DeleteChild(e);
    } else if (is(*e, "BehaviorTree")) {
      trees.push_back(e);
    } else {
      report(*e, "unexpected element <" + bt::quoted(e->Name()) + "> in <root>: expected <BehaviorTree>");
    }
    e = next;
  }
  if (trees.empty()) {
    cap.add({file, top->GetLineNum(), "", "no <BehaviorTree> in the file"});
    return failed();
  }
  if (trees.size() > bt::limits().max_trees) {
    report(*trees[bt::limits().max_trees], "more than " + std::to_string(bt::limits().max_trees) +
                                               " trees in one file (--max-trees raises the limit)");
    return failed();
  }
  if (trees.size() == 1 && !trees[0]->Attribute("ID")) trees[0]->SetAttribute("ID", "MainTree");
  // The trees whose nodes can be checked: an ID of their own and one child. A problem with the
  // file's structure does not hide the problems inside its trees.
  std::vector<XMLElement*> checked;
  for (XMLElement* t : trees) {
    const char* id = t->Attribute("ID");
    if (!id || !*id) {
      report(*t, "<BehaviorTree> needs an ID when the file has several trees");
      continue;
    }
    bool good = ids.insert(id).second;
    if (!good) report(*t, "two trees have the ID \"" + bt::quoted(id) + "\"");
    for (const tinyxml2::XMLAttribute* a = t->FirstAttribute(); a; a = a->Next())
      if (std::strcmp(a->Name(), "ID") != 0 && std::strcmp(a->Name(), "_fullpath") != 0)
        report(*t, "unknown attribute " + bt::quoted(a->Name()) + " on <BehaviorTree>");
    t->DeleteAttribute("_fullpath");
    int children = 0;
    for (const XMLElement* c = t->FirstChildElement(); c; c = c->NextSiblingElement()) ++children;
    if (children != 1) {
      report(*t, "<BehaviorTree> must have exactly one child node, has " + std::to_string(children));
      good = false;
    }
    if (good) checked.push_back(t);
  }

  if (const char* format = top->Attribute("BTCPP_format");
      format && std::strcmp(format, "3") != 0 && std::strcmp(format, "4") != 0)
    report(*top, "BTCPP_format must be 3 or 4, got \"" + bt::quoted(format) + "\"");
  if (!mainTree.empty()) {
    doc.main_ = mainTree;
    if (!ids.count(doc.main_)) {
      const std::vector<std::string_view> known(ids.begin(), ids.end());
      report(*top, "--main-tree names no tree of the file: \"" + bt::quoted(doc.main_) + "\"" + didYouMean(doc.main_, known));
    }
  } else if (const char* main = top->Attribute("main_tree_to_execute")) {
    doc.main_ = main;
    if (!ids.count(doc.main_)) {
      const std::vector<std::string_view> known(ids.begin(), ids.end());
      report(*top, "main_tree_to_execute names no tree: \"" + bt::quoted(doc.main_) + "\"" + didYouMean(doc.main_, known));
    }
  } else if (trees.size() == 1 && trees[0]->Attribute("ID")) {
    doc.main_ = trees[0]->Attribute("ID");
  } else if (const std::optional<std::string> main = unusedTree(trees)) {
    doc.main_ = *main;
  } else if (ids.count("MainTree")) {
    doc.main_ = "MainTree";
  } else {
    report(*top, "several trees, no main_tree_to_execute, no MainTree and not exactly one tree that no other uses: "
                 "say which tree runs");
  }

  Normaliser normaliser(file, library, cap);
  normaliser.textInside(*top);
  for (XMLElement* t : trees) normaliser.textInside(*t);
  const std::size_t beforeNormalising = cap.problems();
  for (XMLElement* t : checked) normaliser.element(*t->FirstChildElement());
  if (cap.problems() != beforeNormalising) return failed();
  if (beforeChecking) {
    std::set<std::string> good;
    for (XMLElement* t : checked) good.insert(t->Attribute("ID"));
    beforeChecking(doc);
    checked.clear();  // the trees left, of those that could be checked
    for (XMLElement* t = top->FirstChildElement("BehaviorTree"); t; t = t->NextSiblingElement("BehaviorTree"))
      if (t->Attribute("ID") && good.count(t->Attribute("ID")) && t->FirstChildElement() &&
          !t->FirstChildElement()->NextSiblingElement())
        checked.push_back(t);
  }

  // The main tree once inlined must be within the limits before anything walks it whole.
  if (cap.problems() == 0 && ids.count(doc.main_)) {
    const XMLElement* main = doc.tree(doc.main_);
    InlinedSizes sizes(library);
    if (main && main->FirstChildElement())
      if (const auto problem = inlinedSizeProblem(sizes.ofTree(*main->FirstChildElement()), "the main tree " + bt::quoted(doc.main_))) {
        report(*main, *problem);
        return failed();
      }
  }

  TreeIndex index;
  for (XMLElement* t : checked) checkElement(*t->FirstChildElement(), library, cap, file, &index);

  // SubTree references must not form a cycle: a depth-first walk over the trees with a stack
  // of its own (a valid file may chain ten thousand trees), IDs looked up in a hash table.
  std::unordered_map<std::string, std::vector<const XMLElement*>> refs;
  for (XMLElement* t : checked) subtreeRefs(*t->FirstChildElement(), refs[t->Attribute("ID")]);
  std::unordered_map<std::string, int> state;  // 0 new, 1 on the path, 2 done
  struct Step {
    const std::string* id;
    std::size_t next;
  };
  std::vector<Step> path;
  for (XMLElement* t : checked) {
    const auto start = refs.find(t->Attribute("ID"));
    if (state[start->first] != 0) continue;
    state[start->first] = 1;
    path.push_back({&start->first, 0});
    while (!path.empty()) {
      Step& step = path.back();
      const auto& uses = refs[*step.id];
      if (step.next == uses.size()) {
        state[*step.id] = 2;
        path.pop_back();
        continue;
      }
      const XMLElement* r = uses[step.next++];
      const auto target = refs.find(r->Attribute("ID") ? r->Attribute("ID") : "");
      if (target == refs.end()) continue;  // reported by checkElement
      int& s = state[target->first];
      if (s == 1) {
        if (cap.full()) {
          cap.drop();
          continue;
        }
        std::string chain;
        auto on = std::find_if(path.begin(), path.end(), [&](const Step& p) { return *p.id == target->first; });
        for (; on != path.end(); ++on) chain += bt::quoted(*on->id) + " -> ";
        report(*r, "SubTree " + bt::quoted(target->first) + " recurses (" + chain + bt::quoted(target->first) + ")");
      } else if (s == 0) {
        s = 1;
        path.push_back({&target->first, 0});
      }
    }
  }

  cap.finish(file);

  if (out.size() != before) return std::nullopt;
  return doc;
}

}  // namespace swarmbt::xml
