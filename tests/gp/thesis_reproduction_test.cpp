// The thesis setup reproduces the results it gave before the options of issue 9 existed
// (objective, validation, insertion, distinct, bloat, budget): tests/data/gp/thesis-reference
// holds two short runs of `swarmbt evolve` with the default (thesis) configuration, made by the
// binary of commit 5e73eb9, and the same commands must give the same population files, the
// same best.xml and the same generations.csv (the first nine columns: the seconds column and the
// columns added after it aside).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "gp_fixture.h"

namespace swarmbt {
namespace {

namespace fs = std::filesystem;
using test_support::freshDir;
using test_support::readFile;

const fs::path kReference = fs::path(SWARMBT_SOURCE_DIR) / "tests/data/gp/thesis-reference";

/// Each line's first `columns` comma-separated fields.
std::string firstColumns(const std::string& csv, int columns) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::size_t end = 0;
    for (int k = 0; k < columns && end != std::string::npos; ++k) end = line.find(',', end == 0 ? 0 : end + 1);
    out += line.substr(0, end) + "\n";
  }
  return out;
}

void expectReproduced(const std::string& name, const std::string& args, int generations) {
  const fs::path dir = freshDir("reproduce_" + name);
  fs::remove_all(dir);
  const std::string command = std::string(SWARMBT_EXE) + " evolve " + args + " --out " + dir.string() +
                              " >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const fs::path ref = kReference / name;
  EXPECT_EQ(firstColumns(readFile(dir / "generations.csv"), 9), firstColumns(readFile(ref / "generations.csv"), 9));
  EXPECT_NE(readFile(ref / "generations.csv").find("\n1,"), std::string::npos);  // the reference is there
  EXPECT_EQ(readFile(dir / "best.xml"), readFile(ref / "best.xml"));
  for (int g = 0; g < generations; ++g) {
    char file[32];
    std::snprintf(file, sizeof file, "gen-%04d.xml", g);
    EXPECT_EQ(readFile(dir / "population" / file), readFile(ref / file)) << file;
  }
}

TEST(ThesisReproduction, FromRandomTrees) {
  expectReproduced("random", "--generations 4 --population 8 --evals 2 --seed 5 --threads 2", 4);
}

TEST(ThesisReproduction, FromTheSeedTree) {
  expectReproduced("seeded",
                   "--seed-tree " + std::string(SWARMBT_SOURCE_DIR) +
                       "/examples/gp/seed.xml --generations 3 --population 6 --evals 1 --seed 2 --threads 1",
                   3);
}

}  // namespace
}  // namespace swarmbt
