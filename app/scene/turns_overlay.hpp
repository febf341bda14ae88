// The gimbal lab's step-through drawn over the gimbal at its partial rotation
// (core/turns.hpp): the world triad, each frame an earlier turn left (x′y′z′, x″y″z″; fading
// as the next appears), the turn in progress, or the next one, with its axis highlighted and
// an arc of the angle turned so far, and at lock turn 3's axis on turn 1's in magenta.
#pragma once

#include "core/turns.hpp"
#include "scene/scene.hpp"

namespace gimbal::scene {

inline constexpr const char* kTagTurnAxis = "turn-axis";  // the turn in progress, or the next
inline constexpr const char* kTagTurnFrames = "turn-frames";

// `made`: the turns made, in [0, 3). `locked`: the whole rotation is at gimbal lock;
// `showLock`: say so at turn 3 (a lesson that asks where its axis lies keeps it back).
void addTurnsOverlay(Scene& scene, const SequenceTurns& turns, double made, bool locked,
                     bool showLock);

}  // namespace gimbal::scene
