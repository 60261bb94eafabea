#pragma once
// Noise and faults of a scenario (docs/noise.md): sensor, camera and motor noise, message loss
// and delay, robots that fail. Everything is off by default, and a scenario with everything off
// runs exactly as one without these settings (bit for bit).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarmbt::sim {

/// The noise of a scenario's `<Noise>` element. Standard deviations of zero-mean normal draws,
/// and probabilities; each draw is independent.
struct NoiseModel {
  double proximity = 0;    ///< σ of a distance-sensor reading P_j (the reading's unit, [0, 1]), added to non-zero readings
  double range_m = 0;      ///< σ of a camera range (neighbours, nest marker, lifting point), metres
  double bearing_rad = 0;  ///< σ of a camera bearing, radians
  double miss = 0;         ///< probability that a camera detection (one neighbour, the nest, the load) is missed in a step
  double force_N = 0;      ///< σ of the motor force, newtons per axis and physics step
  double speed = 0;        ///< σ of the relative wheel-speed error, per body axis and control step
  double loss = 0;         ///< probability that a message is lost (each sender-receiver pair and step)
  double delay = 0;        ///< probability that a message that is not lost arrives one step late

  bool any() const { return sensing() || motors() || messages(); }
  bool sensing() const { return proximity > 0 || range_m > 0 || bearing_rad > 0 || miss > 0; }
  bool motors() const { return force_N > 0 || speed > 0; }
  bool messages() const { return loss > 0 || delay > 0; }
};

/// Robots that stop for good (`<Failures>`): `robots` of them, chosen at random, each at a time
/// drawn uniformly from [from_s, to_s) of the controller phase (to_s < 0: its end).
struct FailureModel {
  int robots = 0;
  double from_s = 0;
  double to_s = -1;

  bool any() const { return robots > 0; }
};

/// One attribute of `<Noise>` or `<Failures>`: the name a file and `swarmbt robustness --axis`
/// use, its unit, and its largest value.
struct NoiseAxis {
  const char* name;
  const char* unit;
  double max;
  bool probability;  ///< a probability (0..1) rather than a standard deviation or a count
};

/// Every axis: proximity, range, bearing, miss, force, speed, loss, delay, failures.
const std::vector<NoiseAxis>& noiseAxes();
/// The axis of that name, or null.
const NoiseAxis* findNoiseAxis(std::string_view name);
/// The names joined for messages: "proximity, range, ..., failures".
std::string noiseAxisNames();

/// Why `value` is no good for `axis` ("loss must be a probability in 0..1, got 1.5"), or
/// nullopt when it is fine. Failures must be a whole count (the robot count is checked with
/// the scenario).
std::optional<std::string> noiseValueProblem(const NoiseAxis& axis, double value);

struct Scenario;
/// Sets one axis of a scenario (`failures` sets the failing robot count). The value must pass
/// noiseValueProblem.
void setNoiseLevel(Scenario& scenario, const NoiseAxis& axis, double value);
/// The scenario's value of one axis.
double noiseLevel(const Scenario& scenario, const NoiseAxis& axis);

}  // namespace swarmbt::sim
