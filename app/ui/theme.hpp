// The ImGui look of the panels: ImGui's dark theme (what snapshots use), or a high-contrast
// one for projectors in bright rooms, with sizes scaled along with the font.
#pragma once

namespace gimbal::ui {

// Replaces the current context's style. `sizeScale` multiplies paddings, spacings and
// rounding (1 at the 20 px body font).
void applyTheme(bool highContrast, float sizeScale);

}  // namespace gimbal::ui
