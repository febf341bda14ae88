// Gimballed inertial platforms (docs/math.md §6): the gimbal angles and rates that keep a
// cluster fixed in space while the vehicle turns around it, for three gimbals (which lock
// when the middle one reaches ±90°) and for four (a redundant inner roll, kept at its null by
// a rate-limited servo on the outer roll, so that the other three stay square).
//
// Frames: the cluster's is the reference; R is the vehicle's attitude in it (active, columns
// the vehicle's axes). Angles are radians.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/attitude.hpp"
#include "core/euler.hpp"
#include "core/quaternion.hpp"

namespace gimbal {

// Three gimbals, from the vehicle inwards: outer about the vehicle's x (roll), middle about
// the outer gimbal's y (pitch), inner about the cluster's z (azimuth). R = Rz(inner)·
// Ry(middle)·Rx(outer): the intrinsic Z-Y-X angles of R, written inner, middle, outer.
inline const EulerSequence kThreeGimbalOrder{{2, 1, 0}, true};
// Four gimbals, from the vehicle inwards: outer roll (x), pitch (y), inner roll (x), azimuth
// (z). R = Rz(azimuth)·Rx(inner roll)·Ry(pitch)·Rx(outer roll); for a given outer roll the
// other three are the intrinsic Z-X-Y angles of R·Rx(−outer roll), written azimuth, inner
// roll, pitch.
inline const EulerSequence kFourGimbalInner{{2, 0, 1}, true};

// The Euler angles of `seq` for R nearest to `previous` (each within π of it): of the two
// regular solutions, or at lock of the family, with every angle unwrapped by whole turns,
// so that gimbal angles tracked step by step stay continuous.
Eigen::Vector3d nearestAngles(const EulerSequence& seq, const Eigen::Matrix3d& R,
                              const Eigen::Vector3d& previous);

// The rotation a three-gimbal platform at lock cannot follow: the axis across the middle axis
// and the aligned outer and inner axes, unit, in the cluster frame.
Eigen::Vector3d lostAxis(const Eigen::Vector3d& threeGimbalAngles);

// The vehicle's motion relative to the cluster.
enum class VehicleMotion {
  ConstantRates,  // a constant body rate: q(t) = q0 ⊗ exp(ωt/2), exactly
  TorqueFree,     // a rigid body spinning free: Euler's equations by RK4
};

struct PlatformSettings {
  VehicleMotion motion = VehicleMotion::ConstantRates;
  EulerParams start;                                  // the vehicle at t = 0
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();    // body rates at t = 0, rad/s
  Eigen::Vector3d inertia = Eigen::Vector3d::Ones();  // principal moments, TorqueFree
  double step = 0.01;                                 // h, s
  // The four-gimbal servo: ȯr = clamp(gain·ir/cos p, ±rateLimit), which (unsaturated)
  // makes the inner roll ir decay as e^(−gain·t) however the pitch p stands.
  double servoGain = 10.0;  // 1/s
  double servoLimit = 1.0;  // rad/s
};

struct PlatformSample {
  long step = 0;
  double t = 0.0;
  EulerParams q;          // the vehicle
  Eigen::Vector3d omega;  // its body rates, rad/s

  // Three gimbals: inner, middle, outer (the Z-Y-X angles), tracked continuously; their rates,
  // none at lock; the middle angle's distance from 0 in [0, π/2] (what the lamps watch).
  Eigen::Vector3d three = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> threeRates;
  double threeMiddleRate = 0.0;  // the middle gimbal's rate, which exists at lock too
  double middle = 0.0;
  bool threeLocked = false;

  // Four gimbals: outer roll, pitch, inner roll, azimuth (outermost first); their rates,
  // the outer roll's from the servo, none if the four-gimbal set itself is at lock (inner
  // roll at ±90°).
  Eigen::Vector4d four = Eigen::Vector4d::Zero();
  std::optional<Eigen::Vector4d> fourRates;
};

// Steps the vehicle and both platforms together. A value type: copies are independent
// checkpoints, and the sample at step n has the same bits however it was reached.
class PlatformSimulation {
 public:
  explicit PlatformSimulation(const PlatformSettings& settings);

  void step();
  long stepIndex() const { return current_.step; }
  const PlatformSample& sample() const { return current_; }

 private:
  void measure();

  PlatformSettings settings_;
  RigidBody body_;
  AttitudeController free_;  // no torque, for the torque-free motion
  AttitudeState vehicle_;
  double outerRoll_ = 0.0;
  double outerRollRate_ = 0.0;  // the servo's command over the coming step
  PlatformSample current_;
};

// The vehicle's paths of the platform lab and of `simulate platform`, with the servo's defaults.
struct VehiclePath {
  const char* name;  // "pitch-over"
  const char* description;
  PlatformSettings settings;
  double duration;  // s
};
// pitch-over: from level, nose up at 10°/s with a 0.3°/s yaw, past the vertical 1.7° from it;
// barrel-roll: pitched up 80°, rolling at 30°/s about the nose while pitching 5°/s;
// tumble: torque-free with I = diag(1, 2, 3), spun up about the unstable middle axis.
const std::vector<VehiclePath>& vehiclePaths();
// A constant body rate from level, for paths of one's own.
PlatformSettings constantRates(const Eigen::Vector3d& omega);

// The Apollo guidance computer's monitor of the middle gimbal angle (docs/math.md §6).
inline constexpr double kLampDeg = 70.0;         // GIMBAL LOCK lamp past this
inline constexpr double kCoarseAlignDeg = 85.0;  // coarse align forced past this

}  // namespace gimbal
