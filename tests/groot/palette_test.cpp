// The committed Groot palettes are what the node manifest and the shipped library give now.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>

#include <unistd.h>

#include "bt/file_io.h"
#include "tests/groot/groot_checks.h"

namespace swarmbt::testing {
namespace {

const std::string kTemplates = SWARMBT_SOURCE_DIR "/groot_templates/";

std::string paletteFile(xml::GrootVersion v) {
  return kTemplates + (v == xml::GrootVersion::Groot1 ? "palette_groot1.xml" : "palette_groot2.xml");
}

TEST(GrootPalette, CommittedFilesAreUpToDate) {
  for (auto v : {xml::GrootVersion::Groot1, xml::GrootVersion::Groot2}) {
    const auto committed = bt::readTextFile(paletteFile(v));
    ASSERT_TRUE(committed) << paletteFile(v);
    EXPECT_EQ(*committed, xml::writeGrootPalette(shippedLibrary(), v))
        << paletteFile(v) << " is out of date: run cmake --build BUILD --target groot_templates";
  }
}

TEST(GrootPalette, TheProgramWritesTheSameFiles) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("swarmbt_palette_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (int v : {1, 2}) {
    const std::string out = (dir / ("palette" + std::to_string(v) + ".xml")).string();
    const std::string command = "'" SWARMBT_EXE "' groot --palette --groot " + std::to_string(v) + " -o '" + out + "'";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    EXPECT_EQ(bt::readTextFile(out).value_or(""),
              bt::readTextFile(paletteFile(v == 1 ? xml::GrootVersion::Groot1 : xml::GrootVersion::Groot2)).value_or("-"));
  }
  std::filesystem::remove_all(dir);
}

TEST(GrootPalette, DeclaresEveryCustomNodeAndBehaviourOnce) {
  for (auto v : {xml::GrootVersion::Groot1, xml::GrootVersion::Groot2}) {
    tinyxml2::XMLDocument dom;
    ASSERT_EQ(dom.LoadFile(paletteFile(v).c_str()), tinyxml2::XML_SUCCESS);
    const tinyxml2::XMLElement* root = dom.RootElement();
    ASSERT_STREQ(root->Name(), "root");
    if (v == xml::GrootVersion::Groot2)
      EXPECT_STREQ(root->Attribute("BTCPP_format"), "4");
    else
      EXPECT_EQ(root->Attribute("BTCPP_format"), nullptr);
    const tinyxml2::XMLElement* model = root->FirstChildElement("TreeNodesModel");
    ASSERT_TRUE(model);
    std::map<std::string, int> declared;
    for (const tinyxml2::XMLElement* m = model->FirstChildElement(); m; m = m->NextSiblingElement()) {
      checkModelEntry(*m, paletteFile(v));
      ++declared[m->Attribute("ID")];
    }
    std::map<std::string, int> expected;
    for (const nodes::NodeSpec& s : nodes::manifest())
      if (!s.builtin) expected[std::string(s.groot_name)] = 1;
    for (const xml::Behaviour& b : shippedLibrary().all()) expected[b.name] = 1;
    EXPECT_EQ(declared, expected);
    EXPECT_EQ(declared.count("Repeati"), 1u);
    EXPECT_EQ(declared.count("Repeat"), 0u);
    EXPECT_EQ(declared.count("ReactiveSequence"), 0u);
    EXPECT_EQ(declared.count("AlwaysSuccess"), 0u);
  }
}

}  // namespace
}  // namespace swarmbt::testing
