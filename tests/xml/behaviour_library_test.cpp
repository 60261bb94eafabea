// The behaviour library (xml/behaviour_library.h): the shipped nodes/behaviours.xml loads
// without a problem and declares the behaviours of SPEC §6; user files add behaviours that
// trees can use; a bad user file is refused as a whole with every problem named.
#include "xml/behaviour_library.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bt/file_io.h"
#include "nodes/shipped_behaviours.h"
#include "tests/xml/xml_test_util.h"

namespace swarmbt {
namespace {

using nodes::ArgType;
using nodes::NodeKind;
using xml::BehaviourLibrary;
using xml::GpUse;
using Lines = std::vector<std::string>;

/// The problems of loading `text` as the user file mine.xml after the shipped library.
Lines loadProblems(const std::string& text, BehaviourLibrary* into = nullptr) {
  BehaviourLibrary local = BehaviourLibrary::shipped();
  BehaviourLibrary& library = into ? *into : local;
  bt::Diagnostics out;
  const bool ok = library.load(text, "mine.xml", out);
  Lines lines;
  for (const auto& d : out) lines.push_back(d.format());
  if (ok != out.empty()) lines.push_back(ok ? "(loaded despite the diagnostics)" : "(refused without a diagnostic)");
  return lines;
}

TEST(BehaviourLibraryTest, TheShippedFileLoadsWithoutAProblem) {
  BehaviourLibrary library;
  bt::Diagnostics out;
  EXPECT_TRUE(library.load(nodes::shippedBehavioursXml(), std::string(nodes::kShippedBehavioursName), out));
  EXPECT_TRUE(out.empty()) << bt::formatAll(out);
  EXPECT_EQ(library.all().size(), BehaviourLibrary::shipped().all().size());
}

TEST(BehaviourLibraryTest, TheShippedFileIsTheOneInTheSourceTree) {
  const auto text = bt::readTextFile(std::string(SWARMBT_SOURCE_DIR) + "/nodes/behaviours.xml");
  ASSERT_TRUE(text);
  EXPECT_EQ(std::string(nodes::shippedBehavioursXml()), *text);
}

struct Declared {
  const char* name;
  NodeKind kind;
  std::vector<ArgType> params;
  GpUse gp;
};

TEST(BehaviourLibraryTest, TheShippedBehavioursAreThoseOfSpec6) {
  const std::vector<Declared> expected{
      {"Exploration", NodeKind::Action, {}, GpUse::Default},
      {"Stop", NodeKind::Action, {}, GpUse::Default},
      {"Attraction", NodeKind::Action, {ArgType::F5}, GpUse::Default},
      {"Recruitment", NodeKind::Action, {ArgType::F5}, GpUse::Default},
      {"Position", NodeKind::Action, {}, GpUse::Default},
      {"Home", NodeKind::Action, {}, GpUse::Default},
      {"NeighbourCount", NodeKind::Condition, {ArgType::Fx53, ArgType::Fx53}, GpUse::Default},
      {"RecruiterCount", NodeKind::Condition, {ArgType::Fx53, ArgType::Fx53}, GpUse::Default},
      {"FixedProbability", NodeKind::Condition, {ArgType::Fx53}, GpUse::Default},
      {"Porter", NodeKind::Condition, {ArgType::Fx53}, GpUse::Default},
      {"Nest", NodeKind::Condition, {ArgType::Fx53}, GpUse::Default},
      {"LiftingPoint", NodeKind::Condition, {ArgType::Fx53}, GpUse::Default},
      {"Item", NodeKind::Condition, {ArgType::Fx53}, GpUse::Default},
      {"Avoidance", NodeKind::Action, {}, GpUse::Never},
      {"Pick", NodeKind::Action, {}, GpUse::Optional},
      {"Place", NodeKind::Action, {}, GpUse::Optional},
  };
  const BehaviourLibrary& library = test_support::shippedLibrary();
  ASSERT_EQ(library.all().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const xml::Behaviour& b = library.all()[i];
    EXPECT_EQ(b.name, expected[i].name);
    EXPECT_EQ(b.kind, expected[i].kind) << b.name;
    EXPECT_EQ(b.params, expected[i].params) << b.name;
    EXPECT_EQ(b.param_descriptions.size(), b.params.size()) << b.name;
    EXPECT_EQ(b.gp, expected[i].gp) << b.name;
    EXPECT_FALSE(b.description.empty()) << b.name;
    EXPECT_EQ(b.file, "nodes/behaviours.xml");
    EXPECT_GT(b.line, 0);
    ASSERT_NE(b.body, nullptr) << b.name;
    EXPECT_EQ(library.find(expected[i].name), &b);
  }
  EXPECT_EQ(library.find("Mulav"), nullptr);
  EXPECT_EQ(library.find("Nothing"), nullptr);
  EXPECT_EQ(library.find("attraction"), nullptr);  // names are case-sensitive
}

TEST(BehaviourLibraryTest, ParameterDescriptionsFollowTheTypeCode) {
  const xml::Behaviour* b = test_support::shippedLibrary().find("NeighbourCount");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->param_descriptions, (std::vector<std::string>{"steepness k (k < 0: inverted)", "centre l"}));
}

const char* kUserFile = R"(<root>
  <!-- A user's own behaviours: the same form as nodes/behaviours.xml. -->
  <BehaviorTree ID="Wander" kind="Action" arg0="f5: strength" description="towards neighbours, then straight on">
    <ReactiveFallback>
      <Mulav arg0="{vvote}" arg1="{vzero}" arg2="$arg0" arg3="{vattr}"/>
      <Movcv arg0="{vvote}" arg1="0"/>
    </ReactiveFallback>
  </BehaviorTree>
  <BehaviorTree ID="Lonely" kind="Condition" gp="optional" arg0="fx53: b">
    <Sequence>
      <NeighbourCount arg0="-15" arg1="0.5"/>
      <FixedProbability arg0="$arg0"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="UsesLater" arg0="i8: turn">
    <Later arg0="$arg0"/>
  </BehaviorTree>
  <BehaviorTree ID="Later" arg0="angle8: direction">
    <Movcv arg0="{vvote}" arg1="$arg0"/>
  </BehaviorTree>
</root>
)";

TEST(BehaviourLibraryTest, AUserFileAddsBehavioursThatTreesCanUse) {
  BehaviourLibrary library = BehaviourLibrary::shipped();
  const xml::Behaviour* attraction = library.find("Attraction");
  EXPECT_TRUE(loadProblems(kUserFile, &library).empty());
  EXPECT_EQ(library.find("Attraction"), attraction);  // earlier pointers stay valid
  ASSERT_NE(library.find("Wander"), nullptr);
  EXPECT_EQ(library.find("Wander")->params, std::vector<ArgType>{ArgType::F5});
  EXPECT_EQ(library.find("Wander")->file, "mine.xml");
  EXPECT_EQ(library.find("Wander")->line, 3);
  EXPECT_EQ(library.find("Lonely")->kind, NodeKind::Condition);
  EXPECT_EQ(library.find("Lonely")->gp, GpUse::Optional);
  EXPECT_EQ(library.find("UsesLater")->kind, NodeKind::Action);  // the default kind

  const std::string tree = "<BehaviorTree><ReactiveSequence><Lonely arg0=\"15.875\"/><Wander arg0=\"-2\"/>"
                           "<UsesLater arg0=\"64\"/></ReactiveSequence></BehaviorTree>";
  EXPECT_EQ(test_support::canonical(tree, library), test_support::mainTreeDocument(R"(<ReactiveSequence>
  <Lonely arg0="15.875"/>
  <Wander arg0="-2.000"/>
  <UsesLater arg0="64"/>
</ReactiveSequence>
)"));
  EXPECT_EQ(test_support::expanded(tree, library), test_support::mainTreeDocument(R"(<ReactiveSequence>
  <Sequence>
    <Ifprob arg0="{sn}" arg1="-15.000" arg2="0.500"/>
    <Ifprob arg0="{szero}" arg1="-0.250" arg2="15.875"/>
  </Sequence>
  <ReactiveFallback>
    <Mulav arg0="{vvote}" arg1="{vzero}" arg2="-2.000" arg3="{vattr}"/>
    <Movcv arg0="{vvote}" arg1="0"/>
  </ReactiveFallback>
  <Movcv arg0="{vvote}" arg1="64"/>
</ReactiveSequence>
)"));
  // The tree runs: no neighbour, so Lonely succeeds with probability ~β(15.875) = 0.98.
  auto built = test_support::buildGood(tree, 1, library);
  ASSERT_TRUE(built);
  EXPECT_EQ(built->tick(), bt::Status::Running);  // Wander voted; UsesLater's vote waits (SPEC §4)
  test_support::expectVec(built->blackboard().vector(nodes::kVvote), {-2, 0});
}

TEST(BehaviourLibraryTest, TheShippedLibraryAloneDoesNotKnowUserBehaviours) {
  EXPECT_EQ(test_support::readProblems("<BehaviorTree><Wander arg0=\"1\"/></BehaviorTree>", "t.xml"),
            Lines{"t.xml:1: /BehaviorTree[MainTree]/Wander: unknown node <Wander>"});
}

TEST(BehaviourLibraryTest, LoadFileReadsFromDiskAndNamesAMissingFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("swarmbt-xmltests-lib-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "mine.xml").string();
  ASSERT_TRUE(bt::writeFileAtomic(path, kUserFile));
  BehaviourLibrary library = BehaviourLibrary::shipped();
  bt::Diagnostics out;
  EXPECT_TRUE(library.loadFile(path, out));
  EXPECT_TRUE(out.empty()) << bt::formatAll(out);
  ASSERT_NE(library.find("Wander"), nullptr);
  EXPECT_EQ(library.find("Wander")->file, path);
  EXPECT_FALSE(library.loadFile((dir / "none.xml").string(), out));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].format(), (dir / "none.xml").string() + ": cannot read the behaviour library: No such file or directory");
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------- bad user files

TEST(BehaviourLibraryTest, AnUnknownNodeInABody) {
  EXPECT_EQ(loadProblems(R"(<root>
  <BehaviorTree ID="Bad">
    <Sequence>
      <Mulavx arg0="{vvote}"/>
    </Sequence>
  </BehaviorTree>
</root>)"),
            Lines{"mine.xml:4: /BehaviorTree[Bad]/Sequence/Mulavx: unknown node <Mulavx> (did you mean Mulav?)"});
}

TEST(BehaviourLibraryTest, ABadTypeCode) {
  EXPECT_EQ(loadProblems(R"(<root>
  <BehaviorTree ID="Bad" arg0="q7: what">
    <AlwaysSuccess/>
  </BehaviorTree>
</root>)"),
            Lines{"mine.xml:2: /BehaviorTree[Bad]: arg0 must start with a literal type (i8, angle8, fx53, f32, f5, n100), got \"q7\""});
  // Entries are not parameters: a behaviour's arguments are literals.
  EXPECT_EQ(loadProblems(R"(<root>
  <BehaviorTree ID="Bad" arg0="f5" arg1="V!: target">
    <AlwaysSuccess/>
  </BehaviorTree>
</root>)"),
            Lines{"mine.xml:2: /BehaviorTree[Bad]: arg1 must start with a literal type (i8, angle8, fx53, f32, f5, n100), got \"V!\""});
}

TEST(BehaviourLibraryTest, ASelfRecursiveBehaviour) {
  EXPECT_EQ(loadProblems(R"(<root>
  <BehaviorTree ID="Loop">
    <Sequence>
      <Stop/>
      <Loop/>
    </Sequence>
  </BehaviorTree>
</root>)"),
            Lines{"mine.xml:5: /BehaviorTree[Loop]/Sequence/Loop: behaviour Loop uses itself (Loop -> Loop)"});
  EXPECT_EQ(loadProblems(R"(<root>
  <BehaviorTree ID="PingA"><PingB/></BehaviorTree>
  <BehaviorTree ID="PingB"><PingA/></BehaviorTree>
</root>)"),
            (Lines{"mine.xml:3: /BehaviorTree[PingB]/PingA: behaviour PingA uses itself (PingA -> PingB -> PingA)",
                   "mine.xml:2: /BehaviorTree[PingA]/PingB: behaviour PingB uses itself (PingB -> PingA -> PingB)"}));
}

TEST(BehaviourLibraryTest, ASubTreeInABodyIsRefused) {
  // A body lives in the library file: a SubTree there would name a behaviour, and one naming
  // its own behaviour recursed for ever when the tree was expanded.
  EXPECT_EQ(loadProblems(R"(<root>
  <BehaviorTree ID="Again">
    <Sequence>
      <SubTree ID="Again"/>
    </Sequence>
  </BehaviorTree>
</root>)"),
            Lines{"mine.xml:4: /BehaviorTree[Again]/Sequence/SubTree: a behaviour body cannot hold a SubTree: use the "
                  "behaviour by its name"});
}

TEST(BehaviourLibraryTest, BadPlaceholdersAndArgumentsInABody) {
  EXPECT_EQ(loadProblems(R"(<root>
  <BehaviorTree ID="Bad3" arg0="f5">
    <Mulav arg0="{vvote}" arg1="{vzero}" arg2="$arg1" arg3="{vattr}"/>
  </BehaviorTree>
  <BehaviorTree ID="Bad4" arg0="f5">
    <Mulav arg0="{vvote}" arg1="{vzero}" arg2="$arg0" arg3="{vprox}" arg4="1"/>
  </BehaviorTree>
  <BehaviorTree ID="Bad5">
    <FixedProbability arg0="0.3"/>
  </BehaviorTree>
  <BehaviorTree ID="Bad6">
    <Movcv arg0="{vhome}" arg1="0"/>
  </BehaviorTree>
</root>)"),
            (Lines{"mine.xml:3: /BehaviorTree[Bad3]/Mulav: arg2: placeholder \"$arg1\" names no parameter of the behaviour",
                   "mine.xml:6: /BehaviorTree[Bad4]/Mulav: unexpected attribute arg4: Mulav takes 4 arguments (arg0..arg3)",
                   "mine.xml:9: /BehaviorTree[Bad5]/FixedProbability: arg0 must be a multiple of 0.125 (5.3 fixed point), "
                   "got \"0.3\"; the nearest legal values are 0.250 and 0.375",
                   "mine.xml:12: /BehaviorTree[Bad6]/Movcv: arg0 is written, but {vhome} is read-only"}));
}

TEST(BehaviourLibraryTest, BadDeclarations) {
  EXPECT_EQ(loadProblems(R"(<root>
  <BehaviorTree ID="Mulav"><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree ID="Exploration"><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree ID="Two"><AlwaysSuccess/><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree ID="K" kind="Decorator"><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree ID="G" gp="always"><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree ID="U" colour="red"><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree ID="Dup"><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree ID="Dup"><AlwaysSuccess/></BehaviorTree>
  <Other/>
</root>)"),
            (Lines{"mine.xml:2: /BehaviorTree[Mulav]: behaviour Mulav has the name of a primitive node",
                   "mine.xml:3: /BehaviorTree[Exploration]: behaviour Exploration is already defined at nodes/behaviours.xml:" +
                       std::to_string(test_support::shippedLibrary().find("Exploration")->line),
                   "mine.xml:4: /BehaviorTree[Two]: behaviour Two must have exactly one child (its body), has 2",
                   "mine.xml:5: /BehaviorTree[K]: kind must be Action or Condition, got \"Decorator\"",
                   "mine.xml:6: /BehaviorTree[G]: gp must be \"never\" or \"optional\", got \"always\"",
                   "mine.xml:7: /BehaviorTree: a behaviour needs an ID",
                   "mine.xml:8: /BehaviorTree[U]: unknown attribute colour on a behaviour",
                   "mine.xml:10: /BehaviorTree[Dup]: behaviour Dup is already defined at mine.xml:9",
                   "mine.xml:11: /Other: unexpected element <Other> in a behaviour library"}));
}

TEST(BehaviourLibraryTest, ALabelThatLooksLikeAPlaceholderIsKeptByExpand) {
  // Labels are not arguments: "$argument" or "$arg7" in a name= of a body is no placeholder.
  BehaviourLibrary library = BehaviourLibrary::shipped();
  EXPECT_TRUE(loadProblems(R"(<root>
  <BehaviorTree ID="Labelled" arg0="f5">
    <Sequence name="$argument">
      <Mulav name="$arg7" arg0="{vvote}" arg1="{vzero}" arg2="$arg0" arg3="{vattr}"/>
    </Sequence>
  </BehaviorTree>
</root>)",
                           &library)
                  .empty());
  EXPECT_EQ(test_support::expanded("<BehaviorTree><Labelled arg0=\"1.5\"/></BehaviorTree>", library),
            test_support::mainTreeDocument(R"(<Sequence name="$argument">
  <Mulav name="$arg7" arg0="{vvote}" arg1="{vzero}" arg2="1.500" arg3="{vattr}"/>
</Sequence>
)"));
}

TEST(BehaviourLibraryTest, AHugeArgumentNumberIsAnUnknownAttributeNotACrash) {
  EXPECT_EQ(loadProblems(R"(<root>
  <BehaviorTree ID="Big" arg0="f5" arg99999999999999999999999="f5"><AlwaysSuccess/></BehaviorTree>
</root>)"),
            Lines{"mine.xml:2: /BehaviorTree[Big]: unknown attribute arg99999999999999999999999 on a behaviour"});
}

TEST(BehaviourLibraryTest, NotALibraryFile) {
  EXPECT_EQ(loadProblems("<BehaviorTree ID=\"A\"><Stop/></BehaviorTree>"),
            Lines{"mine.xml:1: /BehaviorTree[A]: a behaviour library is a <root> of <BehaviorTree ID=...> elements"});
  EXPECT_EQ(loadProblems("<root>\n<BehaviorTree ID=\"A\">\n</root>"),
            Lines{"mine.xml:2: malformed XML: a closing tag does not match its opening tag"});
  EXPECT_EQ(loadProblems(""), Lines{"mine.xml: empty file: expected an XML document with <root> or <BehaviorTree>"});
  EXPECT_EQ(loadProblems("<!-- nothing -->"),
            Lines{"mine.xml: no element in the file: a behaviour library is a <root> of <BehaviorTree ID=...> elements"});
}

TEST(BehaviourLibraryTest, ARefusedFileAddsNothing) {
  BehaviourLibrary library = BehaviourLibrary::shipped();
  const std::size_t before = library.all().size();
  const Lines problems = loadProblems(R"(<root>
  <BehaviorTree ID="Good"><Stop/></BehaviorTree>
  <BehaviorTree ID="Bad"><Zorglub/></BehaviorTree>
</root>)",
                                      &library);
  EXPECT_EQ(problems, Lines{"mine.xml:3: /BehaviorTree[Bad]/Zorglub: unknown node <Zorglub>"});
  EXPECT_EQ(library.all().size(), before);
  EXPECT_EQ(library.find("Good"), nullptr);
  // The library still works, and the good part can be loaded on its own.
  EXPECT_TRUE(loadProblems("<root><BehaviorTree ID=\"Good\"><Stop/></BehaviorTree></root>", &library).empty());
  EXPECT_NE(library.find("Good"), nullptr);
}

}  // namespace
}  // namespace swarmbt

namespace swarmbt::xml {
namespace {

TEST(PlaceholderTest, OnlyDollarArgNIsAPlaceholder) {
  EXPECT_EQ(placeholderIndex("$arg0"), 0);
  EXPECT_EQ(placeholderIndex("$arg12"), 12);
  for (const char* text : {"$arg", "$argument", "$arg1x", "arg0", "{vvote}", "$ARG0", "", "$arg99999999999"})
    EXPECT_EQ(placeholderIndex(text), -1) << text;
  const std::vector<std::string> args{"2.500", "{sn}"};
  EXPECT_EQ(substitutePlaceholder("$arg1", &args), "{sn}");
  EXPECT_EQ(substitutePlaceholder("$arg2", &args), "$arg2");  // no such argument: as written
  EXPECT_EQ(substitutePlaceholder("$arg0", nullptr), "$arg0");
  EXPECT_EQ(substitutePlaceholder("-5.000", &args), "-5.000");
}

}  // namespace
}  // namespace swarmbt::xml
