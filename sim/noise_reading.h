#pragma once
// Reading and writing the noise elements of a scenario file (`<Noise>`, `<Failures>`, `<Task>`;
// docs/noise.md), for sim/scenario.cpp. Each reader reports every problem with its line and
// element path and returns false when there was any.
#include <optional>
#include <string>

#include "bt/diagnostic.h"

namespace tinyxml2 {
class XMLElement;
}

namespace swarmbt::sim {

struct Scenario;

bool readNoiseElement(const tinyxml2::XMLElement& e, const std::string& file, const std::string& path, Scenario& s,
                      bt::Diagnostics& out);
bool readFailuresElement(const tinyxml2::XMLElement& e, const std::string& file, const std::string& path, Scenario& s,
                         bt::Diagnostics& out);
bool readTaskElement(const tinyxml2::XMLElement& e, const std::string& file, const std::string& path, Scenario& s,
                     bt::Diagnostics& out);
/// What is wrong with the failures given the rest of the scenario (more failing robots than
/// robots, times outside the controller phase), or nullopt.
std::optional<std::string> failuresProblem(const Scenario& s);
/// The `<Noise>`, `<Failures>` and `<Task>` lines of a scenario file (empty when all are off).
std::string noiseScenarioText(const Scenario& s);

}  // namespace swarmbt::sim
