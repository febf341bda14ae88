// The ImGui panels drawn over the scene: the gunner's readouts and the gimbal's matrix,
// Euler parameters and lock. Plain ImGui calls, run between NewFrame and Render (e.g. by
// render::Overlay); every number comes from core/.
#pragma once

#include <imgui.h>

#include "state.hpp"

namespace gimbal::ui {

// The panel of state.scene. `bigFont` sets the large readouts (Effective DOF, GIMBAL
// LOCK); null uses the current font.
void drawPanels(const AppState& state, ImFont* bigFont = nullptr);

void drawGunnerPanel(const AppState& state, ImFont* bigFont);
void drawGimbalPanel(const AppState& state, ImFont* bigFont);

}  // namespace gimbal::ui
