// The gimbal lab's section of the state: a sequence, kept parsed, and its three angles.
#pragma once

#include "core/euler.hpp"

namespace gimbal {

struct GimbalState {
  EulerSequence sequence{{2, 1, 0}, true};  // Z-Y-X, intrinsic
  double alphaDeg = 30.0;                   // the angles in the order the sequence is written
  double betaDeg = 20.0;
  double gammaDeg = 10.0;
  bool passive = false;  // the panel shows C = Rᵀ instead of R
  // The step-through: how many of the three turns are made, 0..3, the next one the
  // fraction through (core/turns.hpp). 3 is the whole rotation.
  double turns = 3.0;
  // Euler's theorem: the rotation's one axis and angle, drawn through the body and written
  // out in the panel.
  bool eulerAxis = false;
};

inline constexpr double kAllTurns = 3.0;

}  // namespace gimbal
