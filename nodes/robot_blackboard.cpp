#include "nodes/robot_blackboard.h"

namespace swarmbt::nodes {

const std::vector<bt::EntrySpec>& robotBlackboardSchema() {
  using bt::Access;
  using bt::ValueType;
  static const std::vector<bt::EntrySpec> schema = [] {
    auto sensed = [](const char* name, ValueType type, bt::Vec2 initial, const char* text) {
      bt::EntrySpec e;
      e.name = name;
      e.type = type;
      e.access = Access::Read;
      e.initialVector = initial;
      e.description = text;
      return e;
    };
    std::vector<bt::EntrySpec> s;
    s.push_back(sensed("vprox", ValueType::Vector, {0, 0}, "nearby obstacles, weighted by proximity"));
    s.push_back(sensed("vattr", ValueType::Vector, {1, 0}, "nearby robots"));
    s.push_back(sensed("vrecr", ValueType::Vector, {1, 0}, "nearby recruiting robots"));
    s.push_back(sensed("vhome", ValueType::Vector, {1, 0}, "nearest nest marker (east if none)"));
    s.push_back(sensed("vlift", ValueType::Vector, {1, 0}, "nearest lifting point"));
    s.push_back(sensed("sn", ValueType::Scalar, {}, "number of neighbours"));
    s.push_back(sensed("sr", ValueType::Scalar, {}, "number of recruiting neighbours"));
    s.push_back(sensed("sp", ValueType::Scalar, {}, "number of porters of the same load"));
    s.push_back(sensed("sg", ValueType::Scalar, {},
                       "share of the load's lifting points known to be taken (1: the whole group is there)"));
    bt::EntrySpec pvote{"pvote", ValueType::Scalar, Access::ReadWrite, true, true, 0.0, {},
                        "voted platform command"};
    bt::EntrySpec vvote{"vvote", ValueType::Vector, Access::ReadWrite, true, true, 0.0, {},
                        "voted velocity"};
    s.push_back(pvote);
    s.push_back(vvote);
    s.push_back(sensed("szero", ValueType::Scalar, {}, "constant zero scalar"));
    s.push_back(sensed("vzero", ValueType::Vector, {0, 0}, "constant zero vector"));
    s.push_back({"sscr", ValueType::Scalar, Access::ReadWrite, false, false, 0.0, {}, "scalar scratchpad"});
    s.push_back({"vscr", ValueType::Vector, Access::ReadWrite, false, false, 0.0, {}, "vector scratchpad"});
    return s;
  }();
  return schema;
}

const std::shared_ptr<const bt::BlackboardLayout>& robotBlackboardLayout() {
  static const auto layout = std::make_shared<const bt::BlackboardLayout>(robotBlackboardSchema());
  return layout;
}

}  // namespace swarmbt::nodes
