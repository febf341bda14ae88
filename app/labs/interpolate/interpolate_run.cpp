#include "labs/interpolate/interpolate_run.hpp"

#include <algorithm>
#include <limits>

#include "labs/interpolate/interpolate_state.hpp"

namespace gimbal::labs::interpolate {

namespace {

// Samples along each path: enough for smooth trails and plots a few hundred pixels wide.
constexpr int kSamples = 400;

}  // namespace

InterpolationEnds endsOf(const InterpolateState& s) {
  return {s.sequence, s.fromDeg * deg2rad(1.0), s.toDeg * deg2rad(1.0), s.shortWay};
}

const char* methodName(Interpolation method) {
  static const char* const kNames[] = {"Euler", "slerp", "nlerp"};
  return kNames[static_cast<int>(method)];
}

bool shows(InterpolationShow show, Interpolation method) {
  switch (show) {
    case InterpolationShow::All:
      return true;
    case InterpolationShow::Euler:
      return method == Interpolation::EulerLinear;
    case InterpolationShow::Slerp:
      return method == Interpolation::Slerp;
    case InterpolationShow::Nlerp:
      return method == Interpolation::Nlerp;
  }
  return false;
}

InterpolationRun::InterpolationRun(const InterpolateState& state)
    : settings_(state),
      ends_(endsOf(state)),
      quaternions_(quaternionEnds(ends_)),
      duration_(state.duration),
      shortestDeg_(rad2deg(angleBetween(quaternions_.a, quaternions_.b))),
      slerpTurn_(turnBetween(quaternions_.a, quaternions_.b)),
      endsDot_(fromEuler(ends_.sequence, ends_.from)
                   .toVector()
                   .dot(fromEuler(ends_.sequence, ends_.to).toVector())) {
  for (int i = 0; i <= kSamples; ++i) time_.push_back(duration_ * i / kSamples);
  const EulerParams b = fromEuler(ends_.sequence, ends_.to);
  for (Interpolation method : kInterpolations) {
    PathSeries& p = paths_[static_cast<std::size_t>(method)];
    p.method = method;
    for (int i = 0; i <= kSamples; ++i) {
      const double s = static_cast<double>(i) / kSamples;
      p.q.push_back(gimbal::interpolate(method, ends_, s));
      const std::optional<double> speed = angularSpeed(method, ends_, s);
      p.speedDeg.push_back(speed ? rad2deg(*speed) / duration_
                                 : std::numeric_limits<double>::quiet_NaN());
      if (speed) p.maxSpeedDeg = std::max(p.maxSpeedDeg, p.speedDeg.back());
      p.toGoDeg.push_back(rad2deg(angleBetween(p.q.back(), b)));
    }
    if (const std::optional<double> length = pathLength(method, ends_)) {
      p.lengthDeg = rad2deg(*length);
      p.meanSpeedDeg = *p.lengthDeg / duration_;
    }
  }
}

bool InterpolationRun::matches(const InterpolateState& s) const {
  return s.sequence.axes == settings_.sequence.axes &&
         s.sequence.intrinsic == settings_.sequence.intrinsic && s.fromDeg == settings_.fromDeg &&
         s.toDeg == settings_.toDeg && s.shortWay == settings_.shortWay &&
         s.duration == settings_.duration;
}

InterpolateModel modelOf(const InterpolateState& state,
                         std::shared_ptr<const InterpolationRun> run) {
  InterpolateModel m;
  m.state = state;
  m.s = std::clamp(state.time / state.duration, 0.0, 1.0);
  for (Interpolation method : kInterpolations) {
    m.now[static_cast<std::size_t>(method)] = gimbal::interpolate(method, run->ends(), m.s);
  }
  m.run = std::move(run);
  return m;
}

}  // namespace gimbal::labs::interpolate
