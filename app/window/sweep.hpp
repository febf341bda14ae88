// The play/pause sweep: elevation 0° → 90° → 0° for the gunner, β through +90° and −90°
// (Tait–Bryan) or 180° and 0° (proper Euler) for the gimbal, pausing a second at each lock
// so the class sees the exact singular value, not a frame that happens to pass near it.
#pragma once

#include "state.hpp"

namespace gimbal::window {

// The swept angle (degrees) `seconds` into the sweep; it repeats.
double sweepValue(SceneKind scene, bool properEuler, double seconds);

// Writes sweepValue into the state's elevation or β.
void applySweep(AppState& state, double seconds);

}  // namespace gimbal::window
