// The rates lab's section of the state: a constant body angular velocity, the start
// attitude as Euler angles, the integration step, the run's length, and the time shown.
#pragma once

#include <Eigen/Core>

#include "core/euler.hpp"

namespace gimbal {

struct RatesState {
  // ω = (p, q, r) in the body frame, °/s. The default pitches through β = 90° with a
  // slight roll, so the reference passes 0.02° from lock at t = 1 s.
  Eigen::Vector3d omegaDegPerS{0.05, 30.0, 0.0};
  EulerSequence sequence{{2, 1, 0}, true};  // Z-Y-X
  Eigen::Vector3d startDeg{30.0, 60.0, 0.0};
  double stepSeconds = 0.05;  // h, the same for all three integrations
  double duration = 10.0;     // s
  double time = 0.0;          // the time shown, within [0, duration]
  double speed = 1.0;         // play: simulated seconds per second
};

}  // namespace gimbal
