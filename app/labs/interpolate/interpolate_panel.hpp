// The interpolation lab's panels: the readout (the time, the ends and the short-way choice,
// each path's length, |ω| now and its largest over its mean, and the plots of |ω| and of the
// angle still to go) and its part of the Controls panel.
#pragma once

#include "labs/interpolate/interpolate_run.hpp"
#include "labs/lab.hpp"
#include "ui/widgets.hpp"

namespace gimbal::labs::interpolate {

// The readouts a lesson can hide until its answer is revealed.
inline constexpr Readouts kTurns = 1u << 0;  // how far each path turns: lengths, to go

void drawReadout(const InterpolateModel& model, const ui::PanelStyle& style, Readouts hidden);
void drawControls(InterpolateState& state, ui::Widgets& widgets);

// The colour of a path as the panels draw it.
ImVec4 panelColor(Interpolation method);

}  // namespace gimbal::labs::interpolate
