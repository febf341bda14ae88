// The rate-kinematics comparison (docs/math.md §4): one body turning at constant body ω,
// integrated four ways from the same start with the same step h, to show that the
// quaternion path is bounded everywhere while the Euler-angle path blows up near lock and
// the axis–angle path near φ = 0.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>

#include "core/euler.hpp"
#include "core/quaternion.hpp"

namespace gimbal {

struct RateComparison {
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();  // body angular velocity (p, q, r), rad/s
  EulerSequence sequence = EulerSequence{{2, 1, 0}, true};  // Z-Y-X
  Eigen::Vector3d startAngles = Eigen::Vector3d::Zero();    // radians, in the order written
  double step = 0.01;                                       // h, seconds; must be > 0
};

// The three integrations at step n, with the reference read back as Euler angles.
struct RateSample {
  long step = 0;   // n
  double t = 0.0;  // n·h
  // 1. q ⊗ exp(ωh/2) per step (integrateExact): the reference. 2. RK4 on eq. 9 plus
  // renormalisation (integrateRK4). Both as integrated: not made canonical, so that the
  // path is continuous.
  EulerParams reference;
  EulerParams rk4;
  // 3. RK4 on the Euler-rate equations (eulerRates), radians, in the order written and not
  // wrapped. If a stage of a step lands on the lock, where the rates do not exist, that step
  // is not taken: the integration has failed from then on and keeps its last angles.
  Eigen::Vector3d eulerIntegrated = Eigen::Vector3d::Zero();
  std::optional<long> eulerFailedAt;  // the first step it could not reach, once it failed
  // 4. RK4 on the axis–angle rates (axisAngleRates), the axis renormalised each step; it
  // fails the same way where a stage lands on sin(φ/2) = 0 (at once for a start at rest
  // relative to the world, φ = 0, whose axis is undefined).
  Eigen::Vector3d axisIntegrated = Eigen::Vector3d::UnitX();
  double angleIntegrated = 0.0;
  std::optional<long> axisAngleFailedAt;
  // matrixToEuler of the reference (canonical ranges, the lock diagnosis) and its Euler
  // rates, which are none at lock.
  EulerSolution referenceEuler;
  std::optional<Eigen::Vector3d> referenceRates;
  // The angle of q_ref* ⊗ q, degrees in [0, 180], of the RK4 quaternion, of the attitude
  // of the Euler-integrated angles and of the integrated axis and angle.
  double errRk4Deg = 0.0;
  double errEulerDeg = 0.0;
  double errAxisAngleDeg = 0.0;

  double beta() const { return referenceEuler.angles[1]; }  // the reference's middle angle
  // Whether the numbers a row prints are finite (the Euler rates are none at lock).
  bool finite() const;
  bool referenceAtLock() const { return referenceEuler.gimbalLock; }
};

// Steps the three integrations together. A value type: copies are independent, so a UI
// that scrubs a time slider can keep copies as checkpoints. Deterministic: the state at
// step n has the same bits however it was reached.
class RateStepper {
 public:
  explicit RateStepper(const RateComparison& settings);

  const RateComparison& settings() const { return settings_; }
  long stepIndex() const { return n_; }
  // One step of h for all three.
  void step();
  // To step n (≥ 0): forward from here, or again from the start if n is behind.
  void advanceTo(long n);
  RateSample sample() const;

 private:
  RateComparison settings_;
  long n_ = 0;
  EulerParams reference_;
  EulerParams rk4_;
  Eigen::Vector3d euler_;
  std::optional<long> eulerFailedAt_;
  Eigen::Vector3d axis_;
  double angle_;
  std::optional<long> axisAngleFailedAt_;
};

// The sample at step n, simulated from the start.
RateSample simulateRatesTo(const RateComparison& settings, long n);
// The step nearest to time t (≥ 0), for a time slider.
long stepNearest(const RateComparison& settings, double t);

// docs/math.md §4's table: Z-Y-X with r = 1 rad/s (p = q = 0) and γ = 45°, α̇ from
// eulerRates at β = 0°, 89°, 89.9° and 89.99° (0.71, 40.5, 405 and 4051.4 rad/s).
struct AlphaRateRow {
  double betaDeg;
  double alphaDot;  // rad/s
};
std::array<AlphaRateRow, 4> lessonAlphaRateTable();

}  // namespace gimbal
