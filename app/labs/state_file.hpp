// The state file: AppState as JSON, shared by presets, `snapshot --state` and the window.
//
//   {
//     "scene": "gunner"                   the name of the lab shown
//     "gunner": {...}, "gimbal": {...}    one section per lab, each read and written by its
//                                         lab (app/labs/<name>/), in the registry's order
//     "camera": "auto" | {"eye": [x, y, z], "target": [x, y, z], "up": [0, 0, 1],
//                         "fov": 40},
//     "panels": true
//   }
//
// Angles in degrees. Every key is optional: a missing key keeps the value it had.
// Unknown keys are errors, so that a typo does not pass silently.
#pragma once

#include <string>

#include "labs/registry.hpp"
#include "state/camera_limits.hpp"
#include "state/json_fields.hpp"
#include "state/state.hpp"

namespace gimbal::labs {

// Each function reads and writes the sections of `labs`' labs (the registry's by default).

// Applies the JSON `text` on top of `base`. Throws StateError with a one-line message
// ("line L, column C: ..." for syntax errors) and leaves nothing half-applied.
AppState stateFromJson(const std::string& text, const AppState& base,
                       const Labs& labs = registry());
// The same from a file; messages start with the path.
AppState loadStateFile(const std::string& path, const AppState& base);

// `indent` spaces a level, as in a state file; kOneLine: one line (a link's), no newline.
inline constexpr int kOneLine = -1;
std::string stateToJson(const AppState& state, int indent = 2, const Labs& labs = registry());
// Writes to a temporary file in the same directory, then renames it over `path`.
void saveStateFile(const std::string& path, const AppState& state);

// Checks the ranges a state must be in (each lab's section, the camera). A state that
// passes saves and loads back as the same state.
void validateState(const AppState& state, const Labs& labs = registry());

// A lesson step's set-up from a preset (assets/presets/): its state on top of `state`, seen
// through the lab's own camera.
void setUpFromPreset(AppState& state, const std::string& preset);

// The state file's name of a state's lab: "gunner" (also for the empty name that stands for
// the first lab).
const char* labName(const std::string& lab);

}  // namespace gimbal::labs
