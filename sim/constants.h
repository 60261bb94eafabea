#pragma once
// The fixed constants of the robot, its sensors and the physics (SPEC §7–§9, thesis Table 7.1).
// Everything a scenario file may change lives in sim::Scenario instead.

namespace swarmbt::sim {

inline constexpr double kRobotRadius_m = 0.125;
inline constexpr double kRobotMass_kg = 2.0;
inline constexpr double kWheelDistance_m = 0.12;     ///< d of eq 6.2
inline constexpr double kWheelSpeedMax_mps = 0.17;   ///< v_max, per wheel
inline constexpr double kRobotSpeedMax_mps = 0.2;    ///< V_max: |v_goal| = 1 asks for this speed
inline constexpr double kForceTau_s = 0.1;           ///< F = m (v_target − v) / τ
inline constexpr double kStillSpeed_mps = 1e-3;      ///< below this the heading keeps its value

inline constexpr double kControlPeriod_s = 0.1;
inline constexpr double kControlRate_hz = 10.0;  ///< times are step counts / 10, exact to the last digit
inline constexpr int kPhysicsStepsPerControl = 3;    ///< 30 Hz physics
inline constexpr double kPhysicsStep_s = kControlPeriod_s / kPhysicsStepsPerControl;
inline constexpr int kVelocityIterations = 8;
inline constexpr int kPositionIterations = 3;

inline constexpr int kProxSensors = 16;              ///< at ∠q_j = π(j−1)/8, body frame
inline constexpr double kProxRange_m = 0.15;         ///< p_max, from the body edge
inline constexpr double kCameraRange_m = 1.0;        ///< r_bcam, centre to centre / marker
inline constexpr double kCommsRange_m = 1.0;         ///< r_comms, centre to centre
inline constexpr double kMarkerWidth_m = 0.1;        ///< w of eq 7.7
inline constexpr double kPlatformCameraHalf_m = 0.04;  ///< the 0.08 m x 0.08 m camera square
inline constexpr double kLiftMarkerRadius_m = 0.01;  ///< a lifting-point marker's centre circle

inline constexpr double kFriction = 0.15;
inline constexpr double kRestitution = 0.1;

inline constexpr double kLiftingPointSpacing_m = 0.65;  ///< d_lp
inline constexpr double kLoadDensity_kgpm2 = 9.0;       ///< σ
inline constexpr double kWallThickness_m = 0.5;         ///< the walls are solid boxes outside the arena

}  // namespace swarmbt::sim
