#include "sim/scenario.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>

#include "bt/diagnostic_cap.h"
#include "bt/file_io.h"
#include "bt/limits.h"
#include "bt/number_reader.h"
#include "bt/trim.h"
#include "bt/xml_prescan.h"
#include "sim/constants.h"
#include "sim/load_geometry.h"
#include "sim/noise_reading.h"
#include "sim/number_format.h"
#include "sim/scenario_generation.h"
#include "bt/xml_escape.h"

namespace swarmbt::sim {

int Scenario::exploreSteps() const { return static_cast<int>(std::lround(t_explore_s / kControlPeriod_s)); }
int Scenario::controlSteps() const { return static_cast<int>(std::lround(t_sim_s / kControlPeriod_s)); }

std::vector<bt::Vec2> defaultNestMarkers(double arena_width_m, double arena_height_m) {
  std::vector<bt::Vec2> markers;
  for (int k = -2; k <= 2; ++k)
    if (std::abs(k) <= arena_height_m / 2) markers.push_back({arena_width_m / 2, static_cast<double>(k)});
  return markers;
}

Scenario thesisScenario() {
  Scenario s;
  s.name = "thesis";
  s.nest_markers = defaultNestMarkers(s.arena_width_m, s.arena_height_m);
  for (double y : {-1.5, 0.0, 1.5}) s.loads.push_back({2, -1.5, y, 0.0});
  return s;
}

namespace {

// Where each part of a scenario came from, for diagnostics.
struct Origins {
  int root = 0, arena = 0, nest = 0, robots = 0, times = 0, agreement = 0, failures = 0;
  std::vector<int> markers, loads;
  // The elements (by tag) and the loads that had a reading problem: their values are not the
  // file's, so the checks leave what depends on them alone (it is reported already).
  std::set<std::string> unread;
  std::vector<bool> loadUnread;
  bool isUnread(const char* tag) const { return unread.count(tag) > 0; }
  bool loadIsUnread(std::size_t i) const { return i < loadUnread.size() && loadUnread[i]; }
  std::vector<std::string> loadPaths;  // per load: the element that made it, if not <Load>[i]
  std::vector<std::string> loadNotes;  // per load: "load 17 (row 2, column 3): " for a generated one
};

constexpr double kAreaPerRobot_m2 = 0.15;  // the start region needs this much per robot
constexpr int kMaxRobots = 10000;
constexpr std::size_t kMaxLoads = 4096;

class Checker {
 public:
  Checker(bt::DiagnosticCap& out, const std::string& file) : out_(out), file_(file) {}
  void error(int line, std::string path, std::string message) {
    out_.add({file_, line, std::move(path), std::move(message)});
    ok_ = false;
  }
  bool ok() const { return ok_; }
  /// No room for more diagnostics: a check that could only add more stops (a file of
  /// thousands of overlapping loads is not millions of lines).
  bool full() {
    if (!out_.full()) return false;
    out_.stopCounting();
    return true;
  }

 private:
  bt::DiagnosticCap& out_;
  const std::string& file_;
  bool ok_ = true;
};

std::string indexed(const char* name, std::size_t i) { return "/Scenario/" + std::string(name) + "[" + std::to_string(i + 1) + "]"; }

bool check(const Scenario& s, bt::DiagnosticCap& out, const std::string& file, const Origins& at) {
  Checker c(out, file);
  auto lineOf = [](const std::vector<int>& lines, std::size_t i) { return i < lines.size() ? lines[i] : 0; };
  // With the arena unread, nothing can be said about what must lie inside it.
  const bool arenaKnown = !at.isUnread("Arena");
  if (arenaKnown && !(s.arena_width_m >= 1.0 && s.arena_width_m <= 100.0) || !(s.arena_height_m >= 1.0 && s.arena_height_m <= 100.0))
    c.error(at.arena, "/Scenario/Arena", "width and height must be between 1 and 100 m, got " +
                                               formatShortest(s.arena_width_m) + " x " + formatShortest(s.arena_height_m));
  const Region a = s.arena();
  const bool nestKnown = arenaKnown && !at.isUnread("Nest");
  if (nestKnown && s.nest_markers.empty()) c.error(at.nest, "/Scenario/Nest", "a scenario needs at least one nest marker");
  for (std::size_t i = 0; nestKnown && i < s.nest_markers.size(); ++i) {
    const bt::Vec2 m = s.nest_markers[i];
    if (!(m.x >= a.xmin_m && m.x <= a.xmax_m && m.y >= a.ymin_m && m.y <= a.ymax_m))
      c.error(lineOf(at.markers, i), "/Scenario/Nest/Marker[" + std::to_string(i + 1) + "]",
              "marker (" + formatShortest(m.x) + ", " + formatShortest(m.y) + ") is outside the arena");
  }
  if (nestKnown && !(s.nest_radius_m > 0.0)) c.error(at.nest, "/Scenario/Nest", "radius must be positive, got " + formatShortest(s.nest_radius_m));

  const bool robotsKnown = arenaKnown && !at.isUnread("Robots");
  if (robotsKnown && (s.robots < 1 || s.robots > kMaxRobots))
    c.error(at.robots, "/Scenario/Robots", "count must be 1.." + std::to_string(kMaxRobots) + ", got " + std::to_string(s.robots));
  const Region& r = s.start;
  const double margin = kRobotRadius_m;
  if (!robotsKnown) {
  } else if (!(r.xmin_m <= r.xmax_m && r.ymin_m <= r.ymax_m))
    c.error(at.robots, "/Scenario/Robots", "the start region needs xmin <= xmax and ymin <= ymax");
  else if (!(r.xmin_m >= a.xmin_m + margin && r.xmax_m <= a.xmax_m - margin && r.ymin_m >= a.ymin_m + margin &&
             r.ymax_m <= a.ymax_m - margin))
    c.error(at.robots, "/Scenario/Robots", "the start region must keep robot centres at least 0.125 m from the walls");
  else if ((r.xmax_m - r.xmin_m) * (r.ymax_m - r.ymin_m) < kAreaPerRobot_m2 * s.robots)
    c.error(at.robots, "/Scenario/Robots",
            "the start region is too small for " + std::to_string(s.robots) + " robots (it needs " +
                formatShortest(kAreaPerRobot_m2) + " m2 per robot)");

  const std::string most = std::to_string(static_cast<long long>(bt::kMaxPhaseSeconds));
  const bool timesKnown = !at.isUnread("Times");
  if (timesKnown && !(s.t_explore_s >= 0.0 && s.t_explore_s <= bt::kMaxPhaseSeconds))
    c.error(at.times, "/Scenario/Times", "explore must be between 0 and " + most + " s, got " + formatShortest(s.t_explore_s));
  if (timesKnown && !(s.t_sim_s >= kControlPeriod_s && s.t_sim_s <= bt::kMaxPhaseSeconds))
    c.error(at.times, "/Scenario/Times", "control must be between 0.1 and " + most + " s, got " + formatShortest(s.t_sim_s));

  if (timesKnown && robotsKnown && !at.isUnread("Failures"))
    if (const auto problem = failuresProblem(s)) c.error(at.failures, "/Scenario/Failures", *problem);

  if (s.loads.empty() && at.unread.empty()) c.error(at.root, "/Scenario", "a scenario needs at least one <Load>");
  if (s.loads.size() > kMaxLoads)
    c.error(at.root, "/Scenario",
            "a scenario may have at most " + std::to_string(kMaxLoads) + " loads, got " + std::to_string(s.loads.size()));
  std::vector<std::vector<bt::Vec2>> outlines;
  std::vector<double> radii;  // circumradius per load (0 for a bad one)
  for (std::size_t i = 0; i < s.loads.size(); ++i) {
    const LoadSpec& l = s.loads[i];
    const int line = lineOf(at.loads, i);
    const std::string path = i < at.loadPaths.size() && !at.loadPaths[i].empty() ? at.loadPaths[i] : indexed("Load", i);
    const std::string note = i < at.loadNotes.size() ? at.loadNotes[i] : "";
    if (!arenaKnown || at.loadIsUnread(i)) {  // its pose or porters are not the file's
      outlines.emplace_back();
      radii.push_back(0.0);
      continue;
    }
    if (l.porters < kMinPorters || l.porters > kMaxPorters) {
      c.error(line, path,
              note + "porters must be " + std::to_string(kMinPorters) + " to " + std::to_string(kMaxPorters) +
                  ", got " + std::to_string(l.porters));
      outlines.emplace_back();
      radii.push_back(0.0);
      continue;
    }
    const LoadGeometry g = loadGeometry(l.porters);
    std::vector<bt::Vec2> outline;
    bool inside = true;
    for (const bt::Vec2& v : g.outline) {
      const bt::Vec2 p = toGlobal(v, {l.x_m, l.y_m}, l.angle_rad);
      outline.push_back(p);
      inside = inside && p.x > a.xmin_m && p.x < a.xmax_m && p.y > a.ymin_m && p.y < a.ymax_m;
    }
    if (!inside) c.error(line, path, note + "the load does not fit inside the arena at this pose");
    for (std::size_t j = 0; j < outlines.size() && !c.full(); ++j) {
      if (outlines[j].empty()) continue;
      // Loads whose circumscribed circles are apart cannot overlap (a cheap first test).
      const double dx = s.loads[j].x_m - l.x_m, dy = s.loads[j].y_m - l.y_m, apart = radii[j] + g.circumradius_m + 1e-9;
      if (dx * dx + dy * dy > apart * apart) continue;
      if (convexOverlap(outlines[j], outline)) c.error(line, path, note + "the load overlaps load " + std::to_string(j + 1));
    }
    outlines.push_back(std::move(outline));
    radii.push_back(g.circumradius_m);
  }
  return c.ok();
}

// ---- reading ---------------------------------------------------------------------------

class Reader {
 public:
  Reader(bt::Diagnostics& out, const std::string& file) : out_(out), file_(file) {}
  ~Reader() { out_.finish(file_); }
  bt::DiagnosticCap& cap() { return out_; }

  void error(const tinyxml2::XMLNode* e, const std::string& path, std::string message) {
    out_.add({file_, e ? e->GetLineNum() : 0, path, std::move(message)});
    ok_ = false;
    ++errors_;
  }
  bool ok() const { return ok_; }
  int errors() const { return errors_; }

  // Rejects attributes not in `allowed`.
  void onlyAttributes(const tinyxml2::XMLElement* e, const std::string& path, std::initializer_list<const char*> allowed) {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      bool known = false;
      std::string list;
      for (const char* name : allowed) {
        known = known || std::string(name) == a->Name();
        list += list.empty() ? name : std::string(", ") + name;
      }
      if (!known) error(e, path, "unknown attribute " + bt::quoted(a->Name()) + " (expected " + list + ")");
    }
  }
  // Text and, unless `children` allows them, child elements are errors: no scenario element
  // but <Nest> holds anything, and nothing holds text (comments are fine).
  void noContent(const tinyxml2::XMLElement* e, const std::string& path, bool children = false) {
    for (const tinyxml2::XMLNode* n = e->FirstChild(); n; n = n->NextSibling()) {
      if (const tinyxml2::XMLText* t = n->ToText()) {
        const std::string_view text = bt::trim(t->Value() ? t->Value() : "");
        if (!text.empty()) error(t, path, "<" + bt::quoted(e->Name()) + "> takes no text, got \"" + bt::quoted(text) + "\"");
      } else if (const tinyxml2::XMLElement* c = n->ToElement(); c && !children) {
        error(c, path + "/" + bt::quoted(c->Name()),
              "<" + bt::quoted(e->Name()) + "> takes no child elements, got <" + bt::quoted(c->Name()) + ">");
      }
    }
  }
  // A real number attribute; `target` unchanged when absent (or `required` reports it).
  // A required attribute that is `no` or `yes`: target = (value is `yes`).
  void choice(const tinyxml2::XMLElement* e, const std::string& path, const char* name, const char* no, const char* yes,
              bool& target) {
    const char* text = e->Attribute(name);
    if (!text)
      error(e, path, std::string("missing attribute ") + name);
    else if (std::string_view(text) == yes)
      target = true;
    else if (std::string_view(text) != no)
      error(e, path, std::string(name) + " must be \"" + no + "\" or \"" + yes + "\", got \"" + bt::quoted(text) + "\"");
  }
  void number(const tinyxml2::XMLElement* e, const std::string& path, const char* name, double& target, bool required = false) {
    const char* text = e->Attribute(name);
    if (!text) {
      if (required) error(e, path, "missing attribute " + std::string(name));
      return;
    }
    const auto v = bt::readReal(text);  // the one number rule (bt/number_reader.h)
    if (!v) {
      error(e, path, std::string(name) + " must be a number, got \"" + bt::quoted(text) + "\"");
      return;
    }
    target = *v;
  }
  template <class Int>
  void integer(const tinyxml2::XMLElement* e, const std::string& path, const char* name, Int& target, bool required = false) {
    const char* text = e->Attribute(name);
    if (!text) {
      if (required) error(e, path, "missing attribute " + std::string(name));
      return;
    }
    // Never narrowed: a count of 2^32 + 16 is an error, not 16.
    std::optional<std::uint64_t> v;
    if constexpr (std::numeric_limits<Int>::is_signed) {
      if (const auto x = bt::readInteger(text, 0, static_cast<std::int64_t>(std::numeric_limits<Int>::max())))
        v = static_cast<std::uint64_t>(*x);
    } else {
      v = bt::readUnsigned(text);
    }
    if (!v || *v > static_cast<std::uint64_t>(std::numeric_limits<Int>::max())) {
      const bool integer = bt::isIntegerText(text) && std::string_view(text).find('-') == std::string_view::npos;
      error(e, path, std::string(name) + (integer ? " must be an integer in 0.." + std::to_string(std::numeric_limits<Int>::max())
                                                  : std::string(" must be a non-negative integer")) +
                         ", got \"" + bt::quoted(text) + "\"");
      return;
    }
    target = static_cast<Int>(*v);
  }
  // A list of porter counts, "2" or "2,3,4" (commas or spaces), each kMinPorters..kMaxPorters (2..8).
  void portersList(const tinyxml2::XMLElement* e, const std::string& path, std::vector<int>& target) {
    const char* text = e->Attribute("porters");
    if (!text) {
      error(e, path, "missing attribute porters");
      return;
    }
    std::vector<int> list;
    bool good = true;
    for (const char* c = text; *c && good;) {
      if (*c == ',' || *c == ' ') {
        ++c;
        continue;
      }
      good = (*c >= '0' + kMinPorters && *c <= '0' + kMaxPorters) && (c[1] == '\0' || c[1] == ',' || c[1] == ' ');
      if (good) list.push_back(*c - '0');
      ++c;
    }
    if (!good || list.empty()) {
      error(e, path, std::string("porters must be a list of counts from 2 to 8 (e.g. \"2\" or \"2,3,4\"), got \"") +
                         bt::quoted(text) + "\"");
      return;
    }
    target = std::move(list);
  }
  // A region given by xmin, xmax, ymin, ymax (all four required), inside `arena` and not empty.
  bool region(const tinyxml2::XMLElement* e, const std::string& path, const Region& arena, Region& target) {
    const int before = errors_;
    number(e, path, "xmin", target.xmin_m, true);
    number(e, path, "xmax", target.xmax_m, true);
    number(e, path, "ymin", target.ymin_m, true);
    number(e, path, "ymax", target.ymax_m, true);
    if (errors_ == before && !(target.xmin_m < target.xmax_m && target.ymin_m < target.ymax_m))
      error(e, path, "the region needs xmin < xmax and ymin < ymax");
    else if (errors_ == before && !(target.xmin_m >= arena.xmin_m && target.xmax_m <= arena.xmax_m && target.ymin_m >= arena.ymin_m &&
                      target.ymax_m <= arena.ymax_m))
      error(e, path, "the region must lie inside the arena");
    return errors_ == before;
  }

 private:
  bt::DiagnosticCap out_;
  const std::string& file_;
  bool ok_ = true;
  int errors_ = 0;
};

// <Wall side=".." spacing=".." from=".." to=".."/> inside <Nest>.
void readNestWall(Reader& rd, const tinyxml2::XMLElement* e, const std::string& path, Scenario& s, Origins& at) {
  rd.onlyAttributes(e, path, {"side", "spacing", "from", "to"});
  NestWallSpec wall;
  const char* side = e->Attribute("side");
  const std::string sideText = side ? side : "";
  if (sideText == "west") wall.side = WallSide::West;
  else if (sideText == "east") wall.side = WallSide::East;
  else if (sideText == "south") wall.side = WallSide::South;
  else if (sideText == "north") wall.side = WallSide::North;
  else {
    rd.error(e, path, side ? "side must be west, east, south or north, got \"" + bt::quoted(sideText) + "\"" : "missing attribute side");
    return;
  }
  const bool vertical = wall.side == WallSide::West || wall.side == WallSide::East;
  const double half = (vertical ? s.arena_height_m : s.arena_width_m) / 2;
  wall.from_m = -half;
  wall.to_m = half;
  const int before = rd.errors();
  rd.number(e, path, "spacing", wall.spacing_m);
  rd.number(e, path, "from", wall.from_m);
  rd.number(e, path, "to", wall.to_m);
  if (rd.errors() != before) return;
  if (!(wall.spacing_m >= 0.1)) {
    rd.error(e, path, "spacing must be at least 0.1 m, got " + formatShortest(wall.spacing_m));
    return;
  }
  if (!(wall.from_m >= -half && wall.to_m <= half && wall.from_m <= wall.to_m)) {
    rd.error(e, path, "from and to must lie on the wall (" + formatShortest(-half) + " to " + formatShortest(half) +
                          " m) with from <= to");
    return;
  }
  if ((wall.to_m - wall.from_m) / wall.spacing_m > 10000) {
    rd.error(e, path, "too many markers: at most 10000 per wall");
    return;
  }
  const std::vector<bt::Vec2> markers = wallMarkers(s, wall);
  if (markers.empty()) {
    rd.error(e, path, "the segment is shorter than the spacing: no marker fits");
    return;
  }
  for (const bt::Vec2& m : markers) {
    s.nest_markers.push_back(m);
    at.markers.push_back(e->GetLineNum());
  }
}

void addGenerated(const tinyxml2::XMLElement* e, const std::string& path, const std::vector<LoadSpec>& loads,
                  std::size_t from, Scenario& s, Origins& at, const std::string& what) {
  // <Load> lines before any generated load keep their own paths: pad the lists first.
  at.loads.resize(from, 0);
  at.loadPaths.resize(from);
  at.loadNotes.resize(from);
  for (std::size_t k = from; k < loads.size(); ++k) {
    at.loads.push_back(e->GetLineNum());
    at.loadPaths.push_back(path);
    at.loadNotes.push_back("load " + std::to_string(k + 1) + " (" + what + " " + std::to_string(k - from + 1) + "): ");
  }
  s.loads = loads;
}

// <LoadGrid porters=".." columns=".." rows=".." xmin=".." xmax=".." ymin=".." ymax=".." angle=".."/>
void readLoadGrid(Reader& rd, const tinyxml2::XMLElement* e, const std::string& path, Scenario& s, Origins& at) {
  rd.onlyAttributes(e, path, {"porters", "columns", "rows", "xmin", "xmax", "ymin", "ymax", "angle"});
  const int before = rd.errors();
  LoadGridSpec grid;
  grid.columns = 0;
  grid.rows = 0;
  rd.portersList(e, path, grid.porters);
  rd.integer(e, path, "columns", grid.columns, true);
  rd.integer(e, path, "rows", grid.rows, true);
  rd.number(e, path, "angle", grid.angle_rad);
  const bool inArena = rd.region(e, path, s.arena(), grid.region);
  if (rd.errors() != before || !inArena) return;
  if (grid.columns < 1 || grid.rows < 1 ||
      static_cast<long long>(grid.columns) * grid.rows > static_cast<long long>(kMaxLoads)) {
    rd.error(e, path, "columns and rows must be at least 1, with columns x rows at most " + std::to_string(kMaxLoads) +
                          ", got " + std::to_string(grid.columns) + " x " + std::to_string(grid.rows));
    return;
  }
  std::vector<LoadSpec> loads = s.loads;
  const std::size_t from = loads.size();
  for (const LoadSpec& l : gridLoads(grid)) loads.push_back(l);
  addGenerated(e, path, loads, from, s, at, "grid load");
}

// <LoadScatter porters=".." count=".." xmin=".." xmax=".." ymin=".." ymax=".." angle="..|random" gap=".." seed=".."/>
void readLoadScatter(Reader& rd, const tinyxml2::XMLElement* e, const std::string& path, std::uint64_t ordinal,
                     Scenario& s, Origins& at) {
  rd.onlyAttributes(e, path, {"porters", "count", "xmin", "xmax", "ymin", "ymax", "angle", "gap", "seed"});
  const int before = rd.errors();
  LoadScatterSpec sc;
  sc.count = 0;
  sc.seed = s.seed;
  sc.ordinal = ordinal;
  rd.portersList(e, path, sc.porters);
  rd.integer(e, path, "count", sc.count, true);
  if (const char* angle = e->Attribute("angle"); angle && std::string(angle) == "random")
    sc.random_angle = true;
  else
    rd.number(e, path, "angle", sc.angle_rad);
  rd.number(e, path, "gap", sc.gap_m);
  rd.integer(e, path, "seed", sc.seed);
  const bool inArena = rd.region(e, path, s.arena(), sc.region);
  if (rd.errors() != before || !inArena) return;
  if (sc.count < 1 || static_cast<std::size_t>(sc.count) > kMaxLoads) {
    rd.error(e, path, "count must be 1.." + std::to_string(kMaxLoads) + ", got " + std::to_string(sc.count));
    return;
  }
  if (!(sc.gap_m >= 0.0)) {
    rd.error(e, path, "gap must be at least 0 m, got " + formatShortest(sc.gap_m));
    return;
  }
  std::vector<LoadSpec> loads = s.loads;
  const std::size_t from = loads.size();
  const int placed = scatterLoads(sc, s, loads);
  if (placed < sc.count) {
    rd.error(e, path, "cannot place load " + std::to_string(placed + 1) + " of " + std::to_string(sc.count) +
                          ": no free place in " + std::to_string(kScatterDraws) +
                          " draws (the region is too small for this many loads " + formatShortest(sc.gap_m) +
                          " m apart)");
    return;
  }
  addGenerated(e, path, loads, from, s, at, "scattered load");
}

}  // namespace

bool checkScenario(const Scenario& scenario, bt::Diagnostics& out, const std::string& file) {
  bt::DiagnosticCap cap(out);
  const bool ok = check(scenario, cap, file, Origins{});
  cap.finish(file);
  return ok;
}

std::optional<Scenario> readScenarioText(std::string_view text, const std::string& file, bt::Diagnostics& out) {
  tinyxml2::XMLDocument doc;
  if (int line = 0; !bt::prescanXml(text, line).empty()) {  // what tinyxml2 would drop or take minutes over
    out.push_back({file, line, "", "not well-formed XML: " + bt::prescanXml(text, line)});
    return std::nullopt;
  }
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    out.push_back({file, doc.ErrorLineNum(), "", std::string("not well-formed XML: ") + doc.ErrorStr()});
    return std::nullopt;
  }
  Reader rd(out, file);
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "Scenario") {
    rd.error(root, root ? "/" + std::string(root->Name()) : "", "expected a <Scenario> root element");
    return std::nullopt;
  }
  Scenario s = thesisScenario();
  s.loads.clear();
  Origins at;
  at.root = root->GetLineNum();
  rd.onlyAttributes(root, "/Scenario", {"name", "seed"});
  if (const char* name = root->Attribute("name")) s.name = name;
  rd.integer(root, "/Scenario", "seed", s.seed);

  // The arena first: <Wall>, <LoadGrid> and <LoadScatter> place things in it wherever it is
  // written (its own errors are reported where it is read, below).
  if (const tinyxml2::XMLElement* arena = root->FirstChildElement("Arena")) {
    bt::Diagnostics ignored;
    Reader quiet(ignored, file);
    double w = s.arena_width_m, h = s.arena_height_m;
    quiet.number(arena, "", "width", w);
    quiet.number(arena, "", "height", h);
    if (w >= 1.0 && w <= 100.0 && h >= 1.0 && h <= 100.0) {
      s.arena_width_m = w;
      s.arena_height_m = h;
    }
  }
  bool explicitMarkers = false;
  std::map<std::string, int> seen;
  rd.noContent(root, "/Scenario", true);
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    const int count = ++seen[tag];
    const std::string path = "/Scenario/" + bt::quoted(tag) + (tag == "Load" ? "[" + std::to_string(count) + "]" : "");
    rd.noContent(e, path, tag == "Nest");
    if (tag != "Load" && tag != "LoadGrid" && tag != "LoadScatter" && count > 1) {
      rd.error(e, path, "<" + bt::quoted(tag) + "> may appear only once");
      continue;
    }
    const int errorsBefore = rd.errors();
    const std::size_t loadsBefore = s.loads.size();
    if (tag == "Arena") {
      at.arena = e->GetLineNum();
      rd.onlyAttributes(e, path, {"width", "height"});
      rd.number(e, path, "width", s.arena_width_m);
      rd.number(e, path, "height", s.arena_height_m);
    } else if (tag == "Nest") {
      at.nest = e->GetLineNum();
      rd.onlyAttributes(e, path, {"radius"});
      rd.number(e, path, "radius", s.nest_radius_m);
      int k = 0;
      for (const tinyxml2::XMLElement* m = e->FirstChildElement(); m; m = m->NextSiblingElement()) {
        const std::string mpath = path + "/" + bt::quoted(m->Name()) + "[" + std::to_string(++k) + "]";
        rd.noContent(m, mpath);
        if (std::string(m->Name()) == "Wall") {
          if (!explicitMarkers) s.nest_markers.clear();
          explicitMarkers = true;
          readNestWall(rd, m, mpath, s, at);
          continue;
        }
        if (std::string(m->Name()) != "Marker") {
          rd.error(m, mpath, "unknown element <" + bt::quoted(m->Name()) + "> (expected <Marker> or <Wall>)");
          continue;
        }
        if (!explicitMarkers) s.nest_markers.clear();
        explicitMarkers = true;
        rd.onlyAttributes(m, mpath, {"x", "y"});
        bt::Vec2 p;
        rd.number(m, mpath, "x", p.x, true);
        rd.number(m, mpath, "y", p.y, true);
        s.nest_markers.push_back(p);
        at.markers.push_back(m->GetLineNum());
      }
    } else if (tag == "Robots") {
      at.robots = e->GetLineNum();
      rd.onlyAttributes(e, path, {"count", "xmin", "xmax", "ymin", "ymax"});
      rd.integer(e, path, "count", s.robots);
      rd.number(e, path, "xmin", s.start.xmin_m);
      rd.number(e, path, "xmax", s.start.xmax_m);
      rd.number(e, path, "ymin", s.start.ymin_m);
      rd.number(e, path, "ymax", s.start.ymax_m);
    } else if (tag == "Times") {
      at.times = e->GetLineNum();
      rd.onlyAttributes(e, path, {"explore", "control"});
      rd.number(e, path, "explore", s.t_explore_s);
      rd.number(e, path, "control", s.t_sim_s);
    } else if (tag == "Agreement") {
      at.agreement = e->GetLineNum();
      rd.onlyAttributes(e, path, {"flooding"});
      rd.choice(e, path, "flooding", "large", "all", s.flood_all_loads);
    } else if (tag == "Physics") {
      rd.onlyAttributes(e, path, {"free"});
      rd.choice(e, path, "free", "box2d", "direct", s.direct_free_robots);
    } else if (tag == "Model") {  // sim/model_settings.cpp
      bt::Diagnostics found;
      readModelElement(*e, file, path, s.model, found);
      for (bt::Diagnostic& d : found) rd.error(e, d.path, std::move(d.message));
    } else if (tag == "Noise" || tag == "Failures" || tag == "Task") {  // sim/noise_model.cpp
      if (tag == "Failures") at.failures = e->GetLineNum();
      bt::Diagnostics found;
      if (tag == "Noise") readNoiseElement(*e, file, path, s, found);
      else if (tag == "Failures") readFailuresElement(*e, file, path, s, found);
      else readTaskElement(*e, file, path, s, found);
      for (bt::Diagnostic& d : found) rd.error(e, d.path, std::move(d.message));
    } else if (tag == "Load") {
      rd.onlyAttributes(e, path, {"porters", "x", "y", "angle"});
      LoadSpec l;
      rd.integer(e, path, "porters", l.porters, true);
      rd.number(e, path, "x", l.x_m, true);
      rd.number(e, path, "y", l.y_m, true);
      rd.number(e, path, "angle", l.angle_rad);
      s.loads.push_back(l);
      at.loads.push_back(e->GetLineNum());
      at.loadPaths.push_back(path);
      at.loadNotes.emplace_back();
    } else if (tag == "LoadGrid" || tag == "LoadScatter") {
      const std::string gpath = path + "[" + std::to_string(count) + "]";
      if (tag == "LoadGrid")
        readLoadGrid(rd, e, gpath, s, at);
      else
        readLoadScatter(rd, e, gpath, static_cast<std::uint64_t>(count - 1), s, at);
    } else {
      rd.error(e, path,
               "unknown element <" + bt::quoted(tag) +
                   "> (expected <Arena>, <Nest>, <Robots>, <Times>, <Agreement>, <Physics>, <Model>, <Noise>, <Failures>, <Task>, "
                   "<Load>, "
                   "<LoadGrid> or <LoadScatter>)");
    }
    // An element with a reading problem: the checks below leave what depends on it alone.
    if (rd.errors() > errorsBefore) {
      at.unread.insert(tag);
      at.loadUnread.resize(loadsBefore, false);
      at.loadUnread.resize(s.loads.size(), true);
    }
  }
  if (!explicitMarkers) s.nest_markers = defaultNestMarkers(s.arena_width_m, s.arena_height_m);
  // Every problem at once: the checks run after reading problems too, on what was read.
  const bool checked = rd.cap().full() || check(s, rd.cap(), file, at);
  if (!rd.ok() || !checked) return std::nullopt;
  return s;
}

std::optional<Scenario> readScenarioFile(const std::string& path, bt::Diagnostics& out) {
  std::string error;
  const auto text = bt::readTextFile(path, &error);
  if (!text) {
    out.push_back({path, 0, "", "cannot read the scenario file: " + error});
    return std::nullopt;
  }
  return readScenarioText(*text, path, out);
}

std::string writeScenarioText(const Scenario& s) {
  auto n = [](double v) { return formatShortest(v); };
  const std::string name = bt::escapeXml(s.name);
  std::string t = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  t += "<Scenario name=\"" + name + "\" seed=\"" + std::to_string(s.seed) + "\">\n";
  t += "  <Arena width=\"" + n(s.arena_width_m) + "\" height=\"" + n(s.arena_height_m) + "\"/>\n";
  t += "  <Nest radius=\"" + n(s.nest_radius_m) + "\">\n";
  for (const bt::Vec2& m : s.nest_markers) t += "    <Marker x=\"" + n(m.x) + "\" y=\"" + n(m.y) + "\"/>\n";
  t += "  </Nest>\n";
  t += "  <Robots count=\"" + std::to_string(s.robots) + "\" xmin=\"" + n(s.start.xmin_m) + "\" xmax=\"" +
       n(s.start.xmax_m) + "\" ymin=\"" + n(s.start.ymin_m) + "\" ymax=\"" + n(s.start.ymax_m) + "\"/>\n";
  t += "  <Times explore=\"" + n(s.t_explore_s) + "\" control=\"" + n(s.t_sim_s) + "\"/>\n";
  if (s.flood_all_loads) t += "  <Agreement flooding=\"all\"/>\n";
  if (s.direct_free_robots) t += "  <Physics free=\"direct\"/>\n";
  t += s.model.text();
  t += noiseScenarioText(s);
  for (const LoadSpec& l : s.loads)
    t += "  <Load porters=\"" + std::to_string(l.porters) + "\" x=\"" + n(l.x_m) + "\" y=\"" + n(l.y_m) +
         "\" angle=\"" + n(l.angle_rad) + "\"/>\n";
  t += "</Scenario>\n";
  return t;
}

}  // namespace swarmbt::sim
