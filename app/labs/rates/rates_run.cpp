#include "labs/rates/rates_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "labs/rates/rates_state.hpp"

namespace gimbal::labs::rates {

namespace {

// At most this many plot points: enough for a plot a few hundred pixels wide.
constexpr long kMaxPoints = 1200;
constexpr double kNearLockDeg = 1.0;

}  // namespace

RateComparison comparisonOf(const RatesState& s) {
  RateComparison c;
  c.omega = s.omegaDegPerS * deg2rad(1.0);
  c.sequence = s.sequence;
  c.startAngles = s.startDeg * deg2rad(1.0);
  c.step = s.stepSeconds;
  return c;
}

RatesRun::RatesRun(const RatesState& state)
    : state_(state),
      settings_(comparisonOf(state)),
      steps_(std::max(1L, std::lround(state.duration / state.stepSeconds))),
      stride_(std::max(1L, (steps_ + kMaxPoints - 1) / kMaxPoints)) {
  RateStepper stepper(settings_);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double alphaMax = nan, betaMax = nan, gammaMax = nan, rk4Max = 0.0, eulerMax = 0.0,
         axisAngleMax = 0.0;
  double closest = std::numeric_limits<double>::infinity();
  const auto addPoint = [&](const RateSample& s) {
    series_.t.push_back(s.t);
    series_.alphaRate.push_back(alphaMax);
    series_.betaRate.push_back(betaMax);
    series_.gammaRate.push_back(gammaMax);
    const Eigen::Vector4d eps = s.reference.toVector();
    for (int i = 0; i < 4; ++i) series_.eps[static_cast<std::size_t>(i)].push_back(eps[i]);
    series_.errRk4Deg.push_back(rk4Max);
    series_.errEulerDeg.push_back(eulerMax);
    series_.errAxisAngleDeg.push_back(axisAngleMax);
    series_.nose.push_back(s.reference.toActive().col(0));
    series_.lockDistanceDeg.push_back(closest);
    alphaMax = betaMax = gammaMax = nan;
    rk4Max = eulerMax = axisAngleMax = 0.0;
    closest = std::numeric_limits<double>::infinity();
  };
  const auto measure = [&](const RateSample& s) {
    if (s.referenceRates) {
      const Eigen::Vector3d r = rad2deg(1.0) * s.referenceRates->cwiseAbs();
      // fmax ignores the NaN that starts each stride.
      alphaMax = std::fmax(alphaMax, r[0]);
      betaMax = std::fmax(betaMax, r[1]);
      gammaMax = std::fmax(gammaMax, r[2]);
    }
    rk4Max = std::max(rk4Max, s.errRk4Deg);
    eulerMax = std::max(eulerMax, s.errEulerDeg);
    axisAngleMax = std::max(axisAngleMax, s.errAxisAngleDeg);
    const double distance = rad2deg(s.referenceEuler.distanceToLock);
    closest = std::min(closest, distance);
    const bool near = distance < kNearLockDeg;
    if (near && (nearLock_.empty() || nearLock_.back().to < s.t - 1.5 * settings_.step)) {
      nearLock_.push_back({s.t, s.t});
    } else if (near) {
      nearLock_.back().to = s.t;
    }
  };
  checkpoints_.push_back(stepper);
  RateSample first = stepper.sample();
  measure(first);
  addPoint(first);
  while (stepper.stepIndex() < steps_) {
    stepper.step();
    const RateSample s = stepper.sample();
    measure(s);
    if (stepper.stepIndex() % stride_ == 0 || stepper.stepIndex() == steps_) addPoint(s);
    if (stepper.stepIndex() % stride_ == 0) checkpoints_.push_back(stepper);
  }
}

bool RatesRun::matches(const RatesState& s) const {
  return s.omegaDegPerS == state_.omegaDegPerS && s.sequence.axes == state_.sequence.axes &&
         s.sequence.intrinsic == state_.sequence.intrinsic && s.startDeg == state_.startDeg &&
         s.stepSeconds == state_.stepSeconds && s.duration == state_.duration;
}

RateSample RatesRun::sampleAt(double t) const {
  const long n = std::min(stepNearest(settings_, std::max(t, 0.0)), steps_);
  RateStepper stepper = checkpoints_[static_cast<std::size_t>(n / stride_)];
  stepper.advanceTo(n);
  return stepper.sample();
}

}  // namespace gimbal::labs::rates
