#include "nodes/manifest.h"

#include "bt/tree.h"

#include "bt/composite.h"
#include "bt/decorators.h"
#include "nodes/actions.h"
#include "nodes/conditions.h"

namespace swarmbt::nodes {
namespace {

using bt::Composite;
using bt::Status;
using bt::StatusMapper;

double lit(const BuildContext& c, std::size_t i) { return std::get<double>(c.args[i]); }
template <class T>
T slot(const BuildContext& c, std::size_t i) { return std::get<T>(c.args[i]); }

template <Status Decisive, Composite::Memory M>
bt::Node& makeComposite(const BuildContext& c) {
  return c.tree.make<Composite>(Decisive, M);
}
template <StatusMapper::Mode M>
bt::Node& makeMapper(const BuildContext& c) {
  return c.tree.make<StatusMapper>(M);
}
template <Status S>
bt::Node& makeConstant(const BuildContext& c) {
  return c.tree.make<Constant>(S);
}

const ArgSpec kDs{"d", ArgType::ScalarWrite, "scalar entry written"};
const ArgSpec kDv{"d", ArgType::VectorWrite, "vector entry written"};
const ArgSpec kS1s{"s1", ArgType::ScalarRead, "scalar entry read"};
const ArgSpec kS2s{"s2", ArgType::ScalarRead, "scalar entry read"};
const ArgSpec kS1v{"s1", ArgType::VectorRead, "vector entry read"};
const ArgSpec kS2v{"s2", ArgType::VectorRead, "vector entry read"};
const ArgSpec kF{"f", ArgType::F32, "real factor"};

std::vector<NodeSpec> buildManifest() {
  using M = Composite::Memory;
  std::vector<NodeSpec> m;
  auto control = [&](std::string_view name, Factory f, std::string_view text) {
    m.push_back({name, NodeKind::Control, {}, 1, -1, true, name, text, f});
  };
  control("ReactiveSequence", makeComposite<Status::Failure, M::Reactive>,
          "Sequence (Algorithm 2): ticks all children from the first on every tick");
  control("ReactiveFallback", makeComposite<Status::Success, M::Reactive>,
          "Selector (Algorithm 1): ticks all children from the first on every tick");
  control("Sequence", makeComposite<Status::Failure, M::Resume>,
          "Sequence* (Algorithm 4): resumes at the child that returned RUNNING");
  control("Fallback", makeComposite<Status::Success, M::Resume>,
          "Selector* (Algorithm 3): resumes at the child that returned RUNNING");

  auto decorator = [&](std::string_view name, Factory f, std::string_view text) {
    m.push_back({name, NodeKind::Decorator, {}, 1, 1, true, name, text, f});
  };
  decorator("Inverter", makeMapper<StatusMapper::Mode::Invert>, "swaps SUCCESS and FAILURE (Algorithm 7)");
  decorator("ForceSuccess", makeMapper<StatusMapper::Mode::ForceSuccess>, "SUCCESS unless RUNNING (Algorithm 5)");
  decorator("ForceFailure", makeMapper<StatusMapper::Mode::ForceFailure>, "FAILURE unless RUNNING (Algorithm 6)");
  m.push_back({"Repeat", NodeKind::Decorator, {{"n", ArgType::N100, "number of child successes"}}, 1, 1,
               false, "Repeati", "RUNNING until the child has succeeded n times (Algorithm 8)",
               [](const BuildContext& c) -> bt::Node& {
                 return c.tree.make<bt::Repeat>(static_cast<int>(lit(c, 0)));
               }});

  auto action = [&](std::string_view name, std::vector<ArgSpec> args, std::string_view text, Factory f) {
    m.push_back({name, NodeKind::Action, std::move(args), 0, 0, false, name, text, f});
  };
  action("Movcs", {kDs, {"i", ArgType::I8, "constant"}}, "d <- i",
         [](const BuildContext& c) -> bt::Node& {
           return c.tree.make<Movcs>(slot<bt::ScalarOut>(c, 0), lit(c, 1));
         });
  action("Movcv", {kDv, {"i", ArgType::Angle8, "direction pi*i/128"}}, "d <- (1, pi*i/128)",
         [](const BuildContext& c) -> bt::Node& {
           return c.tree.make<Movcv>(slot<bt::VectorOut>(c, 0), lit(c, 1));
         });
  action("Movpv", {kDv, kS1v, {"i", ArgType::Angle8, "half-width pi*|i|/128 of the sector"}},
         "d <- unit vector at a random angle within the sector around s1",
         [](const BuildContext& c) -> bt::Node& {
           return c.tree.make<Movpv>(slot<bt::VectorOut>(c, 0), slot<bt::VectorIn>(c, 1), lit(c, 2), c.tree.rng());
         });
  action("Mulas", {kDs, kS1s, kF, kS2s}, "d <- s1 + f*s2",
         [](const BuildContext& c) -> bt::Node& {
           return c.tree.make<Mulas>(slot<bt::ScalarOut>(c, 0), slot<bt::ScalarIn>(c, 1), lit(c, 2),
                                          slot<bt::ScalarIn>(c, 3));
         });
  action("Mulav", {kDv, kS1v, kF, kS2v}, "d <- s1 + f*s2 (vectors)",
         [](const BuildContext& c) -> bt::Node& {
           return c.tree.make<Mulav>(slot<bt::VectorOut>(c, 0), slot<bt::VectorIn>(c, 1), lit(c, 2),
                                          slot<bt::VectorIn>(c, 3));
         });
  action("Rotav", {kDv, kS1v, {"i", ArgType::Angle8, "rotation pi*i/128"}, kS2v}, "d <- s1 + R(s2, pi*i/128)",
         [](const BuildContext& c) -> bt::Node& {
           return c.tree.make<Rotav>(slot<bt::VectorOut>(c, 0), slot<bt::VectorIn>(c, 1), lit(c, 2),
                                          slot<bt::VectorIn>(c, 3));
         });

  auto condition = [&](std::string_view name, std::vector<ArgSpec> args, bool builtin, std::string_view text,
                       Factory f) {
    m.push_back({name, NodeKind::Condition, std::move(args), 0, 0, builtin, name, text, f});
  };
  condition("Ifprob", {kS1s, {"k", ArgType::Fx53, "steepness"}, {"l", ArgType::Fx53, "centre"}}, false,
            "SUCCESS with probability 1/(1+exp(k*(l-s1)))",
            [](const BuildContext& c) -> bt::Node& {
              return c.tree.make<Ifprob>(slot<bt::ScalarIn>(c, 0), lit(c, 1), lit(c, 2), c.tree.rng());
            });
  condition("Ifsect",
            {kS1v, {"i", ArgType::Angle8, "sector centre pi*i/128"}, {"j", ArgType::I8, "sector half-width pi*|j|/256"}},
            false, "SUCCESS if s1 lies in the sector (j = 0: if |s1| < 0.1)",
            [](const BuildContext& c) -> bt::Node& {
              return c.tree.make<Ifsect>(slot<bt::VectorIn>(c, 0), lit(c, 1), lit(c, 2));
            });
  condition("AlwaysSuccess", {}, true, "SUCCESS", makeConstant<Status::Success>);
  condition("AlwaysFailure", {}, true, "FAILURE", makeConstant<Status::Failure>);
  return m;
}

}  // namespace

std::string_view toString(NodeKind kind) {
  switch (kind) {
    case NodeKind::Action: return "Action";
    case NodeKind::Condition: return "Condition";
    case NodeKind::Control: return "Control";
    case NodeKind::Decorator: return "Decorator";
  }
  return "?";
}

const std::vector<NodeSpec>& manifest() {
  static const std::vector<NodeSpec> m = buildManifest();
  return m;
}

const NodeSpec* findNode(std::string_view name) {
  for (const NodeSpec& n : manifest())
    if (n.name == name || n.groot_name == name) return &n;
  return nullptr;
}

}  // namespace swarmbt::nodes
