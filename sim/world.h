#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "bt/tree.h"
#include "bt/vec2.h"
#include "sim/flooded_agreement.h"
#include "sim/free_flight.h"
#include "sim/load_geometry.h"
#include "sim/message_channel.h"
#include "sim/model_settings.h"
#include "sim/noise_draws.h"
#include "sim/percept.h"
#include "sim/rotation.h"
#include "sim/scenario.h"
#include "sim/spatial_grid.h"
#include "sim/stage_times.h"

class b2World;
class b2Body;
class b2Fixture;
class b2Joint;

namespace swarmbt::sim {

/// Where a robot starts: centre (m) and compass orientation θ (rad), fixed for the whole run.
struct RobotPlacement {
  double x_m = 0, y_m = 0, theta_rad = 0;
};

/// One robot's state after the latest stage (read-only view for tests and traces).
struct RobotState {
  bt::Vec2 position_m;
  bt::Vec2 velocity_mps;
  double theta_rad = 0;    ///< compass orientation θ (constant: the robots do not rotate)
  double heading_rad = 0;  ///< ϕ, global direction of motion
  bool platform_up = false;
  int load_seen = 0;       ///< l of the latest sensing (0 with the platform up)
  int group = 0;           ///< g
  double pvote = 0;        ///< the tree's vote
  bt::Vec2 vvote;          ///< the tree's vote, global frame
  double pgoal = 0;        ///< after negotiation (eq 7.17)
  bt::Vec2 vgoal;          ///< after negotiation (eq 7.18), global frame
  bt::Vec2 target_mps;     ///< velocity the force controller drives towards, global frame
  int carrying = -1;       ///< index of the load on the platform, or −1
};

enum class LoadStatus { Resting = 0, Carried = 1, Delivered = 2 };

/// One load's state and its record for the fitness (SPEC §10). In the continuous task the
/// record is of the load's first life, up to its first delivery (docs/simulator.md).
struct LoadState {
  int id = 0;  ///< 1..k
  LoadGeometry geometry;
  bt::Vec2 position_m;
  double angle_rad = 0;
  LoadStatus status = LoadStatus::Resting;
  std::vector<int> porters;        ///< robots carrying it
  bool lifted = false;             ///< ever lifted (since the scoring started)
  double delivered_at_s = -1;      ///< controller time of the (first) delivery, or −1
  int deliveries = 0;              ///< times delivered (more than once only in the continuous task)
  bt::Vec2 position_delivered_m;   ///< centre at the first delivery (X_final of the fitness)
  double x_initial_m = 0;          ///< X at the start of the scoring
  bt::Vec2 position_initial_m;     ///< centre at the start of the scoring
  std::vector<double> cover_s;     ///< per lifting point: time with a robot under it (scored time)
};

/// The collective-transport world of one run (SPEC §7–§9): Box2D bodies for the walls, the
/// robots and the loads; everything else (cameras, neighbours, nest, messages) computed
/// directly. A control step runs the stages for all robots in turn:
///   sense → control → communicate (broadcast, group ids, negotiation) → act → physics.
/// Loads the scenario marks as flooded (Scenario::floods) agree by FloodedAgreement.
/// step() does them all; they are public so that tests can script a step stage by stage.
/// A World is single-threaded and owns no global state: one per thread is safe.
class World {
 public:
  /// Robots at random non-overlapping places of the scenario's start region, with random θ
  /// (docs/simulator.md: placement), drawn from `seed`.
  World(const Scenario& scenario, std::uint64_t seed);
  /// Robots at the given places (the scenario's robot count is ignored; model settings that
  /// vary are drawn for the scenario's seed).
  World(const Scenario& scenario, const std::vector<RobotPlacement>& robots);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// One control step with one tree per robot (a null tree votes nothing).
  void step(std::span<bt::Tree* const> controllers);

  /// Sensing: percepts of every robot, the heading, the camera's l; coverage when scoring.
  void sense();
  /// Fills each robot's blackboard from its percept, ticks the tree, keeps the votes.
  void control(std::span<bt::Tree* const> controllers);
  /// Sets a robot's vote directly (tests; instead of control): vvote in the heading frame.
  void setVote(std::size_t robot, double pvote, bt::Vec2 vvote_heading);
  /// Broadcast within r_comms, group ids (Table 7.3), negotiation (eq 7.17/7.18).
  void communicate();
  /// Platforms (lift, carry, lower, deliver) and velocity targets.
  void act();
  /// Three Box2D steps of 1/30 s, each after applying F = m (v_target − v)/τ to every robot.
  void physics();

  /// Starts the scored part (the controller phase): loads' X_initial, coverage and the
  /// controller clock start now.
  void beginScoring();
  bool scoring() const { return scoring_; }
  /// Controller time: seconds since beginScoring (0 before).
  double scoredTime_s() const { return scoring_ ? static_cast<double>(steps_ - scoreStart_) / kControlRate_hz : 0.0; }
  /// Seconds since the start of the run.
  double time_s() const { return static_cast<double>(steps_) / kControlRate_hz; }
  /// Control steps done.
  long steps() const { return steps_; }
  /// Whether every load has been delivered (nothing can change any more). Never in the
  /// continuous task (Scenario::loads_return), where a delivered load is back at its start.
  bool allDelivered() const;

  const Scenario& scenario() const { return scenario_; }
  std::size_t robotCount() const { return robots_.size(); }
  const RobotState& robot(std::size_t i) const { return robots_[i].state; }
  const Percept& percept(std::size_t i) const { return robots_[i].percept; }
  std::size_t loadCount() const { return loads_.size(); }
  const LoadState& load(std::size_t i) const { return loads_[i].state; }
  /// The robots within r_bcam = r_comms of robot i at the latest sensing, ascending index.
  std::span<const std::uint32_t> neighbours(std::size_t i) const { return near_.of(i); }
  /// The robots whose message of the previous step robot i received, ascending index.
  std::span<const std::uint32_t> heardFrom(std::size_t i) const {
    return imperfectMessages_ ? channel_.senders(i) : (heardIsNear_ ? near_ : heard_).of(i);
  }

  /// Whether robot i has failed (docs/noise.md, "Failures"): it no longer senses, decides,
  /// sends or drives; it still collides and, if it was carrying, still holds its load.
  /// The model settings of this run (the scenario's `<Model>`, drawn for this run's seed).
  const ModelSettings& model() const { return model_; }
  bool failed(std::size_t i) const { return !failed_.empty() && failed_[i] != 0; }
  /// The control step robot i fails at (counted like steps()), or −1 if it never does; known
  /// once the scoring has begun.
  long failureStep(std::size_t i) const { return failAt_.empty() ? -1 : failAt_[i]; }

  /// Whether robot i was moved by free flight in the latest physics (never without it).
  bool inFlight(std::size_t i) const { return robots_[i].inFlight; }
  /// Free flight's counts (all 0 unless the scenario asks for it).
  const FreeFlightCounts& freeFlightCounts() const { return flightCounts_; }

  /// Stage timing (off by default; it costs a few clock reads per step).
  void enableTiming(bool on) { timing_ = on; }
  const StageTimes& stageTimes() const { return times_; }

 private:
  // Fields in the order the stages use them: a pass over all robots (physics, act, the
  // messages) touches only the first cache lines of each; percept and the sensor geometry
  // follow (sensing, control), the ray directions last (only when a ray is cast).
  struct Robot {
    RobotState state;
    b2Body* body = nullptr;
    b2Fixture* fixture = nullptr;
    bool inFlight = false;  // disabled in Box2D and moved by stepFreeBody (world_free_flight.cpp)
    FreeBody flight;        // its centre and velocity while in flight
    Rotation toBody;                                        // global -> body frame (by −θ)
    Rotation fromHeading;                                   // heading frame -> global (by ϕ)
    int multiplicity = 0;                                   // m of the load seen
    int messageLoad = 0;                                    // l of the last broadcast message
    int point = -1;  // lifting point of the flooded agreement it votes for (kept while carrying)
    int platformHold = 0;  // control steps its p_goal has been non-zero in a group (platform wait)
    bool headingKnown = false;           // heading_rad and fromHeading are of the velocity whose
    std::uint64_t headingVelocity = 0;   // b2Vec2 bits these are (sense: computed once per velocity)
    Percept percept;
    std::array<bt::Vec2, 4> cameraCorner{};                // offsets of the camera square, global frame
    std::array<bt::Vec2, kProxSensors> sensorDirection{};  // unit vectors, global frame
  };
  struct Load {
    LoadState state;
    b2Body* body = nullptr;
    std::vector<b2Joint*> joints;
    std::vector<bt::Vec2> outline;        // global frame, current pose
    std::vector<std::vector<bt::Vec2>> parts;  // the body's convex pieces, global frame, current pose
    std::vector<bt::Vec2> liftingPoints;  // global frame, current pose
    std::vector<long> coverSteps;         // per lifting point: scored steps with a robot under it
  };

  void build(const std::vector<RobotPlacement>& robots);
  void updateLoadShape(Load& load);
  void senseProximity(std::size_t i);
  void senseCamera(std::size_t i);
  bool agreesByFlooding(std::size_t robot) const;
  double groupShare(std::size_t robot) const;
  void agreeByFlooding(const std::vector<unsigned char>& flooded, const FloodedAgreement::Hearing& hears);
  void lift(std::size_t load);
  void lower(std::size_t load);
  void deliver(std::size_t load);  // counted; removed, or back at its start (world_respawn.cpp)
  void respawn(std::size_t load);  // the continuous task: resting at its start pose, no porters
  void buildSpatialIndex();  // the grids' cells; nest markers filed (world_sensing.cpp)
  // Noise and faults (world_noise.cpp, docs/noise.md).
  void setUpNoise(std::uint64_t seed);
  void scheduleFailures();
  void updateFailures();
  void perturbProximity(std::size_t i);
  bool perceive(std::size_t i, bt::Vec2& offset);  // false: missed; else offset with range and bearing noise
  void senseNeighboursNoisy(std::size_t i, const Rotation& toHeading);
  void communicateImperfect();
  bt::Vec2 noisyTarget(std::size_t i, bt::Vec2 target_mps);
  bt::Vec2 forceNoise(std::size_t i);
  void indexLoads();
  // Model settings (world_model.cpp, sim/model_settings.h).
  int directGroup(int current, int l, int count, int m) const;  // the group id under the direct rule
  void countPlatformHolds();
  void setUpPlatformCamera();
  double startAngle(const LoadSpec& spec) const;  // the load's start angle, with the model's turn
  bool platformReady(const Robot& r) const;         // the robot's platform wait is over
  void headFromCommand(Robot& r);                   // ϕ from the last velocity command (sense)
  // Free flight (`<Physics free="direct"/>`, world_free_flight.cpp): physics() for it.
  void physicsWithFreeFlight();
  void chooseFreeRobots();
  double clearance(std::size_t i) const;  // metres from touching a robot or wall (< 0: touching)
  b2Vec2 bodyVelocity(const Robot& r) const;
  bt::Vec2 motorForce(std::size_t i);  // F = m (v_target − v)/τ, plus motor noise
  void readPoses();                    // the robots' and carried loads' poses after the physics

  Scenario scenario_;
  ModelSettings model_;  // the scenario's model settings for this run
  int waitSteps_ = 0;    // model_.platformWaitSteps()
  double cameraHalfX_ = 0, cameraHalfY_ = 0;  // the platform camera's half extents, body frame
  double cameraReach_ = 0;                    // its half diagonal
  std::unique_ptr<b2World> world_;
  b2Body* walls_ = nullptr;
  std::array<b2Fixture*, 4> wallFixtures_{};  // west, east, south, north
  std::vector<Robot> robots_;
  std::vector<Load> loads_;
  NeighbourLists near_;   // within r_bcam = r_comms now
  NeighbourLists heard_;  // message of the previous step received
  bool heardIsNear_ = false;  // heard_ is near_ (communicate ran since the last sense): see sense()
  SpatialGrid robotGrid_, loadGrid_, nestGrid_;  // docs/simulator.md: spatial index
  std::vector<bt::Vec2> positions_;              // robot centres at the latest sensing
  std::vector<b2Fixture*> candidates_;  // scratch for the ray casts
  FloodedAgreement agreement_{0};
  std::vector<unsigned char> flooded_;  // per robot, this step: agrees by flooding
  bool anyFloodedLoad_ = false;
  // Noise and faults: all empty or false when the scenario has none (the perfect world).
  bool noisySensing_ = false, noisyMotors_ = false;
  bool imperfectMessages_ = false;  // loss, delay or failures: messages go through channel_
  std::vector<NoiseDraws> senseDraws_, motorDraws_, messageDraws_;  // per robot
  NoiseDraws failureDraws_;
  std::vector<unsigned char> failed_;  // per robot (empty without failures)
  std::vector<long> failAt_;           // per robot: the step it fails at, or −1
  MessageChannel channel_;
  std::vector<Message> sent_;          // this step's messages (scratch)
  bool freeFlight_ = false;          // Scenario::direct_free_robots
  long sensedAt_ = -1;               // steps_ at the latest sense(): near_ is of the present poses
  FreeFlightCounts flightCounts_;
  long steps_ = 0;        // control steps done (physics() counts them)
  long scoreStart_ = 0;   // steps_ when the scoring began
  bool scoring_ = false;
  bool timing_ = false;
  StageTimes times_;
};

}  // namespace swarmbt::sim
