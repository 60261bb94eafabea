#include "sim/tree_log_json.h"

#include "bt/json.h"
#include "nodes/robot_blackboard.h"
#include "sim/constants.h"
#include "sim/world.h"

namespace swarmbt::sim {
namespace {

using bt::Json;

Json num(double v) { return bt::jsonRounded(v, 4); }  // as the trace (docs/trace-format.md)

Json polar(bt::Vec2 v) { return Json::array({num(v.length()), num(v.angle())}); }

class JsonTreeLog final : public TreeLogWriter {
 public:
  JsonTreeLog(const bt::TreeOutline& outline, std::string view) : outline_(outline), view_(std::move(view)) {}

  void begin(const World& world, std::uint64_t seed, std::span<const std::size_t> robots) override {
    Json line;
    line["type"] = "tree";
    line["version"] = 1;
    line["scenario"] = world.scenario().name;
    line["seed"] = seed;
    line["robots"] = Json(std::vector<std::size_t>(robots.begin(), robots.end()));
    line["view"] = view_;
    line["main_tree"] = outline_.main_tree;
    line["t_explore"] = num(world.scenario().t_explore_s);
    line["control_period"] = num(kControlPeriod_s);
    Json nodes = Json::array();
    for (const bt::OutlineNode& n : outline_.nodes) {
      Json node = {{"uid", n.uid}, {"id", n.id}, {"name", n.name}, {"kind", std::string(bt::toString(n.kind))}};
      if (!n.subtree.empty()) node["subtree"] = n.subtree;
      Json args = Json::object();
      for (const bt::OutlinePort& p : n.ports) args[p.name] = p.value;
      node["args"] = std::move(args);
      node["children"] = Json(n.children);
      nodes.push_back(std::move(node));
    }
    line["nodes"] = std::move(nodes);
    bytes_ = bt::jsonText(line) + "\n";
  }

  void step(const TreeLogStep& s) override {
    const bt::Blackboard& bb = *s.blackboard;
    Json inputs = Json::object();
    for (std::size_t e = nodes::kVprox; e <= nodes::kSg; ++e) {  // the sensed entries (SPEC §4)
      const bt::EntrySpec& spec = bb.spec(e);
      inputs[spec.name] = spec.type == bt::ValueType::Vector ? polar(bb.vector(e)) : num(bb.scalar(e));
    }
    Json transitions = Json::array();
    for (const bt::Transition& t : s.transitions)
      transitions.push_back({t.uid, std::string(bt::toString(t.from)), std::string(bt::toString(t.to))});
    Json line;
    line["type"] = "step";
    line["t"] = num(s.t_s);
    line["robot"] = s.robot;
    line["inputs"] = std::move(inputs);
    line["pvote"] = num(bb.scalar(nodes::kPvote));
    line["vvote"] = polar(bb.vector(nodes::kVvote));
    line["transitions"] = std::move(transitions);
    bytes_ += bt::jsonText(line) + "\n";
  }

 private:
  const bt::TreeOutline& outline_;
  std::string view_;
};

}  // namespace

std::unique_ptr<TreeLogWriter> makeJsonTreeLog(const bt::TreeOutline& outline, std::string view) {
  return std::make_unique<JsonTreeLog>(outline, std::move(view));
}

}  // namespace swarmbt::sim
