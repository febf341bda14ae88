// The gimbal lab's panels: the readout (in the step-through first the rotation turn by turn,
// its matrix and quaternion factor by factor; then the matrix with the lock's pinned entries, the
// Euler parameters and the extraction's branch, det[a1 a2 a3], the lock) and its part of
// the Controls panel (ui/sequence_picker.hpp, angle sliders, snaps, active/passive). The
// readout ends with the conventions section (gimbal_conventions.hpp).
#pragma once

#include "labs/gimbal/gimbal_model.hpp"
#include "labs/lab.hpp"
#include "ui/widgets.hpp"

namespace gimbal::labs::gimbal_lab {

// The readouts a lesson can hide until its answer is revealed.
inline constexpr Readouts kLockLegend = 1u << 0;   // the matrix's fixed / carrier colours
inline constexpr Readouts kDetermined = 1u << 1;   // "only α−γ is determined", panel and scene
inline constexpr Readouts kEulerParams = 1u << 2;  // ε, the branch, its candidates, composition
inline constexpr Readouts kConventions = 1u << 3;  // "in other tools" (gimbal_conventions.hpp)
inline constexpr Readouts kTurnLock = 1u << 4;     // "turn 3's axis lies on turn 1's", both

void drawReadout(const GimbalState& state, const GimbalModel& model, const ui::PanelStyle& style,
                 Readouts hidden);
void drawControls(GimbalState& state, ui::Widgets& widgets);

}  // namespace gimbal::labs::gimbal_lab
