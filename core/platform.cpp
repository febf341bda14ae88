#include "core/platform.hpp"

#include <algorithm>
#include <cmath>

#include "core/kinematics.hpp"

namespace gimbal {

namespace {

// `angle` plus the whole turns that bring it within π of `reference`.
double unwrapNear(double angle, double reference) {
  return reference + wrapAngle(angle - reference);
}

Eigen::Vector3d unwrapNear(const Eigen::Vector3d& angles, const Eigen::Vector3d& reference) {
  return {unwrapNear(angles[0], reference[0]), unwrapNear(angles[1], reference[1]),
          unwrapNear(angles[2], reference[2])};
}

}  // namespace

Eigen::Vector3d nearestAngles(const EulerSequence& seq, const Eigen::Matrix3d& R,
                              const Eigen::Vector3d& previous) {
  const EulerSolution s = matrixToEuler(seq, R);
  Eigen::Vector3d best = unwrapNear(s.angles, previous);
  if (s.gimbalLock) {
    // Only first ± third is fixed: share its change between the two, keeping both close.
    const double sign = s.combination == LockCombination::AlphaMinusGamma ? -1.0 : 1.0;
    const double change = wrapAngle(s.combinationValue - (previous[0] + sign * previous[2]));
    best[0] = previous[0] + change / 2;
    best[2] = previous[2] + sign * change / 2;
    return best;
  }
  const Eigen::Vector3d other = unwrapNear(*s.second, previous);
  if ((other - previous).cwiseAbs().sum() < (best - previous).cwiseAbs().sum()) best = other;
  return best;
}

Eigen::Vector3d lostAxis(const Eigen::Vector3d& threeGimbalAngles) {
  const Eigen::Matrix3d a = gimbalAxes(kThreeGimbalOrder, threeGimbalAngles).axes;
  return a.col(0).cross(a.col(1)).normalized();
}

PlatformSimulation::PlatformSimulation(const PlatformSettings& settings)
    : settings_(settings), vehicle_{settings.start, settings.omega} {
  body_.inertia = settings.inertia.asDiagonal();
  free_.Kd = Eigen::Matrix3d::Zero();
  free_.k = 0.0;
  measure();
}

void PlatformSimulation::step() {
  const double h = settings_.step;
  outerRoll_ += h * outerRollRate_;
  ++current_.step;
  if (settings_.motion == VehicleMotion::ConstantRates) {
    // The closed form from the start, so that no rounding accumulates step by step.
    vehicle_.q = integrateExact(settings_.start, settings_.omega, current_.step * h);
  } else {
    vehicle_ = stepAttitude(body_, free_, vehicle_, h);
  }
  measure();
}

void PlatformSimulation::measure() {
  PlatformSample& s = current_;
  s.t = s.step * settings_.step;
  s.q = vehicle_.q;
  s.omega = vehicle_.omega;
  const Eigen::Matrix3d R = vehicle_.q.toActive();

  const EulerSolution three = matrixToEuler(kThreeGimbalOrder, R);
  s.three = nearestAngles(kThreeGimbalOrder, R, s.three);
  s.middle = std::abs(three.angles[1]);
  s.threeLocked = three.gimbalLock;
  const EulerRates threeRates = eulerRates(kThreeGimbalOrder, s.three, s.omega);
  s.threeRates = threeRates.singular ? std::nullopt : std::optional(threeRates.rates);
  s.threeMiddleRate = threeRates.middle;

  // The three gimbals inside the outer roll: azimuth, inner roll, pitch.
  const Eigen::Vector3d previous(s.four[3], s.four[2], s.four[1]);
  const Eigen::Vector3d inner =
      nearestAngles(kFourGimbalInner, R * axisRotation(0, -outerRoll_), previous);
  const double innerRoll = inner[1], pitch = inner[2];
  // The servo: the outer roll turns the inner roll by −cos p per radian (at its null), so the
  // command divides by cos p; near p = ±90° it has no leverage and saturates.
  const double command = innerRoll == 0.0
                             ? 0.0
                             : std::clamp(settings_.servoGain * innerRoll / std::cos(pitch),
                                          -settings_.servoLimit, settings_.servoLimit);
  outerRollRate_ = command;
  s.four = {outerRoll_, pitch, innerRoll, inner[0]};
  // The outer roll gimbal's own body rate: the vehicle's, less the outer roll's turn.
  const Eigen::Vector3d omegaOuter =
      axisRotation(0, outerRoll_) * s.omega - command * Eigen::Vector3d::UnitX();
  const EulerRates innerRates = eulerRates(kFourGimbalInner, inner, omegaOuter);
  if (innerRates.singular) {
    s.fourRates.reset();
  } else {
    const Eigen::Vector3d& r = innerRates.rates;
    s.fourRates = Eigen::Vector4d(command, r[2], r[1], r[0]);
  }
}

PlatformSettings constantRates(const Eigen::Vector3d& omega) {
  PlatformSettings s;
  s.omega = omega;
  return s;
}

const std::vector<VehiclePath>& vehiclePaths() {
  static const std::vector<VehiclePath> paths = [] {
    const double deg = deg2rad(1.0);
    // Nose up is a negative turn about y: the world is z up.
    PlatformSettings pitchOver = constantRates(Eigen::Vector3d(0.0, -10.0, 0.3) * deg);
    PlatformSettings barrelRoll = constantRates(Eigen::Vector3d(30.0, -5.0, 0.0) * deg);
    barrelRoll.start = EulerParams::fromAxisAngle(Eigen::Vector3d::UnitY(), -80.0 * deg);
    PlatformSettings tumble = constantRates(Eigen::Vector3d(2.0, 40.0, 2.0) * deg);
    tumble.motion = VehicleMotion::TorqueFree;
    tumble.inertia = {1.0, 2.0, 3.0};
    return std::vector<VehiclePath>{
        {"pitch-over", "nose up through the vertical, with a slight yaw", pitchOver, 18.0},
        {"barrel-roll", "a barrel roll with the nose 80° up", barrelRoll, 24.0},
        {"tumble", "a free tumble about the unstable middle axis", tumble, 30.0},
    };
  }();
  return paths;
}

}  // namespace gimbal
