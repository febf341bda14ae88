// The cameras a state may hold: the state file's reader checks them, and the window's
// orbit, pan and zoom stay within them.
#pragma once

#include <Eigen/Core>

namespace gimbal {

// A camera a state may hold (README, Limits and hostile input). The window's orbit, pan and
// zoom stay within them.
namespace camera_limits {
inline constexpr double kMaxTargetCoordinate = 500.0;  // m, each coordinate of the target
inline constexpr double kMinDistance = 0.1;            // m, from the eye to the target
inline constexpr double kMaxDistance = 200.0;
inline constexpr double kMinFovDegrees = 5.0;  // the vertical field of view
inline constexpr double kMaxFovDegrees = 120.0;
inline constexpr double kMinUpLength = 1e-3;  // "up" is a direction: any length in between
inline constexpr double kMaxUpLength = 1e3;
inline constexpr double kMinUpAngleDegrees = 0.5;  // between "up" and the view direction
}  // namespace camera_limits

// Throws StateError naming the first camera value out of its range. In doubles, so that a
// file's values are checked before they are narrowed to the camera's floats.
void checkCamera(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                 const Eigen::Vector3d& up, double fovDegrees);

}  // namespace gimbal
