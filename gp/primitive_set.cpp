#include "gp/primitive_set.h"

#include <algorithm>
#include <cmath>

#include "bt/limits.h"
#include "nodes/manifest.h"
#include "nodes/robot_blackboard.h"
#include "xml/values.h"

namespace swarmbt::gp {
namespace {

using nodes::ArgType;

std::vector<ArgType> typesOf(const nodes::NodeSpec& spec) {
  std::vector<ArgType> types;
  for (const auto& a : spec.args) types.push_back(a.type);
  return types;
}

}  // namespace

std::optional<PrimitiveSet> PrimitiveSet::make(const PrimitiveSelection& selection,
                                               const xml::BehaviourLibrary& library, bt::Diagnostics& out,
                                               const std::string& file) {
  const std::size_t before = out.size();
  auto report = [&](std::string message) {
    out.push_back({file, selection.line, "/evolution/primitives", std::move(message)});
  };
  PrimitiveSet set;
  set.library_ = &library;
  set.max_children_ = selection.max_children;
  if (selection.max_children < 1) report("max_children must be at least 1, got " + std::to_string(selection.max_children));

  std::vector<std::string> seen;
  auto duplicate = [&](const std::string& name) {
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
      report(bt::quoted(name) + " is listed twice");
      return true;
    }
    seen.push_back(name);
    return false;
  };

  for (const std::string& name : selection.functions) {
    if (duplicate(name)) continue;
    const nodes::NodeSpec* spec = nodes::findNode(name);
    if (!spec || spec->name != name) {
      report("functions: unknown control node " + bt::quoted(name));
      continue;
    }
    if (spec->leaf()) {
      report("functions: " + bt::quoted(name) + " is an execution node; list it under terminals");
      continue;
    }
    const int max = spec->max_children < 0 ? selection.max_children
                                           : std::min(spec->max_children, std::max(1, selection.max_children));
    set.functions_.push_back({name, typesOf(*spec), spec->min_children, std::max(max, spec->min_children)});
  }

  for (const std::string& name : selection.terminals) {
    if (duplicate(name)) continue;
    if (const nodes::NodeSpec* spec = nodes::findNode(name); spec && spec->name == name) {
      if (!spec->leaf()) {
        report("terminals: " + bt::quoted(name) + " is a control node; list it under functions");
        continue;
      }
      set.terminals_.push_back({name, typesOf(*spec), 0, 0, spec->kind == nodes::NodeKind::Condition});
    } else if (const xml::Behaviour* b = library.find(name)) {
      if (b->gp == xml::GpUse::Never) {
        report("terminals: behaviour " + bt::quoted(name) + " is never a GP primitive (it is part of the fixed frame)");
        continue;
      }
      set.terminals_.push_back({name, b->params, 0, 0, b->kind == nodes::NodeKind::Condition});
    } else {
      report("terminals: unknown node or behaviour " + bt::quoted(name));
    }
  }

  const auto& schema = nodes::robotBlackboardSchema();
  for (const std::string& name : selection.entries) {
    if (duplicate("{" + name + "}")) continue;
    const auto it = std::find_if(schema.begin(), schema.end(), [&](const bt::EntrySpec& e) { return e.name == name; });
    if (it == schema.end()) {
      report("entries: unknown blackboard entry " + bt::quoted(name));
      continue;
    }
    const bool vector = it->type == bt::ValueType::Vector;
    const bool writable = it->access == bt::Access::ReadWrite;
    (vector ? set.vector_read_ : set.scalar_read_).push_back(name);
    if (writable) (vector ? set.vector_write_ : set.scalar_write_).push_back(name);
  }

  if (set.functions_.empty()) report("there must be at least one function (control node or decorator)");
  if (set.terminals_.empty()) report("there must be at least one terminal");
  for (const Primitive& p : set.terminals_)
    for (ArgType t : p.args)
      if (nodes::info(t).entry && set.entries(t).empty()) {
        report(p.name + " needs a " + std::string(nodes::info(t).code) + " entry (" +
               std::string(nodes::info(t).meaning) + "), but none of the listed entries is one");
        break;
      }
  if (out.size() != before) return std::nullopt;
  return set;
}

const std::vector<std::string>& PrimitiveSet::entries(ArgType type) const {
  static const std::vector<std::string> none;
  switch (type) {
    case ArgType::ScalarRead: return scalar_read_;
    case ArgType::VectorRead: return vector_read_;
    case ArgType::ScalarWrite: return scalar_write_;
    case ArgType::VectorWrite: return vector_write_;
    default: return none;
  }
}

std::optional<std::vector<ArgType>> PrimitiveSet::argTypes(std::string_view name) const {
  if (const nodes::NodeSpec* spec = nodes::findNode(name)) return typesOf(*spec);
  if (const xml::Behaviour* b = library_->find(name)) return b->params;
  return std::nullopt;
}

std::string PrimitiveSet::drawArgument(ArgType type, bt::Rng& rng) const {
  const nodes::ArgTypeInfo& t = nodes::info(type);
  if (t.entry) {
    const auto& names = entries(type);
    if (names.empty()) return "{}";  // make() refuses sets where a terminal would need this
    return "{" + names[static_cast<std::size_t>(rng.uniformInt(0, static_cast<std::int64_t>(names.size()) - 1))] + "}";
  }
  if (t.integer) {
    const auto lo = static_cast<std::int64_t>(std::ceil(t.gp_min)), hi = static_cast<std::int64_t>(std::floor(t.gp_max));
    return xml::formatInteger(static_cast<double>(rng.uniformInt(lo, hi)));
  }
  const double step = t.step > 0 ? t.step : 0.001;
  const auto lo = static_cast<std::int64_t>(std::ceil(t.gp_min / step - 1e-9));
  const auto hi = static_cast<std::int64_t>(std::floor(t.gp_max / step + 1e-9));
  const std::int64_t k = rng.uniformInt(lo, hi);
  // k / (1 / step) is the double nearest to the decimal k·step, which is what its text reads back as.
  return xml::formatReal(static_cast<double>(k) / std::round(1.0 / step));
}

void PrimitiveSet::drawArguments(tinyxml2::XMLElement& element, const std::vector<ArgType>& types,
                                 bt::Rng& rng) const {
  for (std::size_t i = 0; i < types.size(); ++i)
    element.SetAttribute(("arg" + std::to_string(i)).c_str(), drawArgument(types[i], rng).c_str());
}

}  // namespace swarmbt::gp
