// The platform lab's panels: the readout (the path and time, the three lamps, both platforms'
// angles and rates now, the largest rate so far, the time past 70° and 85°, at lock the turn
// the three gimbals cannot follow; the plots of the middle angle against 70°, 85° and 90°,
// and of every gimbal angle and rate of both platforms) and its part of the Controls panel.
#pragma once

#include "labs/lab.hpp"
#include "labs/platform/platform_run.hpp"
#include "ui/widgets.hpp"

namespace gimbal::labs::platform {

// What a lesson can conceal until its answer is revealed.
inline constexpr Readouts kInnerRoll = 1u << 0;  // the four's inner roll: its row and plots

void drawReadout(const PlatformModel& model, const ui::PanelStyle& style, Readouts hidden);
void drawControls(PlatformState& state, ui::Widgets& widgets);

}  // namespace gimbal::labs::platform
