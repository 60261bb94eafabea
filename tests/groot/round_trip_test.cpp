// compact(groot(x)) == fmt(x) for every example tree and for random trees, in every mode
// (inline: == fmt(expand(x))); every written file declares exactly the custom nodes it uses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <unistd.h>

#include "bt/file_io.h"
#include "tests/groot/groot_checks.h"
#include "tests/groot/random_tree.h"
#include "xml/values.h"

namespace swarmbt::testing {
namespace {

/// A strict XML parser (xmllint, one run for all) accepts every file; skipped without xmllint.
void expectStrictXml(const std::vector<std::string>& texts, const std::string& name) {
  if (std::system("xmllint --version >/dev/null 2>&1") != 0) {
    std::cerr << "xmllint not installed (Debian package libxml2-utils): strict check of " << name << " skipped\n";
    return;
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("swarmbt_groot_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::string command = "cd '" + dir.string() + "' && xmllint --noout";
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const std::string file = std::to_string(i) + ".xml";
    std::ofstream(dir / file, std::ios::binary) << texts[i];
    command += " " + file;
  }
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << "xmllint rejects files in " << dir << " (messages above)";
  if (status == 0) std::filesystem::remove_all(dir);
}

void expectRoundTrip(const std::string& text, const std::string& file, std::vector<std::string>& written) {
  const std::string formatted = fmtText(text, file);
  const std::string expanded = expandText(text, file);
  ASSERT_FALSE(formatted.empty()) << file;
  for (const xml::GrootOptions& mode : allGrootModes()) {
    const std::string context = file + " " + modeName(mode);
    const std::string groot = grootText(text, mode, file);
    checkGrootFile(groot, mode.version, context);
    written.push_back(groot);
    const std::string back = compactText(groot, file);
    EXPECT_EQ(back, mode.behaviours == xml::BehaviourView::Inline ? expanded : formatted)
        << context << "\n--- input:\n" << text << "--- groot:\n" << groot;
    // Writing for Groot again gives the same file.
    if (mode.behaviours != xml::BehaviourView::Inline) {
      EXPECT_EQ(grootText(back, mode, file), groot) << context;
    }
  }
}

/// Tree files under examples/: XML whose document element is <root> holding a <BehaviorTree>,
/// or a bare <BehaviorTree> (scenario and configuration files are skipped).
std::vector<std::filesystem::path> exampleTrees() {
  std::vector<std::filesystem::path> trees;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(SWARMBT_SOURCE_DIR "/examples")) {
    if (!entry.is_regular_file() || entry.path().extension() != ".xml") continue;
    tinyxml2::XMLDocument dom;
    if (dom.LoadFile(entry.path().c_str()) != tinyxml2::XML_SUCCESS) continue;
    const tinyxml2::XMLElement* top = dom.RootElement();
    const bool tree = std::strcmp(top->Name(), "BehaviorTree") == 0 ||
                      (std::strcmp(top->Name(), "root") == 0 && top->FirstChildElement("BehaviorTree"));
    if (tree) trees.push_back(entry.path());
  }
  std::sort(trees.begin(), trees.end());
  return trees;
}

TEST(GrootRoundTrip, EveryExampleTree) {
  const auto trees = exampleTrees();
  std::vector<std::string> written;
  ASSERT_FALSE(trees.empty());
  bool exploration = false;
  for (const auto& path : trees) {
    exploration = exploration || path.filename() == "exploration.xml";
    const auto text = bt::readTextFile(path.string());
    ASSERT_TRUE(text) << path;
    expectRoundTrip(*text, path.string(), written);
  }
  EXPECT_TRUE(exploration);
  expectStrictXml(written, "examples");
}

TEST(GrootRoundTrip, TheTestSample) {
  const auto text = bt::readTextFile(SWARMBT_SOURCE_DIR "/tests/data/groot/sample.xml");
  ASSERT_TRUE(text);
  std::vector<std::string> written;
  expectRoundTrip(*text, "sample.xml", written);
}

TEST(GrootRoundTrip, RandomTrees) {
  bt::Rng rng(20240611);
  RandomTreeFile generator(rng, shippedLibrary());
  int subtrees = 0, repeats = 0;
  std::vector<std::string> written;
  for (int i = 0; i < 300; ++i) {
    const std::string text = generator.file();
    const std::string file = "random" + std::to_string(i) + ".xml";
    subtrees += text.find("<SubTree") != std::string::npos;
    repeats += text.find("<Repeat") != std::string::npos;
    expectRoundTrip(text, file, written);
    if (::testing::Test::HasFailure()) break;  // one failing tree tells enough
  }
  // The generator covers what it should.
  EXPECT_GT(subtrees, 30);
  EXPECT_GT(repeats, 30);
  expectStrictXml(written, "random");
}

TEST(GrootRoundTrip, EveryBehaviourWithEdgeArguments) {
  // Each behaviour of the library alone, with its arguments at the ends of their ranges.
  std::vector<std::string> written;
  for (const xml::Behaviour& b : shippedLibrary().all()) {
    for (int end = 0; end < 2; ++end) {
      std::string element = "<" + b.name;
      for (std::size_t i = 0; i < b.params.size(); ++i) {
        const nodes::ArgTypeInfo& info = nodes::info(b.params[i]);
        const double v = end == 0 ? info.min : info.max;
        element += " arg" + std::to_string(i) + "=\"" + xml::formatLiteral(b.params[i], v) + "\"";
      }
      element += "/>";
      expectRoundTrip("<root><BehaviorTree ID=\"T\"><Sequence>" + element + element + "</Sequence></BehaviorTree></root>",
                      b.name + ".xml", written);
    }
  }
  expectStrictXml(written, "behaviours");
}

}  // namespace
}  // namespace swarmbt::testing
