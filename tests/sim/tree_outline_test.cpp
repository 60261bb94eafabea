// The status probe, the tracker and the outline of a tree log (docs/tree-logs.md): probing a
// tree changes nothing it does, the states of a tiny tree tick by tick as worked out by hand,
// and the outline's UIDs follow the `swarmbt groot` export in pre-order.
#include <gtest/gtest.h>

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>

#include "bt/file_io.h"
#include "bt/random.h"
#include "bt/status_probe.h"
#include "bt/status_tracker.h"
#include "nodes/robot_blackboard.h"
#include "nodes/robot_io.h"
#include "xml/builder.h"
#include "xml/groot_export.h"
#include "xml/inlined_size.h"
#include "xml/tree_outline.h"

namespace swarmbt {
namespace {

using bt::NodeState;
using bt::Transition;
constexpr NodeState I = NodeState::Idle, R = NodeState::Running, S = NodeState::Success, F = NodeState::Failure;

const xml::BehaviourLibrary& library() {
  static const xml::BehaviourLibrary lib = xml::BehaviourLibrary::shipped();
  return lib;
}

xml::TreeDocument read(const std::string& text) {
  bt::Diagnostics d;
  auto doc = xml::readTreeText(text, "test.xml", library(), d);
  EXPECT_TRUE(doc) << bt::formatAll(d);
  return std::move(*doc);
}

xml::TreeDocument readRepoFile(const std::string& path) {
  const auto text = bt::readTextFile(std::string(SWARMBT_SOURCE_DIR) + "/" + path);
  EXPECT_TRUE(text) << path;
  return read(*text);
}

std::unique_ptr<bt::Tree> build(const xml::TreeDocument& doc, std::uint64_t seed = 1) {
  bt::Diagnostics d;
  auto tree = xml::buildTree(doc, library(), seed, d);
  EXPECT_TRUE(tree) << bt::formatAll(d);
  return tree;
}

bt::TreeOutline outline(const xml::TreeDocument& doc, xml::BehaviourView view,
                        xml::OutlineNames names = xml::OutlineNames::Swarmbt) {
  bt::Diagnostics d;
  auto o = xml::outlineTree(doc, library(), view, names, d);
  EXPECT_TRUE(o) << bt::formatAll(d);
  return o ? std::move(*o) : bt::TreeOutline{};
}

// ReactiveSequence(Repeat 2 (AlwaysSuccess), AlwaysFailure), worked out by hand (SPEC §2):
//  tick 1: AlwaysSuccess succeeds once, Repeat RUNNING, so the sequence is RUNNING and does
//          not reach AlwaysFailure;
//  tick 2: the second success completes Repeat (SUCCESS), AlwaysFailure fails, the sequence fails;
//  tick 3: as tick 1 (Repeat starts over; AlwaysFailure is not ticked: IDLE).
constexpr const char* kTiny = R"(<BehaviorTree ID="MainTree">
  <ReactiveSequence>
    <Repeat arg0="2"><AlwaysSuccess/></Repeat>
    <AlwaysFailure/>
  </ReactiveSequence>
</BehaviorTree>)";

TEST(StatusProbe, StatesOfTheTinyTreeByHand) {
  const auto doc = read(kTiny);
  auto tree = build(doc);
  bt::StatusProbe probe(*tree);
  ASSERT_EQ(probe.states().size(), 4u);  // pre-order: sequence, Repeat, AlwaysSuccess, AlwaysFailure
  const std::vector<std::vector<NodeState>> expected = {{R, R, S, I}, {F, S, S, F}, {R, R, S, I}};
  const std::vector<bt::Status> roots = {bt::Status::Running, bt::Status::Failure, bt::Status::Running};
  for (std::size_t t = 0; t < expected.size(); ++t) {
    EXPECT_EQ(tree->tick(), roots[t]) << "tick " << t + 1;
    EXPECT_EQ(std::vector<NodeState>(probe.states().begin(), probe.states().end()), expected[t]) << "tick " << t + 1;
    probe.clear();
  }
}

TEST(StatusTracker, TransitionsOfTheTinyTreeByHand) {
  const auto doc = read(kTiny);
  const auto o = outline(doc, xml::BehaviourView::Leaf);
  ASSERT_EQ(o.nodes.size(), 4u);
  EXPECT_EQ(o.nodes[1].id, "Repeat");
  EXPECT_EQ(o.nodes[1].ports.size(), 1u);
  auto tree = build(doc);
  bt::StatusProbe probe(*tree);
  bt::StatusTracker tracker(o);
  const std::vector<std::vector<Transition>> expected = {
      {{1, I, R}, {2, I, R}, {3, I, S}},
      {{1, R, F}, {2, R, S}, {4, I, F}},
      {{1, F, R}, {2, S, R}, {4, F, I}},  // AlwaysSuccess stays SUCCESS: no transition
  };
  for (std::size_t t = 0; t < expected.size(); ++t) {
    tree->tick();
    const auto got = tracker.update(probe.states());
    probe.clear();
    EXPECT_EQ(std::vector<Transition>(got.begin(), got.end()), expected[t]) << "tick " << t + 1;
  }
  EXPECT_EQ(bt::describe(o, {2, R, S}), "Repeat: RUNNING -> SUCCESS");
}

// A probed tree ticks exactly as the same tree without a probe: root status, votes and
// scratchpad, over many ticks of the reference controller with random inputs.
TEST(StatusProbe, ChangesNothingTheTreeDoes) {
  const auto doc = readRepoFile("examples/controllers/transport.xml");
  auto plain = build(doc, 77);
  auto probed = build(doc, 77);
  bt::StatusProbe probe(*probed);
  EXPECT_EQ(probe.states().size(), plain->size());
  bt::Rng inputs(5);
  auto vector = [&] { return bt::Vec2::polar(inputs.uniform(0, 1.5), inputs.uniform(-3.14, 3.14)); };
  for (int t = 0; t < 3000; ++t) {
    nodes::RobotInputs in{vector(), vector(), vector(), vector(), vector(), std::floor(inputs.uniform(0, 4)),
                          std::floor(inputs.uniform(0, 2)), std::floor(inputs.uniform(0, 3)), inputs.uniform(0, 1)};
    if (t % 7 == 0) in.vlift = {0.01, 0};  // under a lifting point now and then
    bt::Status a, b;
    const auto va = nodes::tickRobot(*plain, in, &a);
    const auto vb = nodes::tickRobot(*probed, in, &b);
    probe.clear();
    ASSERT_EQ(a, b) << "tick " << t;
    ASSERT_EQ(va.pvote, vb.pvote) << "tick " << t;
    ASSERT_EQ(va.vvote.x, vb.vvote.x) << "tick " << t;
    ASSERT_EQ(va.vvote.y, vb.vvote.y) << "tick " << t;
    ASSERT_EQ(plain->blackboard().scalar(nodes::kSscr), probed->blackboard().scalar(nodes::kSscr));
  }
}

/// The elements of a `swarmbt groot` file as BehaviorTree.CPP creates nodes from them, in
/// pre-order, a SubTree followed by the tree it names: (registration ID, name) pairs.
/// A SubTree's name is its label, else its tree; BehaviorTree.CPP 3 (Groot 1) always names it
/// by its tree.
void exportOrder(const tinyxml2::XMLElement& e, const tinyxml2::XMLElement& root, bool groot1,
                 std::vector<std::pair<std::string, std::string>>& out) {
  const std::string tag = e.Name();
  const bool explicitTag = tag == "Action" || tag == "Condition" || tag == "Control" || tag == "Decorator";
  const std::string id = explicitTag ? e.Attribute("ID") : tag;
  const bool subtree = tag == "SubTree" || tag == "SubTreePlus";
  const char* label = subtree && groot1 ? nullptr : e.Attribute("name");
  out.emplace_back(id, label ? label : subtree ? e.Attribute("ID") : id);
  if (subtree) {
    for (auto* t = root.FirstChildElement("BehaviorTree"); t; t = t->NextSiblingElement("BehaviorTree"))
      if (std::string(t->Attribute("ID")) == e.Attribute("ID")) return exportOrder(*t->FirstChildElement(), root, groot1, out);
  }
  for (auto* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) exportOrder(*c, root, groot1, out);
}

// The UIDs are the pre-order of the export, in both Groot versions and every view, and the
// outline ties each node to the executable tree: the nodes below a node come right after it.
TEST(TreeOutline, UidsFollowTheGrootExport) {
  for (const char* file : {"examples/controllers/transport.xml", "examples/gp/seed.xml", "tests/data/groot/sample.xml"}) {
    const auto doc = readRepoFile(file);
    auto tree = build(doc);
    for (auto view : {xml::BehaviourView::Leaf, xml::BehaviourView::Subtree, xml::BehaviourView::Inline}) {
      for (auto names : {xml::OutlineNames::Groot1, xml::OutlineNames::Groot2}) {
        const auto version = names == xml::OutlineNames::Groot1 ? xml::GrootVersion::Groot1 : xml::GrootVersion::Groot2;
        bt::Diagnostics d;
        const auto text = xml::writeGroot(doc, library(), {version, view}, d);
        ASSERT_TRUE(text);
        tinyxml2::XMLDocument exported;
        ASSERT_EQ(exported.Parse(text->c_str()), tinyxml2::XML_SUCCESS);
        const auto* root = exported.RootElement();
        const tinyxml2::XMLElement* main = nullptr;
        for (auto* t = root->FirstChildElement("BehaviorTree"); t; t = t->NextSiblingElement("BehaviorTree"))
          if (std::string(t->Attribute("ID")) == root->Attribute("main_tree_to_execute")) main = t;
        ASSERT_TRUE(main);
        std::vector<std::pair<std::string, std::string>> order;
        exportOrder(*main->FirstChildElement(), *root, names == xml::OutlineNames::Groot1, order);
        const auto o = outline(doc, view, names);
        const std::string where = std::string(file) + " " + std::string(xml::toString(view)) + " groot" +
                                  std::to_string(static_cast<int>(version));
        ASSERT_EQ(o.nodes.size(), order.size()) << where;
        EXPECT_EQ(o.executable_nodes, tree->size()) << where;
        for (std::size_t i = 0; i < order.size(); ++i) {
          EXPECT_EQ(o.nodes[i].uid, i + 1) << where;
          EXPECT_EQ(o.nodes[i].id, order[i].first) << where << " uid " << i + 1;
          EXPECT_EQ(o.nodes[i].name, order[i].second) << where << " uid " << i + 1;
        }
        if (view == xml::BehaviourView::Inline) {  // one node per executable node
          for (std::size_t i = 0; i < o.nodes.size(); ++i) EXPECT_EQ(o.nodes[i].source, i) << where;
        }
        // Every registration ID has a model; Groot 1 refuses a log without one.
        for (const auto& n : o.nodes) {
          const bool modelled = std::any_of(o.models.begin(), o.models.end(), [&](const auto& m) { return m.id == n.id; });
          EXPECT_TRUE(modelled) << where << " " << n.id;
        }
      }
    }
  }
}

// The leaf view of a small tree, by hand: a behaviour is one node showing its body's top node,
// a SubTree a node of its own above its tree's nodes.
TEST(TreeOutline, LeafViewByHand) {
  const auto doc = read(R"(<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Avoidance/>
      <SubTree ID="Carry" name="carry"/>
      <Inverter><Attraction arg0="2.500"/></Inverter>
    </ReactiveFallback>
  </BehaviorTree>
  <BehaviorTree ID="Carry">
    <Mulav arg0="{vvote}" arg1="{vzero}" arg2="1.000" arg3="{vhome}"/>
  </BehaviorTree>
</root>)");
  const auto o = outline(doc, xml::BehaviourView::Leaf);
  ASSERT_EQ(o.nodes.size(), 6u);
  const auto avoidance = library().find("Avoidance");
  const auto attraction = library().find("Attraction");
  xml::InlinedSizes sizes(library());
  const std::size_t nAvoid = sizes.ofBehaviour(*avoidance).nodes;
  const std::size_t nAttr = sizes.ofBehaviour(*attraction).nodes;
  struct Expect {
    const char* id;
    const char* name;
    bt::OutlineKind kind;
    std::vector<std::uint16_t> children;
    std::size_t source;
  };
  const std::vector<Expect> expected = {
      {"ReactiveFallback", "ReactiveFallback", bt::OutlineKind::Control, {2, 3, 5}, 0},
      {"Avoidance", "Avoidance", bt::OutlineKind::Action, {}, 1},
      {"SubTree", "carry", bt::OutlineKind::SubTree, {4}, 1 + nAvoid},
      {"Mulav", "Mulav", bt::OutlineKind::Action, {}, 1 + nAvoid},
      {"Inverter", "Inverter", bt::OutlineKind::Decorator, {6}, 2 + nAvoid},
      {"Attraction", "Attraction", bt::OutlineKind::Action, {}, 3 + nAvoid},
  };
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(o.nodes[i].id, expected[i].id) << i;
    EXPECT_EQ(o.nodes[i].name, expected[i].name) << i;
    EXPECT_EQ(o.nodes[i].kind, expected[i].kind) << i;
    EXPECT_EQ(o.nodes[i].children, expected[i].children) << i;
    EXPECT_EQ(o.nodes[i].source, expected[i].source) << i;
  }
  EXPECT_EQ(o.nodes[2].subtree, "Carry");
  EXPECT_EQ(o.executable_nodes, 3 + nAvoid + nAttr);  // ReactiveFallback, Mulav, Inverter and the bodies
  ASSERT_EQ(o.nodes[3].ports.size(), 4u);
  EXPECT_EQ(o.nodes[3].ports[0].value, "{vvote}");
  EXPECT_TRUE(o.nodes[3].ports[0].output);
  EXPECT_FALSE(o.nodes[3].ports[1].output);
  EXPECT_EQ(o.nodes[5].ports[0].value, "2.500");

  // Groot 1 (BehaviorTree.CPP 3) names a SubTree by its tree and gives it no ports.
  const auto g1 = outline(doc, xml::BehaviourView::Leaf, xml::OutlineNames::Groot1);
  EXPECT_EQ(g1.nodes[2].name, "Carry");
}

// Groot 2's XML: one <BehaviorTree> per tree instance with BehaviorTree.CPP 4's paths, every
// node with its _uid.
TEST(TreeOutline, Groot2XmlByHand) {
  const auto doc = read(R"(<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <SubTree ID="Carry"/>
      <Porter arg0="1.000"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Carry">
    <Home/>
  </BehaviorTree>
</root>)");
  // Leaf view: uid 1 Sequence, 2 SubTree Carry, 3 Home, 4 Porter.
  const auto o = outline(doc, xml::BehaviourView::Leaf, xml::OutlineNames::Groot2);
  tinyxml2::XMLDocument x;
  ASSERT_EQ(x.Parse(o.xml.c_str()), tinyxml2::XML_SUCCESS) << o.xml;
  const auto* root = x.RootElement();
  EXPECT_STREQ(root->Attribute("BTCPP_format"), "4");
  const auto* mainTree = root->FirstChildElement("BehaviorTree");
  ASSERT_TRUE(mainTree);
  EXPECT_STREQ(mainTree->Attribute("ID"), "MainTree");
  EXPECT_STREQ(mainTree->Attribute("_fullpath"), "");
  const auto* sequence = mainTree->FirstChildElement();
  EXPECT_STREQ(sequence->Name(), "Sequence");
  EXPECT_STREQ(sequence->Attribute("name"), "Sequence");
  EXPECT_EQ(sequence->IntAttribute("_uid"), 1);
  const auto* carry = sequence->FirstChildElement();
  EXPECT_STREQ(carry->Name(), "SubTree");
  EXPECT_STREQ(carry->Attribute("ID"), "Carry");
  EXPECT_STREQ(carry->Attribute("_fullpath"), "Carry::2");
  EXPECT_EQ(carry->IntAttribute("_uid"), 2);
  EXPECT_FALSE(carry->FirstChildElement()) << "a SubTree's nodes are in its own instance";
  const auto* porter = carry->NextSiblingElement();
  EXPECT_STREQ(porter->Name(), "Porter");
  EXPECT_STREQ(porter->Attribute("arg0"), "1.000");
  EXPECT_EQ(porter->IntAttribute("_uid"), 4);
  const auto* carryTree = mainTree->NextSiblingElement("BehaviorTree");
  ASSERT_TRUE(carryTree);
  EXPECT_STREQ(carryTree->Attribute("ID"), "Carry");
  EXPECT_STREQ(carryTree->Attribute("_fullpath"), "Carry::2");
  const auto* home = carryTree->FirstChildElement();
  EXPECT_STREQ(home->Name(), "Home");
  EXPECT_EQ(home->IntAttribute("_uid"), 3);
  EXPECT_FALSE(carryTree->NextSiblingElement("BehaviorTree"));
  EXPECT_TRUE(root->FirstChildElement("TreeNodesModel"));

  // Subtree view: a nested behaviour's instance path is below its caller's.
  const auto sub = outline(read(R"(<BehaviorTree ID="MainTree"><Porter arg0="1.000"/></BehaviorTree>)"),
                           xml::BehaviourView::Subtree, xml::OutlineNames::Groot2);
  tinyxml2::XMLDocument y;
  ASSERT_EQ(y.Parse(sub.xml.c_str()), tinyxml2::XML_SUCCESS) << sub.xml;
  std::vector<std::string> paths;
  for (auto* t = y.RootElement()->FirstChildElement("BehaviorTree"); t; t = t->NextSiblingElement("BehaviorTree"))
    paths.push_back(std::string(t->Attribute("ID")) + " " + t->Attribute("_fullpath"));
  ASSERT_EQ(paths.size(), 3u) << sub.xml;
  EXPECT_EQ(paths[0], "MainTree ");
  EXPECT_EQ(paths[1], "Porter Porter::1");
  const std::uint16_t fixed = [&] {
    for (const auto& n : sub.nodes)
      if (n.subtree == "FixedProbability") return n.uid;
    return std::uint16_t{0};
  }();
  EXPECT_EQ(paths[2], "FixedProbability Porter::1/FixedProbability::" + std::to_string(fixed));
}

}  // namespace
}  // namespace swarmbt
