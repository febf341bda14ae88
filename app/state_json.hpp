// The state file: AppState as JSON, shared by presets, `snapshot --state` and the window.
//
//   {
//     "scene": "gunner" | "gimbal",
//     "gunner": {"azimuth": 30, "elevation": 25,
//                "target": {"show": true, "azimuth": 30, "elevation": 25}},
//     "gimbal": {"sequence": "ZYX", "angles": [40, 90, 15], "passive": false},
//     "camera": "auto" | {"eye": [x, y, z], "target": [x, y, z], "up": [0, 0, 1],
//                         "fov": 40},
//     "panels": true
//   }
//
// Angles in degrees. Every key is optional: a missing key keeps the value it had.
// Unknown keys are errors, so that a typo does not pass silently.
#pragma once

#include <stdexcept>
#include <string>

#include "state.hpp"

namespace gimbal {

struct StateError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Applies the JSON `text` on top of `base`. Throws StateError with a one-line message
// ("line L, column C: ..." for syntax errors) and leaves nothing half-applied.
AppState stateFromJson(const std::string& text, const AppState& base);
// The same from a file; messages start with the path.
AppState loadStateFile(const std::string& path, const AppState& base);

std::string stateToJson(const AppState& state);
// Writes to a temporary file in the same directory, then renames it over `path`.
void saveStateFile(const std::string& path, const AppState& state);

// Checks the ranges a state must be in (elevation in [−90°, 90°], a valid sequence).
void validateState(const AppState& state);

const char* sceneName(SceneKind kind);

}  // namespace gimbal
