#pragma once
// Shared helpers of the GP tests: the shipped library, the thesis primitive set, a stub
// fitness that needs no physics, and file helpers for the run-folder tests.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "bt/random.h"
#include "gp/config.h"
#include "gp/evaluation.h"
#include "gp/primitive_set.h"
#include "gp/run.h"
#include "xml/behaviour_library.h"

namespace swarmbt::test_support {

inline const xml::BehaviourLibrary& library() {
  static const xml::BehaviourLibrary lib = xml::BehaviourLibrary::shipped();
  return lib;
}

inline const gp::PrimitiveSet& thesisSet() {
  static const gp::PrimitiveSet set = [] {
    bt::Diagnostics out;
    auto s = gp::PrimitiveSet::make(gp::thesisConfig().primitives, library(), out);
    if (!s) throw std::runtime_error(bt::formatAll(out));
    return *s;
  }();
  return set;
}

inline int countElements(const tinyxml2::XMLElement& e, const char* name) {
  int n = std::strcmp(e.Name(), name) == 0 ? 1 : 0;
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) n += countElements(*c, name);
  return n;
}
inline int countAll(const tinyxml2::XMLElement& e) {
  int n = 1;
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) n += countAll(*c);
  return n;
}

/// A deterministic fitness of the controller's exact XML and the seed: rewards some behaviours,
/// punishes size a little, plus seeded noise. Thread-safe (no shared state).
inline gp::FitnessResult stubFitness(const tinyxml2::XMLElement& controller, std::uint64_t seed) {
  tinyxml2::XMLPrinter printer(nullptr, true);
  controller.Accept(&printer);
  const std::string text = printer.CStr();
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  bt::Rng rng(h ^ seed);
  const double f = 0.4 * countElements(controller, "Position") + 0.3 * countElements(controller, "Home") +
                   0.2 * countElements(controller, "Attraction") - 0.02 * countAll(controller) + 0.5 * rng.uniform();
  return {f, (f + 3.0) / 9.0, countElements(controller, "Home") > 0 ? 1.0 : 0.0};
}

/// A small validated run of the thesis primitive set for the stub fitness: 12 individuals, 3
/// simulations each, insertion and deletion, distinct offspring, a size limit, the top 2 of each
/// generation validated on 4 seeds.
inline gp::GpConfig smallValidatedConfig(int generations, int threads) {
  gp::GpConfig c = gp::thesisConfig();
  c.generations = generations;
  c.population = 12;
  c.evals = 3;
  c.threads = threads;
  c.seed = 91;
  c.elite = 2;
  c.init_depth_min = 1;
  c.init_depth_max = 3;
  c.p_subtree = 0.3;
  c.p_insert = 0.3;
  c.p_delete = 0.2;
  c.distinct = true;
  c.parsimony = "none";
  c.max_size = 25;
  c.validation_top = 2;
  c.validation_seeds = 4;
  return c;
}

/// A generations.csv text (or state.xml's <row>s) with the seconds column (the 10th) blanked.
inline std::string withoutSecondsColumn(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::size_t from = 0;
    for (int commas = 0; commas < 9 && from != std::string::npos; ++commas) from = line.find(',', from == 0 ? 0 : from + 1);
    if (from != std::string::npos) {
      const std::size_t to = line.find_first_of(",<", from + 1);
      line.erase(from + 1, (to == std::string::npos ? line.size() : to) - from - 1);
    }
    out += line + "\n";
  }
  return out;
}

inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void writeFile(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

/// A fresh empty folder under the test temp dir.
inline std::filesystem::path freshDir(const std::string& name) {
  // The process id keeps tests that ctest runs in parallel apart.
  const auto dir = std::filesystem::path(::testing::TempDir()) /
                   ("swarmbt_gp_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// An evolution into `dir` with the thesis primitive set and the stub fitness.
inline gp::RunOutcome runWithStub(const std::filesystem::path& dir, const gp::GpConfig& config, bool resume,
                                  std::function<bool(const gp::GenerationSummary&)> on_generation = {}) {
  gp::RunSettings s;
  s.config = config;
  s.primitives = &thesisSet();
  s.fitness = stubFitness;
  s.out_dir = dir.string();
  s.resume = resume;
  s.on_generation = std::move(on_generation);
  return gp::runEvolution(s);
}

/// Every file of a run folder, with the time-dependent parts (the seconds column and the
/// state's seconds attribute) blanked; config.xml left out (it names the thread count).
inline std::map<std::string, std::string> runFolderContents(const std::filesystem::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = std::filesystem::relative(e.path(), dir).string();
    if (rel == "config.xml") continue;
    std::string text = readFile(e.path());
    if (rel == "generations.csv") text = withoutSecondsColumn(text);
    if (rel == "state.xml") {
      text = std::regex_replace(text, std::regex(" seconds=\"[^\"]*\""), " seconds=\"\"");
      text = withoutSecondsColumn(text);
    }
    out[rel] = text;
  }
  return out;
}

}  // namespace swarmbt::test_support
