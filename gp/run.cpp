#include "gp/run.h"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>

#include "bt/file_io.h"
#include "bt/number_reader.h"
#include "xml/builder.h"
#include "bt/random.h"
#include "gp/frame.h"
#include "gp/generation.h"
#include "xml/writer.h"
#include "xml/xml_errors.h"
#include "bt/xml_escape.h"

namespace swarmbt::gp {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

/// Shortest text that reads back as exactly the same double.
std::string exact(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string fixed(double v, int decimals) {
  if (v == 0.0) v = 0.0;  // no "-0.000000"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string general(double v) {
  if (v == 0.0) v = 0.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Numbers follow the one rule of every input (bt/number_reader.h): a NaN fitness or a
// generation past any run's end is a malformed state, not carried on.
constexpr std::int64_t kMostGenerations = 1000000;  // GpConfig's own bound on generations

bool readDouble(const XMLElement& e, const char* name, double& into) {
  const char* t = e.Attribute(name);
  const auto v = t ? bt::readReal(t) : std::nullopt;
  if (v) into = *v;
  return v.has_value();
}
bool readInt(const XMLElement& e, const char* name, int& into, std::int64_t min, std::int64_t max) {
  const char* t = e.Attribute(name);
  const auto v = t ? bt::readInteger(t, min, max) : std::nullopt;
  if (v) into = static_cast<int>(*v);
  return v.has_value();
}
bool readInt(const XMLElement& e, const char* name, std::uint64_t& into) {
  const char* t = e.Attribute(name);
  const auto v = t ? bt::readUnsigned(t) : std::nullopt;
  if (v) into = *v;
  return v.has_value();
}

std::string individualXml(const Individual& ind, int index, const xml::BehaviourLibrary& library, bool exactNumbers,
                          const std::string& extra = {}) {
  auto num = [&](double v) { return exactNumbers ? exact(v) : fixed(v, 6); };
  std::string s = "  <individual index=\"" + std::to_string(index) + "\" origin=\"" + bt::escapeXml(ind.origin) +
                  "\" fitness=\"" + num(ind.fitness) + "\" normalised=\"" + num(ind.normalised) + "\"" + extra +
                  " size=\"" + std::to_string(ind.size) + "\" depth=\"" + std::to_string(ind.depth) + "\">\n";
  s += ind.genome.text(library, 2);
  s += "  </individual>\n";
  return s;
}

std::string validationAttributes(const Validated& v, const std::string& prefix) {
  std::string runs;
  for (double r : v.runs) runs += (runs.empty() ? "" : " ") + exact(r);
  return " " + prefix + "fitness=\"" + exact(v.fitness) + "\" " + prefix + "normalised=\"" + exact(v.normalised) +
         "\" " + prefix + "delivered=\"" + exact(v.delivered) + "\" " + prefix + "runs=\"" + runs + "\"";
}

bool readValidation(const XMLElement& e, const std::string& prefix, Validated& v) {
  if (!readDouble(e, (prefix + "fitness").c_str(), v.fitness) ||
      !readDouble(e, (prefix + "normalised").c_str(), v.normalised) ||
      !readDouble(e, (prefix + "delivered").c_str(), v.delivered))
    return false;
  v.runs.clear();
  std::string_view runs = e.Attribute((prefix + "runs").c_str()) ? e.Attribute((prefix + "runs").c_str()) : "";
  while (!runs.empty()) {
    const std::size_t space = std::min(runs.find(' '), runs.size());
    const auto r = bt::readReal(runs.substr(0, space));
    if (!r || space == 0) return false;
    v.runs.push_back(*r);
    runs.remove_prefix(std::min(space + 1, runs.size()));
  }
  return true;
}

/// Checks a genome read back with the checker of `swarmbt check`; an error names its line.
bool checkGenome(const XMLElement& top, const xml::BehaviourLibrary& library, const std::string& path,
                 std::string* error) {
  bt::Diagnostics problems;
  if (xml::checkElement(top, library, problems, path)) return true;
  *error = problems.front().format();
  if (problems.size() > 1) *error += " (and " + std::to_string(problems.size() - 1) + " more problems)";
  return false;
}

std::optional<Individual> readIndividual(const XMLElement& e, const xml::BehaviourLibrary& library,
                                         const std::string& path, std::string* error) {
  Individual ind;
  if (const char* o = e.Attribute("origin")) ind.origin = o;
  const XMLElement* top = e.FirstChildElement();
  if (!readDouble(e, "fitness", ind.fitness) || !readDouble(e, "normalised", ind.normalised) || !top ||
      top->NextSiblingElement()) {
    *error = path + ":" + std::to_string(e.GetLineNum()) + ": a malformed <" + e.Name() + ">";
    return std::nullopt;
  }
  if (!checkGenome(*top, library, path, error)) return std::nullopt;
  ind.genome = Genome(*top);
  ind.size = ind.genome.size();
  ind.depth = ind.genome.depth();
  return ind;
}

/// An <individual> element's text under another element name.
std::string renamed(std::string element, const std::string& name) {
  element.replace(element.find("<individual"), 11, "<" + name);
  element.replace(element.rfind("</individual>"), 13, "</" + name + ">");
  return element;
}

/// A validation record as <NAME fitness=... runs=...>genome</NAME> elements.
std::string recordXml(const ValidationRecord& record, const std::string& name, const xml::BehaviourLibrary& library) {
  std::string s;
  for (const auto& [text, v] : record) {
    s += "  <" + name + validationAttributes(v, "") + ">\n";
    std::string error;
    s += Genome::parse(text, &error)->text(library, 2);
    s += "  </" + name + ">\n";
  }
  return s;
}

std::string stateXml(const RunState& st, const xml::BehaviourLibrary& library) {
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<!-- swarmbt evolve: what --resume continues from (written after every generation) -->\n";
  s += "<evolution_state version=\"1\" generation=\"" + std::to_string(st.generation) + "\" seed=\"" +
       std::to_string(st.seed) + "\" evaluations=\"" + std::to_string(st.evaluations) + "\" seconds=\"" +
       exact(st.seconds) + "\" validation_evaluations=\"" + std::to_string(st.validation_evaluations) + "\"" +
       (st.final_choice >= 0 ? " final_choice=\"" + std::to_string(st.final_choice) + "\"" : std::string()) + ">\n";
  for (const auto& row : st.csv_rows) s += "  <row>" + bt::escapeXml(row) + "</row>\n";
  if (st.best)
    s += renamed(individualXml(*st.best, st.best_index, library, true,
                               " generation=\"" + std::to_string(st.best_generation) + "\"" +
                                   validationAttributes(st.best_validation, "validation_")),
                 "best");
  for (std::size_t i = 0; i < st.population.size(); ++i)
    s += individualXml(st.population[i], static_cast<int>(i), library, true);
  s += recordXml(st.validated, "validated", library);
  for (const Leader& l : st.leaders)
    s += renamed(individualXml(l.individual, l.index, library, true,
                               " generation=\"" + std::to_string(l.generation) + "\"" + (l.pinned ? " pinned=\"true\"" : "") +
                                   validationAttributes(l.validation, "validation_")),
                 "leader");
  s += recordXml(st.final_validated, "final_validated", library);
  for (const auto& [text, life] : st.lifetimes) {
    s += "  <lifetime runs=\"" + std::to_string(life.runs) + "\" fitness=\"" + exact(life.fitness) + "\" normalised=\"" +
         exact(life.normalised) + "\" delivered=\"" + exact(life.delivered) + "\">\n";
    std::string error;
    s += Genome::parse(text, &error)->text(library, 2);
    s += "  </lifetime>\n";
  }
  s += "</evolution_state>\n";
  return s;
}

std::string seedList(const std::vector<std::uint64_t>& seeds) {
  std::string text;
  for (auto s : seeds) text += (text.empty() ? "" : " ") + std::to_string(s);
  return text;
}

/// `validation` (the run's validation seeds) is written only when the run validates, and
/// `finals` (its final seeds) only with final validation.
std::string populationXml(const std::vector<Individual>& pop, int generation, double c,
                          const std::vector<std::uint64_t>& seeds, const std::vector<std::uint64_t>& validation,
                          const std::vector<std::uint64_t>& finals, const xml::BehaviourLibrary& library) {
  const std::string seedText = seedList(seeds);
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<!-- swarmbt evolve: the genomes of one generation (the evolved part, without the frame), with their mean "
       "fitness over the generation's evaluation seeds; adjusted = fitness - parsimony_c * size -->\n";
  s += "<population generation=\"" + std::to_string(generation) + "\" parsimony_c=\"" + general(c) +
       "\" seeds=\"" + seedText + "\"" +
       (validation.empty() ? std::string() : " validation_seeds=\"" + seedList(validation) + "\"") +
       (finals.empty() ? std::string() : " final_seeds=\"" + seedList(finals) + "\"") + ">\n";
  for (std::size_t i = 0; i < pop.size(); ++i)
    s += individualXml(pop[i], static_cast<int>(i), library, false,
                       " adjusted=\"" + fixed(pop[i].fitness - c * pop[i].size, 6) + "\"");
  s += "</population>\n";
  return s;
}

std::string figures(const Validated& v) {
  return "fitness " + fixed(v.fitness, 6) + " (normalised " + fixed(v.normalised, 6) + "), " + fixed(v.delivered, 3) +
         " loads delivered per run";
}

/// best.xml: the provisional best, or, in a complete run with final validation, the final choice
/// with its figures on the final seeds (and the seed tree's, in a seeded run).
std::string bestXml(const RunState& st, const GpConfig& config, const xml::BehaviourLibrary& library) {
  const bool finalised = st.final_choice >= 0;
  const Leader* chosen = finalised ? &st.leaders[static_cast<std::size_t>(st.final_choice)] : nullptr;
  const Individual& best = chosen ? chosen->individual : *st.best;
  const Validated& validation = chosen ? chosen->validation : st.best_validation;
  xml::TreeDocument doc = framedDocument(best.genome, "best.xml");
  std::string note = std::string(" swarmbt evolve: ") + (finalised ? "the final choice" : "the best controller so far") +
                     ": generation " + std::to_string(chosen ? chosen->generation : st.best_generation) +
                     ", individual " + std::to_string(chosen ? chosen->index : st.best_index) + ", mean fitness " +
                     fixed(best.fitness, 6) + " (normalised " + fixed(best.normalised, 6) + ") over " +
                     std::to_string(config.evals) + " evaluations, " + std::to_string(best.size) +
                     (best.size == 1 ? " node" : " nodes") + " without the frame" +
                     (config.validation_seeds == 0 ? std::string()
                                                   : "; on the " + std::to_string(config.validation_seeds) +
                                                         " validation runs: " + figures(validation));
  if (chosen) {
    note += "; on the " + std::to_string(config.final_seeds) + " final runs (seeds nothing was chosen on): " +
            figures(st.final_validated.at(best.genome.text(library))) + "; chosen among " +
            std::to_string(st.leaders.size()) + " leaders by the mean over both";
    for (const Leader& l : st.leaders)
      if (l.pinned)
        note += "; the seed tree: " + figures(l.validation) + " on the validation runs, " +
                figures(st.final_validated.at(l.individual.genome.text(library))) + " on the final runs";
  }
  note += " ";
  doc.dom().InsertFirstChild(doc.dom().NewComment(note.c_str()));
  return xml::writeCanonical(doc, library);
}

std::string csvText(const std::vector<std::string>& rows) {
  std::string s = std::string(kGenerationsCsvHeader) + "\n";
  for (const auto& r : rows) s += r + "\n";
  return s;
}

/// Removes temporary files an interrupted atomic write left behind ("NAME.tmp.PID").
void removeStaleTemporaries(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() &&
        (name.find(".xml.tmp.") != std::string::npos || name.find(".csv.tmp.") != std::string::npos))
      fs::remove(entry.path(), ec);
  }
}

}  // namespace

std::string csvRow(const GenerationSummary& s) {
  return std::to_string(s.generation) + "," + fixed(s.best_fitness, 6) + "," + fixed(s.best_normalised, 6) + "," +
         fixed(s.mean_fitness, 6) + "," + fixed(s.mean_normalised, 6) + "," + std::to_string(s.best_size) + "," +
         fixed(s.mean_size, 3) + "," + general(s.parsimony_c) + "," + std::to_string(s.evaluations) + "," +
         fixed(s.seconds, 3) + "," + fixed(s.best_delivered, 3) + "," +
         (s.validation ? fixed(s.validation_fitness, 6) + "," + fixed(s.validation_normalised, 6) + "," +
                             fixed(s.validation_delivered, 3)
                       : std::string(",,")) +
         "," + std::to_string(s.validation_evaluations) + "," + fixed(s.fitness_sd, 6) + "," + fixed(s.fitness_min, 6) +
         "," + fixed(s.fitness_max, 6) + "," + fixed(s.normalised_sd, 6) + "," + fixed(s.normalised_min, 6) + "," +
         fixed(s.normalised_max, 6);
}

std::string populationFileName(int generation) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "population/gen-%04d.xml", generation);
  return buf;
}

bool runExists(const std::string& dir) {
  std::error_code ec;
  return fs::exists(fs::path(dir) / "config.xml", ec) || fs::exists(fs::path(dir) / "state.xml", ec);
}

std::optional<RunState> readRunState(const std::string& dir, const xml::BehaviourLibrary& library,
                                     std::string* error) {
  const std::string path = (fs::path(dir) / "state.xml").string();
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    error->clear();
    return std::nullopt;
  }
  std::string why;
  const auto text = bt::readTextFile(path, &why);
  if (!text) {
    *error = path + ": " + why;
    return std::nullopt;
  }
  if (int line = 0; !xml::prescanProblem(*text, line).empty()) {
    *error = path + ":" + std::to_string(line) + ": " + xml::prescanProblem(*text, line);
    return std::nullopt;
  }
  tinyxml2::XMLDocument doc(true, tinyxml2::COLLAPSE_WHITESPACE);
  if (doc.Parse(text->data(), text->size()) != tinyxml2::XML_SUCCESS) {
    *error = path + ":" + std::to_string(doc.ErrorLineNum()) + ": " + xml::describeXmlError(doc);
    return std::nullopt;
  }
  const XMLElement* root = doc.RootElement();
  RunState st;
  auto bad = [&](const std::string& what) {
    *error = path + ": " + what;
    return std::nullopt;
  };
  if (!root || std::strcmp(root->Name(), "evolution_state") != 0) return bad("not an <evolution_state> file");
  if (!readInt(*root, "generation", st.generation, -1, kMostGenerations - 1) || !readInt(*root, "seed", st.seed) ||
      !readInt(*root, "evaluations", st.evaluations) || !readDouble(*root, "seconds", st.seconds) ||
      (root->Attribute("validation_evaluations") && !readInt(*root, "validation_evaluations", st.validation_evaluations)))
    return bad("malformed <evolution_state> attributes");
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    if (name == "row") {
      std::string row = e->GetText() ? e->GetText() : "";
      // A run made before the later columns existed (those after seconds, the spread): they are
      // unknown for its rows.
      const auto columns = [](const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; };
      if (columns(row) < columns(kGenerationsCsvHeader)) row.append(columns(kGenerationsCsvHeader) - columns(row), ',');
      st.csv_rows.push_back(std::move(row));
    } else if (name == "validated" || name == "final_validated") {
      Validated v;
      const XMLElement* top = e->FirstChildElement();
      if (!readValidation(*e, "", v) || !top || top->NextSiblingElement())
        return bad("line " + std::to_string(e->GetLineNum()) + ": a malformed <" + name + ">");
      if (std::string why2; !checkGenome(*top, library, path, &why2)) {
        *error = why2;
        return std::nullopt;
      }
      (name == "validated" ? st.validated : st.final_validated)[Genome(*top).text(library)] = v;
    } else if (name == "lifetime") {
      Lifetime life;
      const XMLElement* top = e->FirstChildElement();
      if (!readInt(*e, "runs", life.runs) || life.runs == 0 || !readDouble(*e, "fitness", life.fitness) ||
          !readDouble(*e, "normalised", life.normalised) || !readDouble(*e, "delivered", life.delivered) || !top ||
          top->NextSiblingElement())
        return bad("line " + std::to_string(e->GetLineNum()) + ": a malformed <lifetime>");
      if (std::string why2; !checkGenome(*top, library, path, &why2)) {
        *error = why2;
        return std::nullopt;
      }
      st.lifetimes[Genome(*top).text(library)] = life;
    } else if (name == "leader") {
      std::string why2;
      auto ind = readIndividual(*e, library, path, &why2);
      if (!ind) {
        *error = why2;
        return std::nullopt;
      }
      Leader l;
      l.individual = std::move(*ind);
      l.pinned = e->BoolAttribute("pinned", false);
      if (!readInt(*e, "generation", l.generation, 0, kMostGenerations - 1) ||
          !readInt(*e, "index", l.index, 0, kMostGenerations) || !readValidation(*e, "validation_", l.validation))
        return bad("line " + std::to_string(e->GetLineNum()) + ": a malformed <leader>");
      st.leaders.push_back(std::move(l));
    } else if (name == "best" || name == "individual") {
      std::string why2;
      auto ind = readIndividual(*e, library, path, &why2);
      if (!ind) {
        *error = why2;
        return std::nullopt;
      }
      if (name == "best") {
        if (!readInt(*e, "generation", st.best_generation, 0, kMostGenerations - 1) ||
            !readInt(*e, "index", st.best_index, 0, kMostGenerations))
          return bad("malformed <best>");
        if (e->Attribute("validation_fitness") && !readValidation(*e, "validation_", st.best_validation))
          return bad("malformed <best> validation figures");
        st.best = std::move(*ind);
      } else {
        st.population.push_back(std::move(*ind));
      }
    } else {
      return bad("unexpected element <" + name + ">");
    }
  }
  if (static_cast<int>(st.csv_rows.size()) != st.generation + 1) return bad("the rows do not match the generation");
  if (root->Attribute("final_choice") &&
      !readInt(*root, "final_choice", st.final_choice, 0, static_cast<std::int64_t>(st.leaders.size()) - 1))
    return bad("final_choice does not name one of its leaders");
  for (const Leader& l : st.leaders)
    if (st.final_choice >= 0 && !st.final_validated.count(l.individual.genome.text(library)))
      return bad("a leader of the final choice has no final figures");
  return st;
}

namespace {

/// The population's spread of fitness and normalised fitness, about the means already in `sum`.
void spread(const std::vector<Individual>& population, GenerationSummary& sum) {
  double squares_f = 0, squares_n = 0;
  sum.fitness_min = sum.fitness_max = population.front().fitness;
  sum.normalised_min = sum.normalised_max = population.front().normalised;
  for (const Individual& ind : population) {
    squares_f += (ind.fitness - sum.mean_fitness) * (ind.fitness - sum.mean_fitness);
    squares_n += (ind.normalised - sum.mean_normalised) * (ind.normalised - sum.mean_normalised);
    sum.fitness_min = std::min(sum.fitness_min, ind.fitness);
    sum.fitness_max = std::max(sum.fitness_max, ind.fitness);
    sum.normalised_min = std::min(sum.normalised_min, ind.normalised);
    sum.normalised_max = std::max(sum.normalised_max, ind.normalised);
  }
  const double n = static_cast<double>(population.size());
  sum.fitness_sd = std::sqrt(squares_f / n);
  sum.normalised_sd = std::sqrt(squares_n / n);
}

}  // namespace

RunOutcome runEvolution(const RunSettings& s) {
  RunOutcome outcome;
  const GpConfig& config = s.config;
  const PrimitiveSet& set = *s.primitives;
  const xml::BehaviourLibrary& library = set.library();
  const fs::path dir(s.out_dir);
  auto fail = [&](std::string why) {
    outcome.ok = false;
    outcome.error = std::move(why);
    return outcome;
  };
  auto write = [&](const std::string& relative, const std::string& text) {
    std::string why;
    if (!bt::writeFileAtomic((dir / relative).string(), text, &why))
      throw std::runtime_error("cannot write " + (dir / relative).string() + ": " + why);
  };

  try {
    std::error_code ec;
    fs::create_directories(dir / "population", ec);
    if (ec) return fail("cannot create " + (dir / "population").string() + ": " + ec.message());

    RunState st;
    st.seed = config.seed;
    if (s.resume) {
      std::string why;
      if (auto saved = readRunState(s.out_dir, library, &why)) {
        st = std::move(*saved);
      } else if (!why.empty()) {
        return fail(why);
      }
      if (st.seed != config.seed)
        return fail("state.xml belongs to a run with seed " + std::to_string(st.seed) + ", not " +
                    std::to_string(config.seed));
      if (st.generation >= 0 && static_cast<int>(st.population.size()) != config.population)
        return fail("state.xml holds " + std::to_string(st.population.size()) +
                    " individuals, the configuration asks for " + std::to_string(config.population));
      if (st.generation + 1 > config.generations)
        return fail("the run already has " + std::to_string(st.generation + 1) +
                    " generations; --generations must be at least that");
      removeStaleTemporaries(dir);
      removeStaleTemporaries(dir / "population");
    } else if (runExists(s.out_dir)) {
      return fail(s.out_dir + " already holds a run; continue it with --resume or choose another --out");
    }

    write("config.xml", writeConfigText(config, library));
    // Files of a generation that was interrupted before its state was saved are rewritten
    // below with the same content; the table and best.xml go back to the saved state now.
    write("generations.csv", csvText(st.csv_rows));
    if (st.best) write("best.xml", bestXml(st, config, library));

    const bool validating = config.validation_top > 0;
    const bool finalising = config.final_top > 0;
    const std::vector<std::uint64_t> validation_seeds = validationSeeds(config.seed, config.validation_seeds);
    const std::vector<std::uint64_t> final_seeds = finalSeeds(config.seed, config.final_seeds);
    if (overlaps(final_seeds, validation_seeds)) return fail("the final seeds include a validation seed; choose another --seed");
    // Whether generation g fits the budget, keeping room for the final simulations.
    auto fits = [&](int g) {
      if (config.budget == 0) return true;
      const std::uint64_t seeded = config.seed_tree ? 1 : 0;
      const std::uint64_t validated = validating ? config.validation_top + (g == 0 ? seeded : 0) : 0;
      const std::uint64_t finals = finalising ? (config.final_top + seeded) * static_cast<std::uint64_t>(config.final_seeds) : 0;
      const std::uint64_t most = static_cast<std::uint64_t>(config.population) * static_cast<std::uint64_t>(config.evals) +
                                 validated * static_cast<std::uint64_t>(config.validation_seeds) + finals;
      return st.evaluations + st.validation_evaluations + most <= config.budget;
    };
    std::string seed_text;  // the seed tree's canonical text, as generation 0 holds it
    if (config.seed_tree) {
      Genome seed = *config.seed_tree;
      seed.canonicalise(library);
      seed_text = seed.text(library);
    }
    outcome.first_generation = st.generation + 1;
    outcome.last_generation = st.generation;
    const auto start = std::chrono::steady_clock::now();
    const double seconds_before = st.seconds;
    std::vector<Individual> population = std::move(st.population);
    for (int g = st.generation + 1; g < config.generations; ++g) {
      if (!fits(g)) {
        outcome.budget_reached = true;
        break;
      }
      // A complete run given more generations is no longer complete: best.xml is the provisional
      // best again until the new last generation chooses anew.
      bool improved = st.final_choice >= 0;
      st.final_choice = -1;
      if (g == 0) {
        bt::Rng rng(initialisationSeed(config.seed));
        population = initialPopulation(config, set, rng);
      } else {
        bt::Rng rng(breedingSeed(config.seed, g));
        population = nextGeneration(population, config, set, rng);
      }
      const std::vector<std::uint64_t> seeds = evaluationSeeds(config.seed, g, config.evals);
      if ((validating && overlaps(seeds, validation_seeds)) || overlaps(seeds, final_seeds))
        return fail("generation " + std::to_string(g) + "'s evaluation seeds include a validation " +
                    (overlaps(seeds, final_seeds) ? "or final " : "") + "seed; choose another --seed");
      st.evaluations += evaluatePopulation(population, s.fitness, seeds, config.threads, library, nullptr, s.farm);
      if (config.lifetime_fitness) applyLifetimeFitness(population, st.lifetimes, config.evals, library);

      GenerationSummary sum;
      sum.generation = g;
      std::size_t best = 0;
      for (std::size_t i = 0; i < population.size(); ++i) {
        const Individual& ind = population[i];
        if (ind.fitness > population[best].fitness) best = i;
        sum.mean_fitness += ind.fitness;
        sum.mean_normalised += ind.normalised;
        sum.mean_size += ind.size;
      }
      const double n = static_cast<double>(population.size());
      sum.mean_fitness /= n;
      sum.mean_normalised /= n;
      sum.mean_size /= n;
      sum.best_fitness = population[best].fitness;
      sum.best_normalised = population[best].normalised;
      spread(population, sum);
      sum.best_size = population[best].size;
      sum.parsimony_c = parsimonyOf(population, config);
      sum.best_delivered = population[best].delivered;
      sum.evaluations = st.evaluations;

      auto take = [&](std::size_t i) {
        improved = true;
        st.best = population[i];
        st.best_generation = g;
        st.best_index = static_cast<int>(i);
      };
      if (validating) {
        // The seed tree of a seeded run is validated first, so best.xml is never worse than it
        // on the validation seeds.
        std::vector<std::size_t> always;
        if (g == 0 && config.seed_tree) always.push_back(0);
        const auto candidates = validationCandidates(population, config.validation_top, always, library);
        st.validation_evaluations +=
            validate(population, candidates, st.validated, s.fitness, validation_seeds, config.threads, library, s.farm);
        for (std::size_t i : candidates) {
          const Validated& v = st.validated.at(population[i].genome.text(library));
          // A seed tree is a controller known to work: in a seeded run without final validation
          // best.xml changes only for one that is better beyond the noise of the validation
          // seeds. With it, the final seeds are that guard.
          const bool better = config.seed_tree && !finalising ? clearlyBetter(v, st.best_validation, kSeedReplacementZ)
                                                              : v.fitness > st.best_validation.fitness;
          if (!st.best || better) {
            take(i);
            st.best_validation = v;
          }
          if (finalising)
            admitLeader(st.leaders, Leader{population[i], g, static_cast<int>(i), v, g == 0 && config.seed_tree && i == 0},
                        config.final_top, library);
        }
        const bool last = g + 1 >= config.generations || !fits(g + 1);
        if (finalising && last) {
          st.validation_evaluations += validateFinalists(st.leaders, st.final_validated, s.fitness, final_seeds,
                                                         config.threads, library, s.farm);
          st.final_choice = static_cast<int>(*finalChoice(st.leaders, st.final_validated, library));
          improved = true;
          const Leader& chosen = st.leaders[static_cast<std::size_t>(st.final_choice)];
          sum.finalised = true;
          sum.finalists = static_cast<int>(st.leaders.size());
          sum.final_runs = st.final_validated.at(chosen.individual.genome.text(library));
          for (const Leader& l : st.leaders)
            if (l.pinned) sum.seed_final = st.final_validated.at(l.individual.genome.text(library));
        }
        const Validated& shown = st.final_choice >= 0 ? st.leaders[static_cast<std::size_t>(st.final_choice)].validation
                                                      : st.best_validation;
        sum.validation = true;
        sum.validation_fitness = shown.fitness;
        sum.validation_normalised = shown.normalised;
        sum.validation_delivered = shown.delivered;
        if (config.seed_tree) {
          sum.seeded = true;
          sum.seed_validation = st.validated.at(seed_text);
        }
      } else if (!st.best || population[best].fitness > st.best->fitness) {
        take(best);
      }
      sum.validation_evaluations = st.validation_evaluations;
      sum.seconds = seconds_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      st.csv_rows.push_back(csvRow(sum));
      st.seconds = sum.seconds;

      // The order makes every kill point safe: state.xml, written last, says which generation
      // is complete; everything before it is rewritten identically on resume.
      write(populationFileName(g), populationXml(population, g, sum.parsimony_c, seeds, validation_seeds, final_seeds, library));
      if (improved) write("best.xml", bestXml(st, config, library));
      write("generations.csv", csvText(st.csv_rows));
      st.generation = g;
      st.population = population;
      write("state.xml", stateXml(st, library));
      st.population.clear();
      outcome.last_generation = g;
      if (s.on_generation && !s.on_generation(sum)) break;
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  outcome.ok = true;
  return outcome;
}

}  // namespace swarmbt::gp
