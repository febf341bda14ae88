// The gimbal lab's model of its state section (core/gimbal_model.hpp), and Apollo's lamps,
// which this lab shows.
#pragma once

#include <Eigen/Core>

#include "core/gimbal_model.hpp"
#include "labs/gimbal/gimbal_state.hpp"

namespace gimbal::labs::gimbal_lab {

// α, β, γ in degrees, in the order written.
inline Eigen::Vector3d anglesDeg(const GimbalState& state) {
  return {state.alphaDeg, state.betaDeg, state.gammaDeg};
}

inline GimbalModel modelOf(const GimbalState& state) {
  return GimbalModel::of(state.sequence, anglesDeg(state), state.passive);
}

// Apollo's inertial platform (docs/math.md §6) lit its GIMBAL LOCK lamp with the middle
// gimbal past 70° (20° from lock) and forced a coarse align past 85° (5° from lock).
// "Past" is strict: at exactly 70° the lamp is still dark, just beyond it lit.
enum class ApolloLamp { Dark, GimbalLock, CoarseAlign };
ApolloLamp apolloLamp(double lockDistanceDeg);
inline constexpr double kGimbalLockLampDeg = 20.0;
inline constexpr double kCoarseAlignDeg = 5.0;

}  // namespace gimbal::labs::gimbal_lab
