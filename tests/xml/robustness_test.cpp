// Nothing crashes on garbage: random byte strings and random mutations of valid files go
// through readTreeText (and, for behaviour files, BehaviourLibrary::load). Each gives either
// diagnostics or a document; a document read without problems is formatted, re-read (the
// canonical text is a fixed point), expanded and built, and the built tree ticks.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bt/file_io.h"
#include "bt/random.h"
#include "nodes/shipped_behaviours.h"
#include "tests/xml/xml_test_util.h"

namespace swarmbt {
namespace {

using test_support::shippedLibrary;

std::string fixture(const std::string& name) {
  return bt::readTextFile(std::string(SWARMBT_SOURCE_DIR) + "/tests/data/xml/" + name).value_or("");
}

/// Pieces that make mutations reach deeper than the XML parser.
const std::vector<std::string> kTokens = {
    "<", ">", "/>", "</", "\"", "=", "{", "}", "[", "]", ";", "$arg0", "$arg9", "$argument", "arg0", "arg1",
    "arg01", "arg99999999999999999999", "{vprox}", "{vvote}", "{sn}", "{nope}", "-16.5", "15.875", "1e999", "0.0995",
    "-0", "127", "-129", "nan", "<SubTree ID=\"Search\"/>", "<SubTree ID=\"Controller\"/>", "<SubTree/>",
    "<Stop/>", "<Exploration/>", "<Attraction arg0=\"2\"/>", "<Sequence>", "</Sequence>", "<Inverter>",
    "</Inverter>", "<Repeat arg0=\"2\">", "</Repeat>", "<Action ID=\"Mulav\"", "<Control ID=\"Sequence\">",
    "</Control>", "<Decorator ID=\"Repeati\" num_cycles=\"3\">", "</Decorator>", "<BehaviorTree ID=\"X\">",
    "</BehaviorTree>", "<root>", "</root>", "name=\"x\"", "name=\"Mulav\"", "<!--", "-->", "<?xml version=\"1.0\"?>",
    "&amp;", "&lt;", "&#0;", "&#xFFFFFF;", "<![CDATA[x]]>", "main_tree_to_execute=\"Search\"", "BTCPP_format=\"4\"",
    "<TreeNodesModel/>", "_autoremap=\"true\"", "\xff", std::string("\0", 1), "\n", " ",
};

std::string randomBytes(bt::Rng& rng) {
  std::string s;
  const auto n = rng.uniformInt(0, 200);
  for (std::int64_t i = 0; i < n; ++i) {
    if (rng.uniform() < 0.3)
      s += kTokens[static_cast<std::size_t>(rng.uniformInt(0, static_cast<std::int64_t>(kTokens.size()) - 1))];
    else
      s += static_cast<char>(rng.uniformInt(0, 255));
  }
  return s;
}

std::string mutate(std::string s, bt::Rng& rng) {
  const int edits = static_cast<int>(rng.uniformInt(1, 4));
  for (int k = 0; k < edits; ++k) {
    const auto size = static_cast<std::int64_t>(s.size());
    const auto at = static_cast<std::size_t>(rng.uniformInt(0, size));
    const auto len = static_cast<std::size_t>(rng.uniformInt(0, std::min<std::int64_t>(40, size - static_cast<std::int64_t>(at))));
    switch (rng.uniformInt(0, 4)) {
      case 0: s.erase(at, len); break;  // delete a range
      case 1:
        s.insert(at, kTokens[static_cast<std::size_t>(rng.uniformInt(0, static_cast<std::int64_t>(kTokens.size()) - 1))]);
        break;
      case 2: s.insert(at, s.substr(at, len)); break;  // duplicate a range
      case 3:
        if (at < s.size()) s[at] = static_cast<char>(rng.uniformInt(0, 255));
        break;
      default: {  // move a range elsewhere
        const std::string piece = s.substr(at, len);
        s.erase(at, len);
        s.insert(static_cast<std::size_t>(rng.uniformInt(0, static_cast<std::int64_t>(s.size()))), piece);
      }
    }
  }
  return s;
}

/// Reads one input; a good document must survive everything the tools do with it.
/// Returns whether it was good.
bool exercise(const std::string& text, const xml::BehaviourLibrary& library) {
  bt::Diagnostics out;
  const auto doc = xml::readTreeText(text, "fuzz.xml", library, out);
  if (!doc) {
    EXPECT_FALSE(out.empty()) << "no document and no diagnostic for:\n" << text;
    for (const auto& d : out) EXPECT_FALSE(d.message.empty());
    return false;
  }
  EXPECT_TRUE(out.empty()) << bt::formatAll(out);
  const std::string once = xml::writeCanonical(*doc, library);
  bt::Diagnostics again;
  const auto reread = xml::readTreeText(once, "fuzz.xml", library, again);
  EXPECT_TRUE(reread.has_value()) << "the canonical text of an accepted file is refused:\n"
                                  << bt::formatAll(again) << "input:\n" << text << "\ncanonical:\n" << once;
  if (reread) {
    EXPECT_EQ(xml::writeCanonical(*reread, library), once) << "input:\n" << text;
  }
  bt::Diagnostics buildProblems;
  auto tree = xml::buildTree(*doc, library, 1, buildProblems);
  EXPECT_TRUE(tree != nullptr) << "checked but not built:\n" << bt::formatAll(buildProblems) << "input:\n" << text;
  if (tree)
    for (int t = 0; t < 3; ++t) tree->tick();
  const xml::TreeDocument expanded = xml::expandDocument(*doc, library);
  bt::Diagnostics expandProblems;
  const auto expandedAgain = xml::readTreeText(xml::writeCanonical(expanded, library), "fuzz.xml", library, expandProblems);
  EXPECT_TRUE(expandedAgain.has_value()) << "the expansion is refused:\n" << bt::formatAll(expandProblems) << text;
  return true;
}

TEST(RobustnessTest, RandomBytesGiveDiagnosticsNotCrashes) {
  bt::Rng rng(2024);
  for (int i = 0; i < 400; ++i) exercise(randomBytes(rng), shippedLibrary());
}

TEST(RobustnessTest, MutatedValidFilesGiveDiagnosticsOrGoodDocuments) {
  bt::Rng rng(7);
  const std::vector<std::string> seeds{fixture("canonical.xml"), fixture("explicit_v4.xml"), fixture("groot1_v3.xml")};
  for (const auto& s : seeds) ASSERT_FALSE(s.empty());
  int good = 0;
  for (int i = 0; i < 900; ++i) good += exercise(mutate(seeds[static_cast<std::size_t>(i) % seeds.size()], rng), shippedLibrary());
  // Some mutations leave a valid tree (inside comments, duplicated subtrees, ...): those
  // went through the whole chain above.
  EXPECT_GT(good, 30);
  EXPECT_LT(good, 900);
}

TEST(RobustnessTest, MutatedBehaviourLibrariesAreLoadedOrRefusedAndTheirBehavioursExpand) {
  bt::Rng rng(11);
  const std::string shipped(nodes::shippedBehavioursXml());
  // A user file: the shipped behaviours renamed, so that they do not clash with the originals.
  std::string user = shipped;
  for (std::size_t at = user.find("ID=\""); at != std::string::npos; at = user.find("ID=\"", at + 1))
    user.insert(at + 4, "My");
  {
    xml::BehaviourLibrary library = xml::BehaviourLibrary::shipped();
    bt::Diagnostics out;
    ASSERT_TRUE(library.load(user, "mine.xml", out)) << bt::formatAll(out);
  }
  int loaded = 0;
  for (int i = 0; i < 300; ++i) {
    xml::BehaviourLibrary library = xml::BehaviourLibrary::shipped();
    const std::size_t before = library.all().size();
    bt::Diagnostics out;
    const std::string text = mutate(user, rng);
    const bool ok = library.load(text, "mine.xml", out);
    EXPECT_EQ(ok, out.empty()) << bt::formatAll(out);
    if (!ok) {
      EXPECT_EQ(library.all().size(), before);
      continue;
    }
    ++loaded;
    // Use every behaviour of the file, with its sample arguments, in one tree.
    std::string body = "<Sequence>\n";
    for (std::size_t b = before; b < library.all().size(); ++b) {
      const xml::Behaviour& behaviour = library.all()[b];
      body += "<ForceSuccess><" + behaviour.name;
      for (std::size_t p = 0; p < behaviour.params.size(); ++p)
        body += " arg" + std::to_string(p) + "=\"" + (nodes::info(behaviour.params[p]).integer ? "1" : "0.000") + "\"";
      body += "/></ForceSuccess>\n";
    }
    body += "<Stop/>\n</Sequence>";
    bt::Diagnostics treeProblems;
    const std::string tree = "<BehaviorTree>" + body + "</BehaviorTree>";
    const auto doc = xml::readTreeText(tree, "t.xml", library, treeProblems);
    if (!doc) continue;  // e.g. a parameter type changed to one that refuses the sample
    exercise(tree, library);
  }
  EXPECT_GT(loaded, 10);
}

}  // namespace
}  // namespace swarmbt
