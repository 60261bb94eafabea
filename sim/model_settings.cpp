#include "sim/model_settings.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <tinyxml2.h>

#include "bt/diagnostic.h"
#include "bt/limits.h"
#include "bt/number_reader.h"
#include "bt/random.h"
#include "sim/constants.h"
#include "sim/number_format.h"

namespace swarmbt::sim {
namespace {

constexpr std::uint64_t kModelStream = 0x4d4f44454c303031ULL;  // "MODEL001"

// The settings given by words: the group rule (at least m, exactly m) and the heading frame
// (the velocity, the last command); the words stand for 0 and 1.
struct Words {
  const char* name;
  const char* off;
  const char* on;
};
constexpr Words kWordSettings[] = {{"group", "atleast", "exact"}, {"heading", "motion", "command"}};

const Words* wordsOf(const std::string& name) {
  for (const Words& w : kWordSettings)
    if (name == w.name) return &w;
  return nullptr;
}

std::optional<double> parseValue(const std::string& name, const std::string& text) {
  if (const Words* w = wordsOf(name)) {
    if (text == w->off) return 0.0;
    if (text == w->on) return 1.0;
    return std::nullopt;
  }
  return bt::readReal(text);
}

// Largest value of each numeric setting: past these the task is not the same task.
double maximumOf(const std::string& name) {
  if (name == "platform_wait") return 5.0;
  if (name == "home_offset") return 2.0;
  if (name == "lift_radius") return 0.05;  // within SPEC's camera: the load index needs no wider search
  if (name == "camera_length" || name == "camera_width") return 0.35;  // within the load index's reach (world_sensing.cpp)
  if (name == "load_turn") return 3.2;  // a little more than π
  return 1.0;
}

std::string valueText(const std::string& name, double v) {
  if (const Words* w = wordsOf(name)) return v != 0 ? w->on : w->off;
  return formatShortest(v);
}

std::vector<std::string> split(const std::string& text, const std::string& by) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  for (;;) {
    const std::size_t at = text.find(by, from);
    parts.push_back(text.substr(from, at == std::string::npos ? std::string::npos : at - from));
    if (at == std::string::npos) return parts;
    from = at + by.size();
  }
}

// The settings in the order of the element's attributes, with their fields.
struct Field {
  const char* name;
  std::optional<SettingChoice> ModelChoices::*choice;
};
constexpr Field kFields[] = {{"platform_wait", &ModelChoices::platform_wait},
                             {"group", &ModelChoices::exact_group},
                             {"home_offset", &ModelChoices::home_offset},
                             {"lift_radius", &ModelChoices::lift_radius},
                             {"camera_length", &ModelChoices::camera_length},
                             {"camera_width", &ModelChoices::camera_width},
                             {"load_turn", &ModelChoices::load_turn},
                             {"heading", &ModelChoices::command_heading}};

void apply(ModelSettings& s, const char* name, double v) {
  const std::string n = name;
  if (n == "platform_wait") s.platform_wait_s = v;
  else if (n == "group") s.exact_group = v != 0;
  else if (n == "home_offset") s.home_offset_m = v;
  else if (n == "lift_radius") s.lift_radius_m = v;
  else if (n == "camera_length") s.camera_length_m = v;
  else if (n == "camera_width") s.camera_width_m = v;
  else if (n == "load_turn") s.load_turn_rad = v;
  else if (n == "heading") s.command_heading = v != 0;
}

}  // namespace

int ModelSettings::platformWaitSteps() const { return static_cast<int>(std::lround(platform_wait_s * kControlRate_hz)); }

std::optional<SettingChoice> parseSettingChoice(const std::string& name, const std::string& text, std::string& problem) {
  SettingChoice c;
  const Words* words = wordsOf(name);
  const bool isRange = words == nullptr && text.find("..") != std::string::npos;
  const std::vector<std::string> parts = isRange ? split(text, "..") : split(text, "|");
  if (isRange && parts.size() != 2) {
    problem = name + " must be a value, a range a..b or a list a|b, got \"" + bt::quoted(text) + "\"";
    return std::nullopt;
  }
  for (const std::string& p : parts) {
    const std::optional<double> v = parseValue(name, p);
    if (!v) {
      const std::string got = ", got \"" + bt::quoted(text) + "\"";
      problem = words ? name + " must be \"" + words->off + "\" or \"" + words->on + "\" (or a list of them like \"" +
                            words->off + "|" + words->on + "\")" + got
                      : name + " must be a number of 0.." + formatShortest(maximumOf(name)) + ", a range a..b or a list a|b" + got;
      return std::nullopt;
    }
    if (*v < 0 || *v > maximumOf(name)) {
      problem = name + " must be within 0.." + formatShortest(maximumOf(name)) + ", got \"" + bt::quoted(text) + "\"";
      return std::nullopt;
    }
    c.values.push_back(*v);
  }
  if (isRange && c.values[0] > c.values[1]) {
    problem = name + "'s range must go from the smaller value to the larger, got \"" + bt::quoted(text) + "\"";
    return std::nullopt;
  }
  c.range = isRange;
  return c;
}

bool ModelChoices::varies() const {
  return std::any_of(std::begin(kFields), std::end(kFields), [this](const Field& f) {
    const std::optional<SettingChoice>& c = this->*f.choice;
    return c && c->varies();
  });
}

ModelSettings ModelChoices::settingsOfRun(std::uint64_t run_seed) const {
  ModelSettings s;
  // Fixed settings first; no draw is made for them.
  std::vector<const Field*> varying;
  for (const Field& f : kFields) {
    const std::optional<SettingChoice>& c = this->*f.choice;
    if (!c) continue;
    if (c->varies()) varying.push_back(&f);
    else apply(s, f.name, c->values[0]);
  }
  if (varying.empty()) return s;
  bt::Rng rng(bt::Rng::derive(run_seed, kModelStream));
  // Which of the varying settings this run draws: all, or `draw` of them (a partial shuffle).
  std::vector<std::size_t> order(varying.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const std::size_t k = draw > 0 ? std::min(order.size(), static_cast<std::size_t>(draw)) : order.size();
  for (std::size_t i = 0; i < k; ++i) {
    const auto j = static_cast<std::size_t>(rng.uniformInt(static_cast<std::int64_t>(i), static_cast<std::int64_t>(order.size() - 1)));
    std::swap(order[i], order[j]);
  }
  std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k));  // draws in attribute order
  for (std::size_t i = 0; i < k; ++i) {
    const Field& f = *varying[order[i]];
    const SettingChoice& c = *(this->*f.choice);
    const double v = c.range ? rng.uniform(c.values[0], c.values[1])
                             : c.values[static_cast<std::size_t>(rng.uniformInt(0, static_cast<std::int64_t>(c.values.size() - 1)))];
    apply(s, f.name, v);
  }
  return s;
}

bool readModelElement(const tinyxml2::XMLElement& e, const std::string& file, const std::string& path, ModelChoices& model,
                      bt::Diagnostics& out) {
  bool ok = true;
  auto report = [&](std::string message) {
    out.push_back({file, e.GetLineNum(), path, std::move(message)});
    ok = false;
  };
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
    const std::string name = a->Name();
    if (name == "draw") {
      const std::optional<double> v = bt::readReal(a->Value());
      if (!v || *v < 0 || *v > std::size(kFields) || *v != std::floor(*v))
        report("draw must be a whole number of settings in 0.." + std::to_string(std::size(kFields)) + ", got \"" +
               bt::quoted(a->Value()) + "\"");
      else
        model.draw = static_cast<int>(*v);
      continue;
    }
    const Field* field = nullptr;
    for (const Field& f : kFields)
      if (name == f.name) field = &f;
    if (field == nullptr) {
      report("unknown attribute " + bt::quoted(name) + " (expected platform_wait, group, home_offset, lift_radius, camera_length, camera_width, load_turn, heading, draw)");
      continue;
    }
    std::string problem;
    std::optional<SettingChoice> c = parseSettingChoice(name, a->Value(), problem);
    if (!c)
      report(problem);
    else
      model.*(field->choice) = std::move(c);
  }
  if (ok && !model.any()) report("<Model> sets nothing (expected platform_wait, group, home_offset, lift_radius, camera_length, camera_width, load_turn or heading)");
  return ok;
}

std::string ModelChoices::text() const {
  if (!any()) return "";
  std::string t = "  <Model";
  for (const Field& f : kFields) {
    const std::optional<SettingChoice>& c = this->*f.choice;
    if (!c) continue;
    std::string v;
    for (std::size_t i = 0; i < c->values.size(); ++i)
      v += (i ? (c->range ? ".." : "|") : "") + valueText(f.name, c->values[i]);
    t += std::string(" ") + f.name + "=\"" + v + "\"";
  }
  if (draw > 0) t += " draw=\"" + std::to_string(draw) + "\"";
  return t + "/>\n";
}

}  // namespace swarmbt::sim
