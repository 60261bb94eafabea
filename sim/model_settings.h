#pragma once
// The robot model's optional settings (`<Model>`, docs/simulator.md "Model settings"): the
// points where another simulator's robot, the thesis' own above all, behaves differently from
// SPEC's. Each setting is either fixed or drawn per run from a range or a list, so that an
// evolution can train on many models at once (examples/gp/deliver_robust.xml). With no
// `<Model>` element every setting is SPEC's and a run is bit for bit what it was without it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bt/diagnostic.h"

namespace tinyxml2 {
class XMLElement;
}

namespace swarmbt::sim {

/// The settings of one run, after any draw.
struct ModelSettings {
  /// Seconds a robot's platform command p_goal must stay non-zero while the robot is in a
  /// group before its platform moves (the thesis simulator waits 1 s "for the wheels to
  /// stop"); a zero p_goal restarts the count. 0: SPEC §8, the platform moves at once.
  double platform_wait_s = 0;
  /// The group rule: false: SPEC §8, at least m robots report l; true: a group forms when
  /// exactly m do and lasts while at least m do (the thesis simulator's processComms: a
  /// surplus robot at a lifting point keeps a group from forming).
  bool exact_group = false;
  /// Subtracted from the distance to the nest marker in vhome (never below 0). 0: SPEC's
  /// d_nest. The thesis simulator subtracts 0.95 m from the centre distance.
  double home_offset_m = 0;
  /// Radius of the platform camera's lifting-point reading: a robot reports l when its
  /// centre is within this of the marker. 0: SPEC §7's 0.08 m square. The thesis simulator
  /// uses 0.05 m.
  double lift_radius_m = 0;
  /// The platform camera's rectangle, metres along the body's x and y axes. 0: SPEC §7's
  /// 0.08 m. The thesis simulator's camera sees 0.14 m x 0.2425 m of the load's bottom.
  double camera_length_m = 0;
  double camera_width_m = 0;
  /// Radians added to every load's start angle (the loads are not checked again for overlap).
  /// The thesis simulator's loads point at the nest: SPEC's turned by π/2.
  double load_turn_rad = 0;
  /// The heading frame: false: SPEC §1, the direction of the robot's velocity, kept while it is
  /// (nearly) still; true: the direction of its last velocity command, and its body
  /// orientation θ when that command was zero (the thesis simulator's Robot::getHeading, from
  /// the wheel speeds it last set).
  bool command_heading = false;

  bool operator==(const ModelSettings&) const = default;
  /// Control steps of the platform wait (the time rounded to whole 0.1 s steps).
  int platformWaitSteps() const;
};

/// One setting's choices in a scenario file: a number, a range "a..b" (uniform per run), or
/// a list "a|b|c" (one drawn per run, equally likely).
struct SettingChoice {
  std::vector<double> values;  ///< one value, the two ends of a range, or the list
  bool range = false;
  bool varies() const { return range || values.size() > 1; }
};

/// The `<Model>` element: the choices of every setting given, and how many of the varying
/// settings a run draws (the others keep SPEC's value in that run).
struct ModelChoices {
  std::optional<SettingChoice> platform_wait, exact_group, home_offset, lift_radius;
  std::optional<SettingChoice> camera_length, camera_width, load_turn, command_heading;
  int draw = 0;  ///< 0: every varying setting is drawn in every run; k: k of them, chosen per run

  bool any() const {
    return platform_wait || exact_group || home_offset || lift_radius || camera_length || camera_width || load_turn ||
           command_heading;
  }
  bool varies() const;
  /// The settings of the run with this seed (stream derive(seed, "MODEL001")); without any
  /// varying setting, the fixed values, drawing nothing.
  ModelSettings settingsOfRun(std::uint64_t run_seed) const;
  /// The element's text (one line), or "" when there is no setting.
  std::string text() const;
};

/// Reads one attribute's text ("1", "0..1.5", "0|1"; "atleast"/"exact" for the group rule, "motion"/"command" for the
/// heading) into
/// a choice; nullopt and a reason in `problem` when it is no good.
std::optional<SettingChoice> parseSettingChoice(const std::string& name, const std::string& text, std::string& problem);

/// Reads a scenario file's `<Model>` element into `model`; every problem goes to `out` with the
/// element's line and path; false when there was any.
bool readModelElement(const tinyxml2::XMLElement& e, const std::string& file, const std::string& path, ModelChoices& model,
                      bt::Diagnostics& out);

}  // namespace swarmbt::sim
