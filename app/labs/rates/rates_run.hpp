// One run of the rates lab: the three integrations of core/rate_comparison over the whole
// duration, kept as plot series (one point per stride of steps) and as checkpoints, so
// the exact sample at any time costs at most one stride of steps. Built once per setting
// and shared by the frames that show it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/rate_comparison.hpp"
#include "labs/rates/rates_state.hpp"

namespace gimbal::labs::rates {

// The core's settings for a state: degrees to radians.
RateComparison comparisonOf(const RatesState& state);

class RatesRun {
 public:
  explicit RatesRun(const RatesState& state);

  // Whether this run is the one of `state` (the time shown and the speed aside).
  bool matches(const RatesState& state) const;

  // The exact sample at the step nearest to `t` (clamped to the run): the same bits as a
  // fresh simulation to that step.
  RateSample sampleAt(double t) const;
  long steps() const { return steps_; }

  // Plot series, one value per point; points are `stride` steps apart, the last at the end.
  struct Series {
    std::vector<double> t;
    // The largest |α̇|, |β̇|, |γ̇| of the reference within each point's stride, °/s; NaN
    // where every step of the stride is at lock (the rates do not exist there).
    std::vector<double> alphaRate, betaRate, gammaRate;
    std::array<std::vector<double>, 4> eps;  // the reference's ε1..ε4 at each point
    std::vector<double> errRk4Deg, errEulerDeg, errAxisAngleDeg;  // the largest within the stride
    std::vector<Eigen::Vector3d> nose;    // the reference's nose (body x) at each point
    std::vector<double> lockDistanceDeg;  // the reference's least distance to lock
  };
  const Series& series() const { return series_; }

  // Time intervals in which the reference is within 1° of lock.
  struct Interval {
    double from, to;
  };
  const std::vector<Interval>& nearLock() const { return nearLock_; }

 private:
  RatesState state_;
  RateComparison settings_;
  long steps_ = 0;
  long stride_ = 1;
  std::vector<RateStepper> checkpoints_;  // at steps 0, stride, 2·stride, ...
  Series series_;
  std::vector<Interval> nearLock_;
};

}  // namespace gimbal::labs::rates
