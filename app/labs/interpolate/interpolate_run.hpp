// The interpolation lab's core model: the three paths of core/interpolation between the
// state's two attitudes, sampled once per setting for the trails and the plots, with each
// path's length, its largest and mean |ω|, and the angle still to go. The attitude shown at a
// time is computed exactly, not looked up: the frame at t is the path at s = t/duration.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "core/interpolation.hpp"
#include "labs/interpolate/interpolate_state.hpp"

namespace gimbal::labs::interpolate {

inline constexpr double kMinDuration = 0.5, kMaxDuration = 60.0;  // s
// The ends' angles are typed, not wrapped: up to two turns either way (α + 360° is the same
// attitude with q negated).
inline constexpr double kMaxAngleDeg = 720.0;

InterpolationEnds endsOf(const InterpolateState& s);

// "Euler", "slerp", "nlerp": as the panels and the scene write them.
const char* methodName(Interpolation method);
bool shows(InterpolationShow show, Interpolation method);

struct PathSeries {
  Interpolation method;
  std::vector<EulerParams> q;  // at each sample
  // |ω|, °/s over the state's duration; NaN where the path is undefined (nlerp through the
  // zero quaternion), which the plot leaves as a gap.
  std::vector<double> speedDeg;
  std::vector<double> toGoDeg;  // the angle from the attitude to B
  // ∫|ω|: the angle the body turns along the path; none if the path is undefined somewhere.
  std::optional<double> lengthDeg;
  double maxSpeedDeg = 0.0;   // the largest |ω| of the samples where it is defined, °/s
  double meanSpeedDeg = 0.0;  // length / duration (0 without a length)
};

class InterpolationRun {
 public:
  explicit InterpolationRun(const InterpolateState& state);

  // Whether this run is the one of `state` (the time shown and what is shown aside).
  bool matches(const InterpolateState& state) const;

  const InterpolationEnds& ends() const { return ends_; }
  const QuaternionEnds& quaternions() const { return quaternions_; }
  double duration() const { return duration_; }
  const std::vector<double>& time() const { return time_; }
  const PathSeries& path(Interpolation method) const {
    return paths_[static_cast<std::size_t>(method)];
  }
  // The angle of A⁻¹B (the shortest turn), and slerp's own turn (the long one unflipped).
  double shortestDeg() const { return shortestDeg_; }
  const Turn& slerpTurn() const { return slerpTurn_; }
  // The q_A·q_B of the ends as fromEuler gives them, before any flip.
  double endsDot() const { return endsDot_; }

 private:
  InterpolateState settings_;
  InterpolationEnds ends_;
  QuaternionEnds quaternions_;
  double duration_;
  std::vector<double> time_;
  std::array<PathSeries, 3> paths_;
  double shortestDeg_;
  Turn slerpTurn_;
  double endsDot_;
};

// What a frame shows: the run, the time and each path's attitude then.
struct InterpolateModel {
  InterpolateState state;
  std::shared_ptr<const InterpolationRun> run;
  double s = 0.0;  // time / duration
  std::array<EulerParams, 3> now;

  const EulerParams& at(Interpolation method) const {
    return now[static_cast<std::size_t>(method)];
  }
};

InterpolateModel modelOf(const InterpolateState& state,
                         std::shared_ptr<const InterpolationRun> run);

}  // namespace gimbal::labs::interpolate
