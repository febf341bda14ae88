// The state file: AppState as JSON, shared by presets, `snapshot --state` and the window.
//
//   {
//     "scene": "gunner" | "gimbal",
//     "gunner": {...}, "gimbal": {...}   one section per lab (app/labs/<name>/)
//     "camera": "auto" | {"eye": [x, y, z], "target": [x, y, z], "up": [0, 0, 1],
//                         "fov": 40},
//     "panels": true
//   }
//
// Angles in degrees. Every key is optional: a missing key keeps the value it had.
// Unknown keys are errors, so that a typo does not pass silently.
#pragma once

#include <Eigen/Core>
#include <string>

#include "state/json_fields.hpp"
#include "state/state.hpp"

namespace gimbal {

// Applies the JSON `text` on top of `base`. Throws StateError with a one-line message
// ("line L, column C: ..." for syntax errors) and leaves nothing half-applied.
AppState stateFromJson(const std::string& text, const AppState& base);
// The same from a file; messages start with the path.
AppState loadStateFile(const std::string& path, const AppState& base);

// `indent` spaces a level, as in a state file; kOneLine: one line (a link's), no newline.
inline constexpr int kOneLine = -1;
std::string stateToJson(const AppState& state, int indent = 2);
// Writes to a temporary file in the same directory, then renames it over `path`.
void saveStateFile(const std::string& path, const AppState& state);

// Checks the ranges a state must be in (each lab's section, the camera). A state that
// passes saves and loads back as the same state.
void validateState(const AppState& state);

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

// The state file's name of a state's lab: "gunner" (also for the empty name that stands for
// the first lab).
const char* labName(const std::string& lab);

}  // namespace gimbal
