#include "gp/config.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <set>

#include "bt/file_io.h"
#include "bt/limits.h"
#include "bt/number_reader.h"
#include "gp/frame.h"
#include "xml/builder.h"
#include "xml/element_path.h"
#include "xml/tree_document.h"
#include "xml/values.h"
#include "xml/xml_errors.h"
#include "bt/xml_escape.h"

namespace swarmbt::gp {
namespace {

using tinyxml2::XMLElement;

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string> words(const char* text) {
  std::vector<std::string> out;
  std::string current;
  for (const char* p = text ? text : ""; *p; ++p) {
    if (std::isspace(static_cast<unsigned char>(*p))) {
      if (!current.empty()) out.push_back(std::move(current)), current.clear();
    } else {
      current += *p;
    }
  }
  if (!current.empty()) out.push_back(std::move(current));
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : " ") + s;
  return out;
}

std::string resolve(const std::string& path, const std::string& base_dir) {
  if (path.empty() || base_dir.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

/// Reads the attributes of one configuration element, reporting malformed and unknown ones.
class Attributes {
 public:
  Attributes(const XMLElement& e, const std::string& file, bt::Diagnostics& out) : e_(e), file_(file), out_(out) {}
  ~Attributes() {
    for (const tinyxml2::XMLAttribute* a = e_.FirstAttribute(); a; a = a->Next())
      if (!known_.count(a->Name())) {
        std::string list;
        for (const auto& k : order_) list += (list.empty() ? "" : ", ") + k;
        report("unknown attribute " + bt::quoted(a->Name()) + " (expected " + (list.empty() ? "none" : list) + ")");
      }
  }

  void integer(const char* name, int& into, long long min, long long max) {
    const char* text = take(name);
    if (!text) return;
    const auto v = bt::readInteger(text, min, max);  // the one number rule (bt/number_reader.h)
    if (!v) {
      report(std::string(name) + " must be an integer in " + std::to_string(min) + ".." + std::to_string(max) +
             ", got \"" + bt::quoted(text) + "\"");
      return;
    }
    into = static_cast<int>(*v);
  }
  void unsigned64(const char* name, std::uint64_t& into) {
    const char* text = take(name);
    if (!text) return;
    const auto v = bt::readUnsigned(text);
    if (!v) {
      report(std::string(name) + " must be an integer in 0.." + std::to_string(UINT64_MAX) + ", got \"" +
             bt::quoted(text) + "\"");
      return;
    }
    into = *v;
  }
  void real(const char* name, double& into, double min, double max) {
    std::optional<double> v;
    real(name, v, min, max);
    if (v) into = *v;
  }
  void real(const char* name, std::optional<double>& into, double min, double max) {
    const char* text = take(name);
    if (!text) return;
    const auto v = bt::readReal(text);
    if (!v || *v < min || *v > max) {
      report(std::string(name) + " must be a number in [" + xml::formatReal(min) + ", " + xml::formatReal(max) +
             "], got \"" + bt::quoted(text) + "\"");
      return;
    }
    into = *v;
  }
  void boolean(const char* name, bool& into) {
    const char* text = take(name);
    if (!text) return;
    const std::string_view s = trim(text);
    if (s == "true") into = true;
    else if (s == "false") into = false;
    else report(std::string(name) + " must be true or false, got \"" + bt::quoted(text) + "\"");
  }
  template <std::size_t N>
  void choice(const char* name, std::string& into, const char* const (&names)[N]) {
    const char* text = take(name);
    if (!text) return;
    std::string list;
    for (const char* n : names) {
      if (trim(text) == n) {
        into = n;
        return;
      }
      list += (list.empty() ? "" : ", ") + std::string(n);
    }
    report(std::string(name) + " must be one of " + list + ", got \"" + bt::quoted(text) + "\"");
  }
  void string(const char* name, std::string& into) {
    if (const char* text = take(name)) into = text;
  }
  void report(std::string message) { out_.push_back({file_, e_.GetLineNum(), path(), std::move(message)}); }

 private:
  const char* take(const char* name) {
    known_.insert(name);
    order_.emplace_back(name);
    return e_.Attribute(name);
  }
  std::string path() const {
    std::string p;
    for (const XMLElement* x = &e_; x; x = x->Parent() ? x->Parent()->ToElement() : nullptr)
      p = "/" + bt::quoted(x->Name()) + p;
    return p;
  }

  const XMLElement& e_;
  const std::string& file_;
  bt::Diagnostics& out_;
  std::set<std::string> known_;
  std::vector<std::string> order_;
};

/// Copies `source` under `parent` with every <SubTree ID> replaced by the tree it names (from
/// source's document) and everything but elements dropped.
void copyInlined(const XMLElement& source, tinyxml2::XMLNode& parent, int guard = 0) {
  if (std::strcmp(source.Name(), "SubTree") == 0 && guard < 64) {
    const XMLElement* root = source.GetDocument()->RootElement();
    const char* id = source.Attribute("ID");
    for (const XMLElement* t = root ? root->FirstChildElement("BehaviorTree") : nullptr; t && id;
         t = t->NextSiblingElement("BehaviorTree"))
      if (const char* tid = t->Attribute("ID"); tid && std::strcmp(tid, id) == 0 && t->FirstChildElement()) {
        copyInlined(*t->FirstChildElement(), parent, guard + 1);
        return;
      }
  }
  XMLElement* copy = parent.GetDocument()->NewElement(source.Name());
  parent.InsertEndChild(copy);
  for (const tinyxml2::XMLAttribute* a = source.FirstAttribute(); a; a = a->Next())
    copy->SetAttribute(a->Name(), a->Value());
  for (const XMLElement* c = source.FirstChildElement(); c; c = c->NextSiblingElement()) copyInlined(*c, *copy, guard);
}

std::string real(double v) { return xml::formatReal(v); }

}  // namespace

GpConfig thesisConfig() {
  GpConfig c;
  c.primitives.functions = {"ReactiveSequence", "ReactiveFallback", "Sequence", "Fallback",
                            "Inverter", "ForceSuccess", "ForceFailure", "Repeat"};
  c.primitives.terminals = {"Movcs", "Movcv", "Movpv", "Mulas", "Mulav", "Rotav", "Ifprob", "Ifsect",
                            "AlwaysSuccess", "AlwaysFailure", "Exploration", "Stop", "Attraction", "Position",
                            "Home", "NeighbourCount", "FixedProbability", "Porter", "Nest", "LiftingPoint", "Item"};
  c.primitives.entries = {"vprox", "vattr", "vhome", "vlift", "sn", "sp", "pvote", "vvote", "szero", "vzero",
                          "sscr", "vscr"};
  c.primitives.max_children = 4;
  return c;
}

std::optional<GpConfig> readConfigFile(const std::string& path, bt::Diagnostics& out) {
  std::string why;
  const auto text = bt::readTextFile(path, &why);
  if (!text) {
    out.push_back({path, 0, "", "cannot read the configuration: " + why});
    return std::nullopt;
  }
  return readConfigText(*text, path, std::filesystem::path(path).parent_path().string(), out);
}

std::optional<GpConfig> readConfigText(std::string_view text, const std::string& file, const std::string& base_dir,
                                       bt::Diagnostics& out) {
  if (int line = 0; !xml::prescanProblem(text, line).empty()) {
    out.push_back({file, line, "", xml::prescanProblem(text, line)});
    return std::nullopt;
  }
  tinyxml2::XMLDocument doc(true, tinyxml2::COLLAPSE_WHITESPACE);
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    out.push_back({file, doc.ErrorLineNum(), "", xml::describeXmlError(doc)});
    return std::nullopt;
  }
  const std::size_t before = out.size();
  const XMLElement* root = doc.RootElement();
  if (!root) {
    out.push_back({file, 0, "", "no <evolution> element in the file"});
    return std::nullopt;
  }
  if (std::strcmp(root->Name(), "evolution") != 0) {
    out.push_back({file, root->GetLineNum(), "", std::string("expected <evolution> as the document element, got <") +
                                                     bt::quoted(root->Name()) + ">"});
    return std::nullopt;
  }
  GpConfig c = thesisConfig();
  { Attributes none(*root, file, out); }
  std::set<std::string> seen;
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    const std::string shown = bt::quoted(name);  // in messages
    const bool repeatable = name == "library";
    if (!repeatable && !seen.insert(name).second) {
      out.push_back({file, e->GetLineNum(), "/evolution/" + shown, "<" + shown + "> appears twice"});
      continue;
    }
    if (name != "primitives" && name != "seed_tree" && e->FirstChildElement())
      out.push_back({file, e->GetLineNum(), "/evolution/" + shown, "<" + shown + "> takes no child elements"});
    if (name == "run") {
      Attributes a(*e, file, out);
      a.integer("generations", c.generations, 1, 1000000);
      a.integer("population", c.population, 1, 1000000);
      a.integer("evals", c.evals, 1, 1000000);
      a.integer("threads", c.threads, 0, 4096);
      a.unsigned64("seed", c.seed);
      a.unsigned64("budget", c.budget);
    } else if (name == "breeding") {
      Attributes a(*e, file, out);
      a.integer("elite", c.elite, 0, 1000000);
      a.real("crossover_fraction", c.crossover_fraction, 0, 1);
      a.real("p_inner", c.p_inner, 0, 1);
      a.real("p_param", c.p_param, 0, 1);
      a.real("p_point", c.p_point, 0, 1);
      a.real("p_subtree", c.p_subtree, 0, 1);
      a.real("p_insert", c.p_insert, 0, 1);
      a.real("p_delete", c.p_delete, 0, 1);
      a.choice("insert", c.insert, kInsertShapes);
      a.boolean("distinct", c.distinct);
      a.boolean("simplify", c.simplify);
    } else if (name == "evaluation") {
      Attributes a(*e, file, out);
      a.boolean("lifetime", c.lifetime_fitness);
    } else if (name == "objective") {
      Attributes a(*e, file, out);
      a.choice("name", c.objective, kObjectives);
    } else if (name == "bloat") {
      Attributes a(*e, file, out);
      a.choice("parsimony", c.parsimony, kParsimonyMethods);
      a.integer("max_size", c.max_size, 0, 1000000);
    } else if (name == "validation") {
      Attributes a(*e, file, out);
      a.integer("top", c.validation_top, 0, 1000000);
      a.integer("seeds", c.validation_seeds, 0, 1000000);
    } else if (name == "final_validation") {
      Attributes a(*e, file, out);
      a.integer("top", c.final_top, 0, 1000000);
      a.integer("seeds", c.final_seeds, 0, 1000000);
    } else if (name == "depth") {
      Attributes a(*e, file, out);
      a.integer("init_min", c.init_depth_min, 0, 1000);
      a.integer("init_max", c.init_depth_max, 0, 1000);
      a.integer("max", c.max_depth, 0, 1000);
      a.integer("subtree_max", c.subtree_depth_max, 0, 1000);
    } else if (name == "scenario") {
      Attributes a(*e, file, out);
      a.string("file", c.scenario_file);
      a.real("t_sim", c.t_sim_s, 0.1, bt::kMaxPhaseSeconds);
      a.real("t_explore", c.t_explore_s, 0, bt::kMaxPhaseSeconds);
      c.scenario_file = resolve(c.scenario_file, base_dir);
    } else if (name == "primitives") {
      Attributes a(*e, file, out);
      a.integer("max_children", c.primitives.max_children, 1, 1000);
      c.primitives.line = e->GetLineNum();
      std::set<std::string> lists;
      for (const XMLElement* l = e->FirstChildElement(); l; l = l->NextSiblingElement()) {
        const std::string list = l->Name();
        const std::string path = "/evolution/primitives/" + bt::quoted(list);
        std::vector<std::string>* into = list == "functions"   ? &c.primitives.functions
                                         : list == "terminals" ? &c.primitives.terminals
                                         : list == "entries"   ? &c.primitives.entries
                                                               : nullptr;
        if (!into) {
          out.push_back({file, l->GetLineNum(), path,
                         "unexpected element <" + bt::quoted(list) + "> (expected <functions>, <terminals>, <entries>)"});
          continue;
        }
        if (!lists.insert(list).second) out.push_back({file, l->GetLineNum(), path, "<" + list + "> appears twice"});
        { Attributes none(*l, file, out); }
        *into = words(l->GetText());
      }
    } else if (name == "library") {
      Attributes a(*e, file, out);
      std::string f;
      a.string("file", f);
      if (f.empty()) a.report("<library> needs file=\"PATH\"");
      else c.libraries.push_back(resolve(f, base_dir));
    } else if (name == "seed_tree") {
      Attributes a(*e, file, out);
      a.string("file", c.seed_tree_file);
      int children = 0;
      for (const XMLElement* t = e->FirstChildElement(); t; t = t->NextSiblingElement()) ++children;
      if (!c.seed_tree_file.empty() && children > 0) {
        a.report("<seed_tree> has either file=\"PATH\" or the tree inside it, not both");
      } else if (c.seed_tree_file.empty() && children != 1) {
        a.report("<seed_tree> holds exactly one element (the tree), has " + std::to_string(children));
      } else if (children == 1) {
        c.seed_tree = Genome(*e->FirstChildElement());
      }
      c.seed_tree_file = resolve(c.seed_tree_file, base_dir);
    } else {
      out.push_back({file, e->GetLineNum(), "/evolution/" + shown,
                     "unexpected element <" + shown +
                         "> (expected run, evaluation, objective, scenario, breeding, bloat, depth, primitives, "
                         "validation, final_validation, library, seed_tree)"});
    }
  }
  if (out.size() != before) return std::nullopt;
  if (!checkConfig(c, out, file)) return std::nullopt;
  return c;
}

bool checkConfig(const GpConfig& c, bt::Diagnostics& out, const std::string& file) {
  const std::size_t before = out.size();
  auto report = [&](std::string message) { out.push_back({file, 0, "", std::move(message)}); };
  if (c.generations < 1) report("generations must be at least 1");
  if (c.population < 1) report("population must be at least 1");
  if (c.evals < 1) report("evals must be at least 1");
  if (c.threads < 0) report("threads must be 0 (all) or more");
  if (c.elite < 0 || c.elite > c.population)
    report("elite must be in 0..population (" + std::to_string(c.population) + "), got " + std::to_string(c.elite));
  for (const auto& [name, p] : {std::pair{"crossover_fraction", c.crossover_fraction}, {"p_inner", c.p_inner},
                                {"p_param", c.p_param}, {"p_point", c.p_point}, {"p_subtree", c.p_subtree},
                                {"p_insert", c.p_insert}, {"p_delete", c.p_delete}})
    if (!(p >= 0 && p <= 1)) report(std::string(name) + " must be in [0, 1], got " + xml::formatReal(p));
  if (c.init_depth_min < 0 || c.init_depth_min > c.init_depth_max)
    report("the initial depth range [" + std::to_string(c.init_depth_min) + ", " + std::to_string(c.init_depth_max) +
           "] must have 0 <= init_min <= init_max");
  if (c.init_depth_max > c.max_depth)
    report("init_max (" + std::to_string(c.init_depth_max) + ") must not exceed the maximum depth max (" +
           std::to_string(c.max_depth) + ")");
  if (c.subtree_depth_max < 0) report("subtree_max must be 0 or more");
  if (c.max_depth >= 0 && c.primitives.max_children >= 1) {
    // The largest tree the GP may make: full, of fan-out max_children and depth max. Bounded
    // here so that a configuration cannot ask for gigabytes of genomes.
    const std::uint64_t most = bt::limits().max_gp_nodes;
    std::uint64_t total = 0, level = 1;
    for (int d = 0; d <= c.max_depth && total <= most; ++d) {
      total += level;
      level = level > most ? level : level * static_cast<std::uint64_t>(c.primitives.max_children);
    }
    if (total > most)
      report("a tree of depth max " + std::to_string(c.max_depth) + " with max_children " +
             std::to_string(c.primitives.max_children) + " may have more than " + std::to_string(most) +
             " nodes (the limit; --max-gp-nodes raises it): lower max or max_children");
  }
  if (c.max_size < 0) report("max_size must be 0 (no limit) or more");
  if (c.validation_top < 0 || c.validation_seeds < 0) report("validation top and seeds must be 0 or more");
  if ((c.validation_top > 0) != (c.validation_seeds > 0))
    report("validation needs both top and seeds above 0 (or both 0: no validation), got top " +
           std::to_string(c.validation_top) + " and seeds " + std::to_string(c.validation_seeds));
  if ((c.final_top > 0) != (c.final_seeds > 0))
    report("final_validation needs both top and seeds above 0 (or both 0: none), got top " +
           std::to_string(c.final_top) + " and seeds " + std::to_string(c.final_seeds));
  if (c.final_top > 0 && c.validation_top == 0)
    report("final_validation chooses among validated genomes: it needs <validation top=... seeds=...>");
  if (c.t_sim_s && !(*c.t_sim_s > 0)) report("t_sim must be positive");
  if (c.t_explore_s && !(*c.t_explore_s >= 0)) report("t_explore must not be negative");
  return out.size() == before;
}

std::string writeConfigText(const GpConfig& c, const xml::BehaviourLibrary& library) {
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<!-- swarmbt evolve configuration: every parameter is described in docs/evolution.md -->\n";
  s += "<evolution>\n";
  s += "  <run generations=\"" + std::to_string(c.generations) + "\" population=\"" + std::to_string(c.population) +
       "\" evals=\"" + std::to_string(c.evals) + "\" threads=\"" + std::to_string(c.threads) + "\" seed=\"" +
       std::to_string(c.seed) + "\" budget=\"" + std::to_string(c.budget) + "\"/>\n";
  if (c.lifetime_fitness) s += "  <evaluation lifetime=\"true\"/>\n";
  s += "  <objective name=\"" + c.objective + "\"/>\n";
  s += "  <scenario";
  if (!c.scenario_file.empty()) s += " file=\"" + bt::escapeXml(c.scenario_file) + "\"";
  if (c.t_sim_s) s += " t_sim=\"" + real(*c.t_sim_s) + "\"";
  if (c.t_explore_s) s += " t_explore=\"" + real(*c.t_explore_s) + "\"";
  s += "/>\n";
  s += "  <breeding elite=\"" + std::to_string(c.elite) + "\" crossover_fraction=\"" + real(c.crossover_fraction) +
       "\" p_inner=\"" + real(c.p_inner) + "\" p_param=\"" + real(c.p_param) + "\" p_point=\"" + real(c.p_point) +
       "\" p_subtree=\"" + real(c.p_subtree) + "\" p_insert=\"" + real(c.p_insert) + "\" p_delete=\"" +
       real(c.p_delete) + "\" insert=\"" + c.insert + "\" distinct=\"" + (c.distinct ? "true" : "false") + "\"" +
       (c.simplify ? " simplify=\"true\"" : "") + "/>\n";
  s += "  <bloat parsimony=\"" + c.parsimony + "\" max_size=\"" + std::to_string(c.max_size) + "\"/>\n";
  s += "  <depth init_min=\"" + std::to_string(c.init_depth_min) + "\" init_max=\"" + std::to_string(c.init_depth_max) +
       "\" max=\"" + std::to_string(c.max_depth) + "\" subtree_max=\"" + std::to_string(c.subtree_depth_max) + "\"/>\n";
  s += "  <primitives max_children=\"" + std::to_string(c.primitives.max_children) + "\">\n";
  s += "    <functions>" + joined(c.primitives.functions) + "</functions>\n";
  s += "    <terminals>" + joined(c.primitives.terminals) + "</terminals>\n";
  s += "    <entries>" + joined(c.primitives.entries) + "</entries>\n";
  s += "  </primitives>\n";
  s += "  <validation top=\"" + std::to_string(c.validation_top) + "\" seeds=\"" +
       std::to_string(c.validation_seeds) + "\"/>\n";
  if (c.final_top > 0)
    s += "  <final_validation top=\"" + std::to_string(c.final_top) + "\" seeds=\"" + std::to_string(c.final_seeds) +
         "\"/>\n";
  for (const auto& l : c.libraries) s += "  <library file=\"" + bt::escapeXml(l) + "\"/>\n";
  if (c.seed_tree) {
    s += "  <seed_tree>\n" + c.seed_tree->text(library, 2) + "  </seed_tree>\n";
  } else if (!c.seed_tree_file.empty()) {
    s += "  <seed_tree file=\"" + bt::escapeXml(c.seed_tree_file) + "\"/>\n";
  }
  s += "</evolution>\n";
  return s;
}

Genome prepareSeedTree(const XMLElement& body, const xml::BehaviourLibrary& library) {
  tinyxml2::XMLDocument scratch;
  copyInlined(body, scratch);
  const XMLElement* top = scratch.RootElement();
  Genome g = unframed(*top).value_or(Genome(*top));
  g.canonicalise(library);
  return g;
}

std::optional<Genome> readSeedTree(const std::string& path, const xml::BehaviourLibrary& library,
                                   bt::Diagnostics& out) {
  const auto doc = xml::readTreeFile(path, library, out);
  if (!doc) return std::nullopt;
  const XMLElement* body = doc->mainBody();
  if (!body) {
    out.push_back({path, 0, "", "the main tree has no node"});
    return std::nullopt;
  }
  return prepareSeedTree(*body, library);
}

std::vector<std::string> outsidePrimitives(const Genome& seed, const PrimitiveSet& set) {
  std::set<std::string> known;
  for (const Primitive& p : set.functions()) known.insert(p.name);
  for (const Primitive& p : set.terminals()) known.insert(p.name);
  std::vector<std::string> outside;
  std::vector<const XMLElement*> stack{&seed.top()};  // depth first, children in order
  while (!stack.empty()) {
    const XMLElement* e = stack.back();
    stack.pop_back();
    if (!known.count(e->Name()) && std::find(outside.begin(), outside.end(), e->Name()) == outside.end())
      outside.emplace_back(e->Name());
    std::vector<const XMLElement*> children;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) children.push_back(c);
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }
  return outside;
}

bool checkSeedTree(const Genome& seed, const GpConfig& config, const xml::BehaviourLibrary& library,
                   bt::Diagnostics& out, const std::string& file) {
  if (!xml::checkElement(seed.top(), library, out, file)) return false;
  const int depth = seed.depth();
  if (depth > config.max_depth) {
    out.push_back({file, 0, "", "the seed tree has depth " + std::to_string(depth) +
                                    " (without the frame), more than the maximum depth " +
                                    std::to_string(config.max_depth)});
    return false;
  }
  return true;
}

}  // namespace swarmbt::gp
