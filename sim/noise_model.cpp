#include "sim/noise_model.h"

#include <tinyxml2.h>

#include <cmath>
#include <numbers>

#include "bt/limits.h"
#include "bt/number_reader.h"
#include "sim/noise_reading.h"
#include "sim/number_format.h"
#include "sim/scenario.h"

namespace swarmbt::sim {

const std::vector<NoiseAxis>& noiseAxes() {
  static const std::vector<NoiseAxis> axes = {
      {"proximity", "", 1.0, false},         {"range", "m", 1.0, false},   {"bearing", "rad", std::numbers::pi, false},
      {"miss", "", 1.0, true},               {"force", "N", 100.0, false}, {"speed", "", 1.0, false},
      {"loss", "", 1.0, true},               {"delay", "", 1.0, true},     {"failures", "robots", 10000.0, false},
  };
  return axes;
}

const NoiseAxis* findNoiseAxis(std::string_view name) {
  for (const NoiseAxis& a : noiseAxes())
    if (name == a.name) return &a;
  return nullptr;
}

std::string noiseAxisNames() {
  std::string names;
  for (const NoiseAxis& a : noiseAxes()) names += (names.empty() ? "" : ", ") + std::string(a.name);
  return names;
}

std::optional<std::string> noiseValueProblem(const NoiseAxis& axis, double value) {
  const std::string name = axis.name;
  if (name == "failures") {
    if (!(value >= 0 && value <= axis.max && value == std::floor(value)))
      return "failures must be a whole number of robots in 0.." + formatShortest(axis.max) + ", got " + formatShortest(value);
    return std::nullopt;
  }
  if (axis.probability && !(value >= 0 && value <= 1))
    return name + " must be a probability in 0..1, got " + formatShortest(value);
  if (!(value >= 0 && value <= axis.max)) {
    const std::string unit = *axis.unit ? std::string(" ") + axis.unit : "";
    return name + " must be a standard deviation in 0.." + formatShortest(axis.max) + unit + ", got " + formatShortest(value);
  }
  return std::nullopt;
}

namespace {

double* field(Scenario& s, std::string_view name) {
  NoiseModel& n = s.noise;
  if (name == "proximity") return &n.proximity;
  if (name == "range") return &n.range_m;
  if (name == "bearing") return &n.bearing_rad;
  if (name == "miss") return &n.miss;
  if (name == "force") return &n.force_N;
  if (name == "speed") return &n.speed;
  if (name == "loss") return &n.loss;
  if (name == "delay") return &n.delay;
  return nullptr;
}

}  // namespace

void setNoiseLevel(Scenario& scenario, const NoiseAxis& axis, double value) {
  if (double* f = field(scenario, axis.name))
    *f = value;
  else
    scenario.failures.robots = static_cast<int>(value);
}

double noiseLevel(const Scenario& scenario, const NoiseAxis& axis) {
  if (double* f = field(const_cast<Scenario&>(scenario), axis.name)) return *f;
  return scenario.failures.robots;
}

// ---- scenario files --------------------------------------------------------------------

namespace {

void report(bt::Diagnostics& out, const std::string& file, const tinyxml2::XMLElement& e, const std::string& path,
            std::string message) {
  out.push_back({file, e.GetLineNum(), path, std::move(message)});
}

// Attributes outside `allowed` are errors; true if there was none.
bool onlyAttributes(const tinyxml2::XMLElement& e, const std::string& file, const std::string& path,
                    const std::vector<std::string>& allowed, bt::Diagnostics& out) {
  bool ok = true;
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
    bool known = false;
    for (const std::string& name : allowed) known = known || name == a->Name();
    if (!known) {
      report(out, file, e, path, "unknown attribute " + bt::quoted(a->Name()) + " (expected " + list + ")");
      ok = false;
    }
  }
  return ok;
}

// A number attribute, if present: false (and reported) when it is not a number.
bool number(const tinyxml2::XMLElement& e, const std::string& file, const std::string& path, const char* name,
            double& target, bt::Diagnostics& out) {
  const char* text = e.Attribute(name);
  if (!text) return true;
  const auto v = bt::readReal(text);
  if (!v) {
    report(out, file, e, path, std::string(name) + " must be a number, got \"" + bt::quoted(text) + "\"");
    return false;
  }
  target = *v;
  return true;
}

}  // namespace

bool readNoiseElement(const tinyxml2::XMLElement& e, const std::string& file, const std::string& path, Scenario& s,
                      bt::Diagnostics& out) {
  std::vector<std::string> names;
  for (const NoiseAxis& a : noiseAxes())
    if (std::string(a.name) != "failures") names.push_back(a.name);
  bool ok = onlyAttributes(e, file, path, names, out);
  for (const NoiseAxis& a : noiseAxes()) {
    double* target = field(s, a.name);
    if (!target) continue;
    double v = *target;
    if (!number(e, file, path, a.name, v, out)) {
      ok = false;
      continue;
    }
    if (const auto problem = noiseValueProblem(a, v)) {
      report(out, file, e, path, *problem);
      ok = false;
      continue;
    }
    *target = v;
  }
  return ok;
}

bool readFailuresElement(const tinyxml2::XMLElement& e, const std::string& file, const std::string& path, Scenario& s,
                         bt::Diagnostics& out) {
  bool ok = onlyAttributes(e, file, path, {"robots", "from", "to"}, out);
  const char* robots = e.Attribute("robots");
  if (!robots) {
    report(out, file, e, path, "missing attribute robots");
    ok = false;
  } else if (const auto v = bt::readInteger(robots, 0, 10000)) {
    s.failures.robots = static_cast<int>(*v);
  } else {
    report(out, file, e, path, "robots must be a whole number of robots in 0..10000, got \"" + bt::quoted(robots) + "\"");
    ok = false;
  }
  double from = s.failures.from_s, to = s.failures.to_s;
  ok = number(e, file, path, "from", from, out) && ok;
  ok = number(e, file, path, "to", to, out) && ok;
  if (!(from >= 0)) {
    report(out, file, e, path, "from must be at least 0 s, got " + formatShortest(from));
    ok = false;
  } else if (e.Attribute("to") && !(to > from)) {
    report(out, file, e, path, "to must be later than from (" + formatShortest(from) + " s), got " + formatShortest(to));
    ok = false;
  }
  if (ok) {
    s.failures.from_s = from;
    s.failures.to_s = e.Attribute("to") ? to : -1.0;
  }
  return ok;
}

bool readTaskElement(const tinyxml2::XMLElement& e, const std::string& file, const std::string& path, Scenario& s,
                     bt::Diagnostics& out) {
  bool ok = onlyAttributes(e, file, path, {"continuous"}, out);
  const char* text = e.Attribute("continuous");
  const std::string value = text ? text : "";
  if (!text) {
    report(out, file, e, path, "missing attribute continuous");
    ok = false;
  } else if (value == "true" || value == "false") {
    s.loads_return = value == "true";
  } else {
    report(out, file, e, path, "continuous must be \"true\" or \"false\", got \"" + bt::quoted(value) + "\"");
    ok = false;
  }
  return ok;
}

std::optional<std::string> failuresProblem(const Scenario& s) {
  const FailureModel& f = s.failures;
  if (f.robots > s.robots)
    return "robots must be at most the robot count (" + std::to_string(s.robots) + "), got " + std::to_string(f.robots);
  if (f.from_s >= s.t_sim_s && f.robots > 0)
    return "from must be within the controller phase (0.." + formatShortest(s.t_sim_s) + " s), got " +
           formatShortest(f.from_s);
  if (f.to_s > s.t_sim_s)
    return "to must be within the controller phase (0.." + formatShortest(s.t_sim_s) + " s), got " + formatShortest(f.to_s);
  return std::nullopt;
}

std::string noiseScenarioText(const Scenario& s) {
  std::string t;
  if (s.noise.any()) {
    t += "  <Noise";
    for (const NoiseAxis& a : noiseAxes())
      if (const double* f = field(const_cast<Scenario&>(s), a.name); f && *f != 0)
        t += std::string(" ") + a.name + "=\"" + formatShortest(*f) + "\"";
    t += "/>\n";
  }
  if (s.failures.any()) {
    t += "  <Failures robots=\"" + std::to_string(s.failures.robots) + "\"";
    if (s.failures.from_s != 0) t += " from=\"" + formatShortest(s.failures.from_s) + "\"";
    if (s.failures.to_s >= 0) t += " to=\"" + formatShortest(s.failures.to_s) + "\"";
    t += "/>\n";
  }
  if (s.loads_return) t += "  <Task continuous=\"true\"/>\n";
  return t;
}

}  // namespace swarmbt::sim
