#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bt/diagnostic.h"
#include "bt/vec2.h"
#include "sim/model_settings.h"
#include "sim/noise_model.h"

namespace swarmbt::sim {

/// One load of a scenario: its porter count and its pose in the global frame.
struct LoadSpec {
  int porters = 2;        ///< n = m: 2..8
  double x_m = 0, y_m = 0;
  double angle_rad = 0;   ///< rotation of the load frame (see LoadGeometry)
};

/// An axis-aligned rectangle of the global frame (metres).
struct Region {
  double xmin_m = 0, xmax_m = 0, ymin_m = 0, ymax_m = 0;
};

/// One instance of the collective-transport task (SPEC §11): a plain description, read from a
/// scenario file or built in code. The arena is centred on the origin.
struct Scenario {
  std::string name = "thesis";
  double arena_width_m = 5.0;   ///< along X
  double arena_height_m = 5.0;  ///< along Y
  std::vector<bt::Vec2> nest_markers;  ///< global frame; on the east wall by default
  double nest_radius_m = 1.0;          ///< r_nest
  std::vector<LoadSpec> loads;         ///< load i has id i + 1
  int robots = 16;
  Region start{0.5, 2.2, -2.2, 2.2};   ///< robot centres are drawn in here
  double t_explore_s = 10.0;           ///< Exploration phase, not scored
  double t_sim_s = 120.0;              ///< controller phase, scored
  std::uint64_t seed = 1;              ///< default run seed (`simulate --seed` overrides it)
  /// Group agreement (docs/simulator.md): false: SPEC §8's direct rule for loads of up to 4
  /// porters and flooded agreement for larger ones; true (`<Agreement flooding="all"/>`):
  /// flooded agreement for every load.
  bool flood_all_loads = false;
  /// Sensor, camera, motor and message noise (`<Noise>`, docs/noise.md); all off by default.
  NoiseModel noise;
  /// Robots that fail for good (`<Failures>`, docs/noise.md); none by default.
  FailureModel failures;
  /// The continuous task (`<Task continuous="true"/>`): a delivered load reappears at its start
  /// pose, so deliveries per run are unbounded (docs/simulator.md, "The continuous task").
  bool loads_return = false;
  /// Free flight (`<Physics free="direct"/>`, docs/simulator.md "Free robots"): robots that
  /// carry nothing and are clear of everything are moved by the simulator with Box2D's
  /// arithmetic instead of one Box2D island each. false: every robot is stepped by Box2D.
  bool direct_free_robots = false;
  /// The robot model's optional settings (`<Model>`, sim/model_settings.h), fixed or drawn per
  /// run; none by default (SPEC's model).
  ModelChoices model;

  /// Whether the porters of an m-porter load agree by flooding (else by SPEC §8 directly).
  bool floods(int porters) const { return flood_all_loads || porters >= kFloodedPorters; }
  /// Loads of this many porters or more always use flooded agreement.
  static constexpr int kFloodedPorters = 5;

  /// The walls as a region: [-w/2, w/2] x [-h/2, h/2].
  Region arena() const { return {-arena_width_m / 2, arena_width_m / 2, -arena_height_m / 2, arena_height_m / 2}; }
  /// Control steps of each phase (the times rounded to whole 0.1 s steps).
  int exploreSteps() const;
  int controlSteps() const;
};

/// The thesis' evolution scenario (SPEC §11): a 5 m x 5 m arena, five nest markers on the
/// east wall at y = −2..2, three 2-porter loads at x = −1.5, y = −1.5, 0, 1.5 with their long
/// axis along Y, 16 robots in x ∈ [0.5, 2.2], y ∈ [−2.2, 2.2], 10 s + 120 s, seed 1.
Scenario thesisScenario();

/// The five default nest markers of an arena: on the east wall at y = −2, −1, 0, 1, 2 (those
/// within the wall's length).
std::vector<bt::Vec2> defaultNestMarkers(double arena_width_m, double arena_height_m);

/// Checks a scenario's geometry and numbers: porter counts, loads inside the arena and apart,
/// the start region inside the arena and large enough for the robots, positive times.
/// Appends every problem to `out` (attributed to `file`); true if there was none.
bool checkScenario(const Scenario& scenario, bt::Diagnostics& out, const std::string& file = {});

/// Reads a scenario file's text (format: docs/simulator.md). Every problem goes to `out`
/// with its line and element (first the file's syntax: unknown elements or attributes, values
/// that are not numbers; once it reads, every problem of checkScenario); nullopt when there
/// was any.
std::optional<Scenario> readScenarioText(std::string_view text, const std::string& file, bt::Diagnostics& out);
/// The same for a file on disk.
std::optional<Scenario> readScenarioFile(const std::string& path, bt::Diagnostics& out);

/// The scenario as the text of a scenario file (readScenarioText reads it back unchanged).
std::string writeScenarioText(const Scenario& scenario);

}  // namespace swarmbt::sim
